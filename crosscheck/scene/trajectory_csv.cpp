// SPDX-License-Identifier: MIT
// The strict trajectory CSV reader of `crosscheck verify`.
#include "crosscheck/scene/trajectory_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "crosscheck/scene/input_file.h"
#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {
namespace {
const std::vector<std::string> kColumns = {"t", "body", "x", "y", "z", "vx", "vy", "vz", "angle", "omega", "step"};
constexpr std::size_t kMaxProblems = 20;

struct Field {
  std::string text;
  int column = 1;  // 1-based character column of its first character
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // Spaces around a field are allowed (they are not part of a number).
    const std::size_t a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    const int col = static_cast<int>(start + (a == std::string::npos ? 0 : a)) + 1;
    out.push_back({a == std::string::npos ? "" : f.substr(a, b - a + 1), col});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

class Problems {
 public:
  explicit Problems(std::string path) : path_(std::move(path)) {}
  void add(int line, int column, const std::string& key, const std::string& message) {
    if (messages_.size() < kMaxProblems)
      messages_.push_back(path_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key + ": " + message);
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  [[noreturn]] void raise() {
    if (count_ > kMaxProblems) messages_.push_back(path_ + ": ... and " + std::to_string(count_ - kMaxProblems) + " more");
    throw InputError(messages_);
  }

 private:
  std::string path_;
  std::vector<std::string> messages_;
  std::size_t count_ = 0;
};

std::optional<double> number(const Field& f) {
  double v = 0.0;
  const char* end = f.text.data() + f.text.size();
  const auto [ptr, ec] = std::from_chars(f.text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string closest(const std::string& name) {
  std::string best;
  std::size_t bestCost = 3;  // suggest only near misses
  for (const std::string& c : kColumns) {
    // Levenshtein distance, small strings.
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= name.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (std::tolower(name[i - 1]) == c[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    if (row[c.size()] < bestCost) bestCost = row[c.size()], best = c;
  }
  return best;
}
}  // namespace

Trajectory parseTrajectoryCsv(const std::string& text, const std::string& path, const Scene& scene,
                              const std::string& profile) {
  Problems problems(path);
  // A UTF-8 byte-order mark (spreadsheets on Windows write one) is not part of the first column's name: skipped.
  const std::string_view bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::string line;
  int lineNo = 0;
  // The header: known column names, each once, the required ones present.
  std::map<std::string, std::size_t> at;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::vector<Field> head = split(line);
    width = head.size();
    for (std::size_t i = 0; i < head.size(); ++i) {
      const std::string& name = head[i].text;
      if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end()) {
        const std::string near = closest(name);
        problems.add(lineNo, head[i].column, "(header)",
                     "unknown column '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; the columns are " + kTrajectoryColumns);
      } else if (at.count(name)) {
        problems.add(lineNo, head[i].column, "(header)", "column '" + name + "' is given twice");
      } else {
        at[name] = i;
      }
    }
    for (const char* need : {"t", "body", "x", "y"})
      if (!at.count(need)) problems.add(lineNo, 1, "(header)", std::string("missing required column '") + need + "'");
    break;
  }
  if (width == 0) problems.add(1, 1, "(file)", "empty: expected a header line naming the columns, e.g. t,body,x,y");
  if (!problems.empty()) problems.raise();
  const bool rigid = scene.hasRigid2D();
  if (rigid && !at.count("angle"))
    problems.add(lineNo, 1, "(header)", "the scene has boxes or polygons: the column 'angle' is required");

  const std::size_t bodies = scene.bodies.size();
  const double dt = scene.timeStep;
  const std::size_t samples = static_cast<std::size_t>(scene.stepCount) + 1;
  std::vector<BodyState> states(samples * bodies);
  std::vector<bool> seen(samples * bodies, false);
  std::vector<bool> hasVelocity(samples * bodies, false);
  double lastT = -1.0;
  int lastTLine = 0;
  std::string lastTText;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::vector<Field> f = split(line);
    if (f.size() != width) {
      std::string why = "expected " + std::to_string(width) + " fields (as in the header), found " + std::to_string(f.size());
      if (f.size() > width) why += "; a decimal comma? numbers use a point: 0.5, not 0,5";
      problems.add(lineNo, 1, "(row)", why);
      continue;
    }
    auto num = [&](const char* name) -> std::optional<double> {
      const auto it = at.find(name);
      if (it == at.end()) return std::nullopt;
      const Field& field = f[it->second];
      const std::optional<double> v = number(field);
      if (!v) {
        const bool comma = field.text.find(',') != std::string::npos || field.text.find(';') != std::string::npos;
        problems.add(lineNo, field.column, name,
                     "expected a finite number, found '" + field.text + "'" + (comma ? " (numbers use a point)" : ""));
      }
      return v;
    };
    const std::optional<double> t = num("t");
    // The body: a name of the scene, or an index.
    const Field& bf = f[at["body"]];
    std::size_t body = bodies;
    for (std::size_t i = 0; i < bodies; ++i)
      if (scene.bodies[i].name == bf.text) body = i;
    if (body == bodies) {
      std::size_t index = 0;
      const auto [ptr, ec] = std::from_chars(bf.text.data(), bf.text.data() + bf.text.size(), index);
      if (ec == std::errc() && ptr == bf.text.data() + bf.text.size() && index < bodies) body = index;
    }
    if (body == bodies) {
      std::string names;
      for (const Body& b : scene.bodies) names += (names.empty() ? "" : ", ") + b.name;
      problems.add(lineNo, bf.column, "body", "unknown body '" + bf.text + "'; the scene's bodies are " + names +
                                                  " (or their indices 0.." + std::to_string(bodies - 1) + ")");
    }
    const std::optional<double> x = num("x"), y = num("y"), z = num("z"), vx = num("vx"), vy = num("vy"),
                                vz = num("vz"), angle = num("angle"), omega = num("omega");
    if (!t || body == bodies) continue;
    const int tCol = f[at["t"]].column;
    if (*t < lastT) {
      problems.add(lineNo, tCol, "t", "times must not decrease: t = " + f[at["t"]].text + " comes after t = " +
                                          lastTText + " (line " + std::to_string(lastTLine) + ")");
      continue;
    }
    lastT = *t, lastTLine = lineNo, lastTText = f[at["t"]].text;
    if (*t < 0.0) {  // found by fuzzing: a negative step index would wrap around when made a size_t
      problems.add(lineNo, tCol, "t", "t = " + f[at["t"]].text + " is before the start of the scene, t = 0");
      continue;
    }
    const double k = std::round(*t / dt);
    if (std::fabs(*t - k * dt) > 1e-6 * dt + 1e-12 * std::fabs(*t)) {
      problems.add(lineNo, tCol, "t", "t = " + f[at["t"]].text + " is not a whole number of the scene's time steps (dt = " +
                                          std::to_string(dt) + " s): write one row per body at every step t = k dt, "
                                          "computed as k * dt (a wrong time step?)");
      continue;
    }
    if (k >= static_cast<double>(samples)) {
      problems.add(lineNo, tCol, "t", "t = " + f[at["t"]].text + " is past the scene's duration, " +
                                          std::to_string(scene.duration()) + " s");
      continue;
    }
    const std::size_t idx = static_cast<std::size_t>(k) * bodies + body;
    if (seen[idx]) {
      problems.add(lineNo, tCol, "t", "body '" + scene.bodies[body].name + "' has a second row at t = " + f[at["t"]].text);
      continue;
    }
    seen[idx] = true;
    BodyState& s = states[idx];
    s.position = Vec3(x.value_or(0.0), y.value_or(0.0), z.value_or(0.0));
    s.velocity = Vec3(vx.value_or(0.0), vy.value_or(0.0), vz.value_or(0.0));
    hasVelocity[idx] = vx.has_value() && vy.has_value();
    s.angle = angle.value_or(0.0);
    s.angularVelocity = omega.value_or(0.0);
  }
  // Every body at every step.
  for (std::size_t k = 0; k < samples && problems.empty(); ++k)
    for (std::size_t b = 0; b < bodies; ++b)
      if (!seen[k * bodies + b]) {
        char when[64];
        std::snprintf(when, sizeof when, "%.9g", static_cast<double>(k) * dt);
        problems.add(lineNo, 1, "(file)", "no row for body '" + scene.bodies[b].name + "' at t = " + when +
                                              " s (step " + std::to_string(k) + " of " + std::to_string(samples - 1) +
                                              "): the trajectory must cover every step of the scene");
        break;
      }
  if (!problems.empty()) problems.raise();
  // Velocities a file does not give: backward differences (exact for x += v_new dt), the initial one at t = 0.
  for (std::size_t k = 0; k < samples; ++k)
    for (std::size_t b = 0; b < bodies; ++b) {
      const std::size_t idx = k * bodies + b;
      if (hasVelocity[idx]) continue;
      states[idx].velocity = k == 0 ? scene.bodies[b].velocity
                                    : Vec3((states[idx].position - states[idx - bodies].position) / dt);
    }
  Trajectory tr;
  tr.profile = profile;
  tr.dt = dt;
  tr.bodyCount = bodies;
  tr.states = std::move(states);
  tr.settings = "read from " + path;
  return tr;
}

Trajectory readTrajectoryCsv(const std::string& path, const Scene& scene, const std::string& profile) {
  // At most one row per body and step, each under 512 bytes (eleven numbers of 17 digits and their commas take
  // about 230): a larger file cannot be a trajectory of this scene, and is refused before it is read.
  const double rows = (static_cast<double>(scene.stepCount) + 1.0) * static_cast<double>(scene.bodies.size());
  const double limit = rows * 512.0 + 4096.0;
  InputFile f = readInputFile(path, static_cast<std::uintmax_t>(limit));
  if (f.tooLarge) {
    char b[64];
    std::snprintf(b, sizeof b, "%.0f", limit);
    f.problem = "is " + std::to_string(f.size) + " bytes, more than a trajectory of '" + scene.name + "' can be (" +
                std::to_string(scene.stepCount + 1) + " steps x " + std::to_string(scene.bodies.size()) +
                " bodies x 512 bytes a row = " + b + " bytes); nothing was read";
  } else if (!f.problem.empty()) {
    f.problem = "cannot open it: " + f.problem;
  }
  if (!f.problem.empty()) throw InputError({path + ":1:1: (file): " + f.problem});
  const std::string& s = f.text;
  if (s.find('\0') != std::string::npos) throw InputError({path + ":1:1: (file): not a text file (it contains NUL bytes)"});
  return parseTrajectoryCsv(s, path, scene, profile);
}

}  // namespace pba::crosscheck
