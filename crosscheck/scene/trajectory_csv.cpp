// SPDX-License-Identifier: MIT
// The strict trajectory CSV reader of `crosscheck verify`.
#include "crosscheck/scene/trajectory_csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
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
      messages_.push_back(path_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key + ": " +
                          message);
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  [[noreturn]] void raise() {
    if (count_ > kMaxProblems)
      messages_.push_back(path_ + ": ... and " + std::to_string(count_ - kMaxProblems) + " more");
    throw InputError(messages_);
  }

 private:
  std::string path_;
  std::vector<std::string> messages_;
  std::size_t count_ = 0;
};

// A number; `nonFinite` allows nan and inf (a state that diverged, as a solver prints it: nan, -nan, inf, -inf).
std::optional<double> number(const Field& f, bool nonFinite = false) {
  double v = 0.0;
  const char* end = f.text.data() + f.text.size();
  const auto [ptr, ec] = std::from_chars(f.text.data(), end, v);
  if (ec != std::errc() || ptr != end || (!nonFinite && !std::isfinite(v))) return std::nullopt;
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

/// The columns of a body's state (nan and inf allowed: a run that diverged), in which the digits are surveyed.
const char* const kStateColumns[] = {"x", "y", "z", "vx", "vy", "vz", "angle", "omega"};
/// Distinct values that are not exact decimals a column needs before its digits are taken as its format's. A value
/// written in full (17 digits, or the shortest text that reads back) has 15 or fewer at most about half the time
/// (measured: 9 % of random doubles, 17 % of an Euler fall, 50 % of a parabola sampled at t = k dt), so 30 of them
/// all at 15 or fewer (a chance below 1e-9) come from a column written with fewer digits.
constexpr std::size_t kDigitsEvidence = 30;
/// Fewer significant digits than this can round a value (17 always read back the double that was written).
constexpr int kFullDigits = 16;

/// The significant digits of a number's text (from its first non-zero digit to its last digit, trailing zeros
/// included) and whether that decimal is the double exactly (0.25 is; 0.1 is not): an exact value shows no rounding.
std::pair<int, bool> digitsOf(const std::string& text, double v) {
  std::string digits;
  for (char c : text.substr(0, text.find_first_of("eE")))
    if (std::isdigit(static_cast<unsigned char>(c)) && !(digits.empty() && c == '0')) digits += c;
  char expansion[64];  // glibc prints the exact decimal expansion: 41 significant digits
  std::snprintf(expansion, sizeof expansion, "%.40e", std::fabs(v));
  std::string exact;
  for (const char* p = expansion; *p && *p != 'e'; ++p)
    if (std::isdigit(static_cast<unsigned char>(*p))) exact += *p;
  const bool isExact = digits.size() <= exact.size() && exact.compare(0, digits.size(), digits) == 0 &&
                       exact.find_first_not_of('0', digits.size()) == std::string::npos;
  return {static_cast<int>(digits.size()), isExact};
}

/// The survey of a column's digits (TrajectoryDigits): the most significant digits of a value, its largest value and
/// where, its distinct inexact values (up to kDigitsEvidence).
struct ColumnDigits {
  int digits = 0;
  double largest = 0.0;
  int line = 0, column = 0;
  std::string text;
  std::vector<double> inexact;

  void add(const Field& f, int lineNo) {
    if (digits >= kFullDigits) return;  // written in full: never a short column, so nothing more to survey
    const std::optional<double> v = number(f);
    if (!v || *v == 0.0) return;
    const auto [n, exact] = digitsOf(f.text, *v);
    digits = std::max(digits, n);
    if (std::fabs(*v) > largest) largest = std::fabs(*v), line = lineNo, column = f.column, text = f.text;
    if (!exact && inexact.size() < kDigitsEvidence && std::find(inexact.begin(), inexact.end(), *v) == inexact.end())
      inexact.push_back(*v);
  }
  /// The column as a short one, if its values show that it was written with fewer than kFullDigits digits.
  std::optional<ShortColumn> shortColumn(const std::string& name) const {
    if (digits >= kFullDigits || inexact.size() < kDigitsEvidence) return std::nullopt;
    // Half a unit of the last digit written, at the column's largest value: the most a value was moved.
    const double rounding = 0.5 * std::pow(10.0, std::floor(std::log10(largest)) - digits + 1);
    return ShortColumn{name, digits, rounding, line, column, text, ""};
  }
};

/// The next line of `in` that holds data (not blank, not a `#` comment), without a trailing '\r'; counts lines.
bool nextDataLine(std::istream& in, std::string& line, int& lineNo) {
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    return true;
  }
  return false;
}

/// The reading of one trajectory file: its header, then its rows into a grid of (step, body) states, then the
/// checks of the whole (every body at every step) and the velocities the file does not give.
class TrajectoryReader {
 public:
  TrajectoryReader(const std::string& path, const Scene& scene)
      : problems_(path),
        scene_(scene),
        bodies_(scene.bodies.size()),
        samples_(static_cast<std::size_t>(scene.stepCount) + 1),
        states_(samples_ * bodies_),
        seen_(samples_ * bodies_, false),
        hasVelocity_(samples_ * bodies_, false) {}

  /// Reads `text` whole; raises every problem found (InputError) before returning.
  std::vector<BodyState> read(const std::string& text) {
    // A UTF-8 byte-order mark (spreadsheets on Windows write one) is not part of the first column's name: skipped.
    const std::string_view bom = "\xEF\xBB\xBF";
    std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
    readHeader(in);
    std::string line;
    while (nextDataLine(in, line, lineNo_)) readRow(split(line));
    checkEveryStepCovered();
    if (!problems_.empty()) problems_.raise();
    fillMissingVelocities();
    return std::move(states_);
  }

  /// The columns written with too few digits (ShortColumn), in the order of kStateColumns.
  std::vector<ShortColumn> shortColumns() const {
    std::vector<ShortColumn> out;
    for (const char* name : kStateColumns) {
      const auto it = digits_.find(name);
      if (it == digits_.end()) continue;
      if (const std::optional<ShortColumn> c = it->second.shortColumn(name)) out.push_back(*c);
    }
    if (at_.count("vx") && at_.count("vy")) return out;
    for (std::size_t i = 0, n = out.size(); i < n; ++i) {  // velocities from positions: two roundings over dt
      if (out[i].column != "x" && out[i].column != "y" && out[i].column != "z") continue;
      ShortColumn v = out[i];
      v.column = "v" + out[i].column, v.from = out[i].column, v.rounding = 2.0 * out[i].rounding / scene_.timeStep;
      out.push_back(v);
    }
    return out;
  }

 private:
  /// The header: known column names, each once, the required ones present.
  void readHeader(std::istream& in) {
    std::string line;
    if (nextDataLine(in, line, lineNo_)) {
      const std::vector<Field> head = split(line);
      width_ = head.size();
      for (std::size_t i = 0; i < head.size(); ++i) addColumn(head[i], i);
      for (const char* need : {"t", "body", "x", "y"})
        if (!at_.count(need))
          problems_.add(lineNo_, 1, "(header)", std::string("missing required column '") + need + "'");
    }
    if (width_ == 0) problems_.add(1, 1, "(file)", "empty: expected a header line naming the columns, e.g. t,body,x,y");
    if (!problems_.empty()) problems_.raise();
    if (scene_.hasRigid2D() && !at_.count("angle"))
      problems_.add(lineNo_, 1, "(header)", "the scene has boxes or polygons: the column 'angle' is required");
  }

  void addColumn(const Field& column, std::size_t index) {
    const std::string& name = column.text;
    if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end()) {
      const std::string near = closest(name);
      problems_.add(lineNo_, column.column, "(header)",
                    "unknown column '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                        "; the columns are " + kTrajectoryColumns);
    } else if (at_.count(name)) {
      problems_.add(lineNo_, column.column, "(header)", "column '" + name + "' is given twice");
    } else {
      at_[name] = index;
    }
  }

  /// One row: its fields are checked in the order of the columns t, body, x...omega, then its time is placed.
  void readRow(const std::vector<Field>& f) {
    if (f.size() != width_) {
      std::string why =
          "expected " + std::to_string(width_) + " fields (as in the header), found " + std::to_string(f.size());
      if (f.size() > width_) why += "; a decimal comma? numbers use a point: 0.5, not 0,5";
      problems_.add(lineNo_, 1, "(row)", why);
      return;
    }
    const std::optional<double> t = numberIn(f, "t");
    const std::size_t body = bodyOf(f[at_["body"]]);
    const std::optional<double> x = numberIn(f, "x"), y = numberIn(f, "y"), z = numberIn(f, "z"),
                                vx = numberIn(f, "vx"), vy = numberIn(f, "vy"), vz = numberIn(f, "vz"),
                                angle = numberIn(f, "angle"), omega = numberIn(f, "omega");
    if (!t || body == bodies_) return;
    const std::optional<std::size_t> step = stepOf(*t, f[at_["t"]]);
    if (!step) return;
    for (const char* name : kStateColumns)
      if (at_.count(name)) digits_[name].add(f[at_[name]], lineNo_);
    const std::size_t idx = *step * bodies_ + body;
    if (seen_[idx]) {
      problems_.add(lineNo_, f[at_["t"]].column, "t",
                    "body '" + scene_.bodies[body].name + "' has a second row at t = " + f[at_["t"]].text);
      return;
    }
    seen_[idx] = true;
    BodyState& s = states_[idx];
    s.position = Vec3(x.value_or(0.0), y.value_or(0.0), z.value_or(0.0));
    s.velocity = Vec3(vx.value_or(0.0), vy.value_or(0.0), vz.value_or(0.0));
    hasVelocity_[idx] = vx.has_value() && vy.has_value();
    s.angle = angle.value_or(0.0);
    s.angularVelocity = omega.value_or(0.0);
    if (isDivergedState(s)) firstDiverged_ = std::min(firstDiverged_, *step);
  }

  /// The number in column `name` of the row `f`; nullopt when the file has no such column or (a problem) the field
  /// is no finite number.
  std::optional<double> numberIn(const std::vector<Field>& f, const char* name) {
    const auto it = at_.find(name);
    if (it == at_.end()) return std::nullopt;
    const Field& field = f[it->second];
    const bool state = std::string_view(name) != "t";  // a state may be nan or inf: the run diverged there
    const std::optional<double> v = number(field, state);
    if (!v) {
      const bool comma = field.text.find(',') != std::string::npos || field.text.find(';') != std::string::npos;
      problems_.add(lineNo_, field.column, name,
                    std::string(state ? "expected a number" : "expected a finite number") + ", found '" + field.text +
                        "'" + (comma ? " (numbers use a point)" : ""));
    }
    return v;
  }

  /// The body a row is about: a name of the scene, or an index; bodies_ (and a problem) when neither.
  std::size_t bodyOf(const Field& bf) {
    std::size_t body = bodies_;
    for (std::size_t i = 0; i < bodies_; ++i)
      if (scene_.bodies[i].name == bf.text) body = i;
    if (body == bodies_) {
      std::size_t index = 0;
      const auto [ptr, ec] = std::from_chars(bf.text.data(), bf.text.data() + bf.text.size(), index);
      if (ec == std::errc() && ptr == bf.text.data() + bf.text.size() && index < bodies_) body = index;
    }
    if (body == bodies_) {
      std::string names;
      for (const Body& b : scene_.bodies) names += (names.empty() ? "" : ", ") + b.name;
      problems_.add(lineNo_, bf.column, "body",
                    "unknown body '" + bf.text + "'; the scene's bodies are " + names + " (or their indices 0.." +
                        std::to_string(bodies_ - 1) + ")");
    }
    return body;
  }

  /// The step k of a row's time t = k dt; nullopt (and a problem) when times decrease or t is before 0, between
  /// two steps or past the scene's duration.
  std::optional<std::size_t> stepOf(double t, const Field& tField) {
    const double dt = scene_.timeStep;
    const int tCol = tField.column;
    if (t < lastT_) {
      problems_.add(lineNo_, tCol, "t",
                    "times must not decrease: t = " + tField.text + " comes after t = " + lastTText_ + " (line " +
                        std::to_string(lastTLine_) + ")");
      return std::nullopt;
    }
    lastT_ = t, lastTLine_ = lineNo_, lastTText_ = tField.text;
    if (t < 0.0) {  // found by fuzzing: a negative step index would wrap around when made a size_t
      problems_.add(lineNo_, tCol, "t", "t = " + tField.text + " is before the start of the scene, t = 0");
      return std::nullopt;
    }
    const double k = std::round(t / dt);
    if (std::fabs(t - k * dt) > 1e-6 * dt + 1e-12 * std::fabs(t)) {
      problems_.add(lineNo_, tCol, "t",
                    "t = " + tField.text +
                        " is not a whole number of the scene's time steps (dt = " + std::to_string(dt) +
                        " s): write one row per body at every step t = k dt, "
                        "computed as k * dt (a wrong time step?)");
      return std::nullopt;
    }
    if (k >= static_cast<double>(samples_)) {
      problems_.add(
          lineNo_, tCol, "t",
          "t = " + tField.text + " is past the scene's duration, " + std::to_string(scene_.duration()) + " s");
      return std::nullopt;
    }
    return static_cast<std::size_t>(k);
  }

  /// Every body at every step up to the first that diverged, where a solver may stop writing (the first gap only, and
  /// only in a file without other problems).
  void checkEveryStepCovered() {
    for (std::size_t k = 0; k < std::min(samples_, firstDiverged_) && problems_.empty(); ++k)
      for (std::size_t b = 0; b < bodies_; ++b)
        if (!seen_[k * bodies_ + b]) {
          char when[64];
          std::snprintf(when, sizeof when, "%.9g", static_cast<double>(k) * scene_.timeStep);
          problems_.add(lineNo_, 1, "(file)",
                        "no row for body '" + scene_.bodies[b].name + "' at t = " + when + " s (step " +
                            std::to_string(k) + " of " + std::to_string(samples_ - 1) +
                            "): the trajectory must cover every step of the scene (or end after a step where it "
                            "diverged: a value that is nan, inf or beyond 1e12)");
          break;
        }
  }

  /// Velocities a file does not give: backward differences (exact for x += v_new dt), the initial one at t = 0.
  void fillMissingVelocities() {
    const double dt = scene_.timeStep;
    for (std::size_t k = 0; k < samples_; ++k)
      for (std::size_t b = 0; b < bodies_; ++b) {
        const std::size_t idx = k * bodies_ + b;
        if (hasVelocity_[idx]) continue;
        states_[idx].velocity =
            k == 0 ? scene_.bodies[b].velocity : Vec3((states_[idx].position - states_[idx - bodies_].position) / dt);
      }
  }

  Problems problems_;
  const Scene& scene_;
  const std::size_t bodies_;
  const std::size_t samples_;              // steps + 1: t = 0 to the scene's duration
  std::map<std::string, std::size_t> at_;  // a column's name to its place in a row
  std::size_t width_ = 0;                  // fields a row has (the header's)
  int lineNo_ = 0;                         // the line being read
  std::vector<BodyState> states_;          // at step k, body b: [k * bodies_ + b]
  std::vector<bool> seen_;
  std::vector<bool> hasVelocity_;
  std::map<std::string, ColumnDigits> digits_;  // the survey of each state column's digits
  std::size_t firstDiverged_ =
      SIZE_MAX;          // the first step with a diverged row (isDivergedState): the file may end there
  double lastT_ = -1.0;  // the previous row's time, its line and its text (times must not decrease)
  int lastTLine_ = 0;
  std::string lastTText_;
};
}  // namespace

Trajectory parseTrajectoryCsv(const std::string& text, const std::string& path, const Scene& scene,
                              const std::string& profile, std::vector<ShortColumn>* shortColumns) {
  Trajectory tr;
  tr.profile = profile;
  tr.dt = scene.timeStep;
  tr.bodyCount = scene.bodies.size();
  TrajectoryReader reader(path, scene);
  tr.states = reader.read(text);
  tr.settings = "read from " + path;
  if (shortColumns) *shortColumns = reader.shortColumns();
  return tr;
}

Trajectory readTrajectoryCsv(const std::string& path, const Scene& scene, const std::string& profile,
                             std::vector<ShortColumn>* shortColumns) {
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
  if (s.find('\0') != std::string::npos)
    throw InputError({path + ":1:1: (file): not a text file (it contains NUL bytes)"});
  return parseTrajectoryCsv(s, path, scene, profile, shortColumns);
}

}  // namespace pba::crosscheck
