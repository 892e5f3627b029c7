// SPDX-License-Identifier: MIT
// A scene's result as CBOR and back (result_message.h).
#include "crosscheck/workers/result_message.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck {

const std::size_t kMaxResultMessageBytes = static_cast<std::size_t>(2 * detail::kMaxSceneRunBytes);
const std::size_t kMaxRunMessageBytes = static_cast<std::size_t>(detail::kMaxTrajectoryBytes);

namespace {
using Json = nlohmann::json;

constexpr std::size_t kDoublesPerState = 8;  // position, velocity, angle, angular velocity

// The row's verdict as the message carries it, and back: the one place that knows its type.
Json verdictJson(const Row& row) { return verdictText(row.verdict); }
void readVerdict(Row& row, const Json& j) {
  const std::string text = j.get<std::string>();
  const std::optional<Verdict> v = verdictFromText(text);
  if (!v) throw std::runtime_error("a row's verdict '" + text + "' is none of the verdicts");
  row.verdict = *v;
}

Json statesJson(const SampledStates& s) {
  std::vector<double> values;
  values.reserve(s.states.size() * kDoublesPerState);
  for (const BodyState& b : s.states)
    for (double v : {b.position.x(), b.position.y(), b.position.z(), b.velocity.x(), b.velocity.y(), b.velocity.z(),
                     b.angle, b.angularVelocity})
      values.push_back(v);
  return {{"every", s.every}, {"states", values}};
}

SampledStates statesOf(const Json& j, std::size_t bodyCount) {
  SampledStates s;
  s.every = j.at("every").get<std::size_t>();
  s.bodyCount = bodyCount;
  const std::vector<double> v = j.at("states").get<std::vector<double>>();
  if (s.every == 0) throw std::runtime_error("a sampling every 0 steps");
  const std::size_t states = v.size() / kDoublesPerState;
  if (v.size() % kDoublesPerState != 0 || (bodyCount == 0 ? states != 0 : states % bodyCount != 0))
    throw std::runtime_error("sampled states that do not fill " + std::to_string(bodyCount) + " bodies");
  for (std::size_t i = 0; i < v.size(); i += kDoublesPerState) {
    BodyState b;
    b.position = Vec3(v[i], v[i + 1], v[i + 2]);
    b.velocity = Vec3(v[i + 3], v[i + 4], v[i + 5]);
    b.angle = v[i + 6];
    b.angularVelocity = v[i + 7];
    s.states.push_back(b);
  }
  return s;
}

Json curvesJson(const PlotCurves& p) { return {{"every", p.every}, {"curves", p.curves}}; }

PlotCurves curvesOf(const Json& j) {
  PlotCurves p;
  p.every = j.at("every").get<std::size_t>();
  if (p.every == 0) throw std::runtime_error("a plot every 0 steps");
  p.curves = j.at("curves").get<std::vector<std::vector<double>>>();
  return p;
}

Json runJson(const ReportedRun& r) {
  return {{"profile", r.profile},
          {"status", static_cast<int>(r.status)},
          {"message", r.message},
          {"settings", r.settings},
          {"dt", r.dt},
          {"bodyCount", r.bodyCount},
          {"sampleCount", r.sampleCount},
          {"csv", statesJson(r.csv)},
          {"heights", curvesJson(r.heights)},
          {"angles", curvesJson(r.angles)},
          {"replay", statesJson(r.replay)}};
}

const Json& arrayAt(const Json& j, const char* key) {
  const Json& a = j.at(key);
  if (!a.is_array()) throw std::runtime_error(std::string("\"") + key + "\" is not an array");
  return a;
}

// A run of a scene of `bodies` bodies: its states, if any, are of that many bodies (the report draws them).
ReportedRun runOf(const Json& j, std::size_t bodies) {
  ReportedRun r;
  r.profile = j.at("profile").get<std::string>();
  const int status = j.at("status").get<int>();
  if (status < static_cast<int>(RunStatus::Ok) || status > static_cast<int>(RunStatus::Error))
    throw std::runtime_error("a run status " + std::to_string(status) + " that does not exist");
  r.status = static_cast<RunStatus>(status);
  r.message = j.at("message").get<std::string>();
  r.settings = j.at("settings").get<std::string>();
  r.dt = j.at("dt").get<double>();
  r.bodyCount = j.at("bodyCount").get<std::size_t>();
  r.sampleCount = j.at("sampleCount").get<std::size_t>();
  r.csv = statesOf(j.at("csv"), r.bodyCount);
  r.heights = curvesOf(j.at("heights"));
  r.angles = curvesOf(j.at("angles"));
  r.replay = statesOf(j.at("replay"), r.bodyCount);
  if (r.bodyCount != bodies && !(r.csv.states.empty() && r.replay.states.empty()))
    throw std::runtime_error("states of " + std::to_string(r.bodyCount) + " bodies in a scene of " +
                             std::to_string(bodies));
  return r;
}

Json rowJson(const Row& w) {
  return {{"scene", w.scene},
          {"engine", w.engine},
          {"check", w.check},
          {"quantity", w.quantity},
          {"measured", w.measured},
          {"reference", w.reference},
          {"deviation", w.deviation},
          {"tolerance", w.tolerance},
          {"unit", w.unit},
          {"verdict", verdictJson(w)},
          {"note", w.note},
          {"checkIndex", w.checkIndex},
          {"differ", w.mode == CheckMode::Differ}};
}

Row rowOf(const Json& j) {
  Row w;
  w.scene = j.at("scene").get<std::string>();
  w.engine = j.at("engine").get<std::string>();
  w.check = j.at("check").get<std::string>();
  w.quantity = j.at("quantity").get<std::string>();
  w.measured = j.at("measured").get<double>();
  w.reference = j.at("reference").get<double>();
  w.deviation = j.at("deviation").get<double>();
  w.tolerance = j.at("tolerance").get<double>();
  w.unit = j.at("unit").get<std::string>();
  readVerdict(w, j.at("verdict"));
  w.note = j.at("note").get<std::string>();
  w.checkIndex = j.at("checkIndex").get<std::size_t>();
  w.mode = j.at("differ").get<bool>() ? CheckMode::Differ : CheckMode::Agree;
  return w;
}
}  // namespace

namespace {
constexpr char kRunMagic[8] = {'p', 'b', 'a', '-', 'r', 'u', 'n', '1'};

/// What precedes a run message's strings and states.
struct RunHeader {
  char magic[8];
  std::int32_t status;
  double dt, seconds;
  std::uint64_t bodyCount, stateCount, profileBytes, messageBytes, settingsBytes;
};
static_assert(std::is_trivially_copyable_v<RunHeader>);
constexpr std::size_t kStateBytes = kDoublesPerState * sizeof(double);

/// Exactly `n` bytes of `read` at `to`, or a throw when it ends before.
void readExactly(const ByteSource& read, char* to, std::size_t n) {
  for (std::size_t got; n > 0; to += got, n -= got)
    if ((got = read(to, n)) == 0) throw std::runtime_error("a run's message is truncated");
}

std::string readString(const ByteSource& read, std::uint64_t n) {
  if (n > kMaxRunMessageBytes) throw std::runtime_error("a run's message has a string too long");
  std::string text(static_cast<std::size_t>(n), '\0');
  readExactly(read, text.data(), text.size());
  return text;
}

/// The states of a message are sent and read in pieces of this many, through a buffer that stays in the cache.
constexpr std::size_t kStatesPerPiece = 1024;
}  // namespace

void writeRun(const Trajectory& tr, const ByteSink& write) {
  RunHeader h{};
  std::memcpy(h.magic, kRunMagic, sizeof h.magic);
  h.status = static_cast<std::int32_t>(tr.status);
  h.dt = tr.dt;
  h.seconds = tr.seconds;
  h.bodyCount = tr.bodyCount;
  h.stateCount = tr.states.size();
  h.profileBytes = tr.profile.size();
  h.messageBytes = tr.message.size();
  h.settingsBytes = tr.settings.size();
  write(reinterpret_cast<const char*>(&h), sizeof h);
  for (const std::string* text : {&tr.profile, &tr.message, &tr.settings}) write(text->data(), text->size());
  std::vector<double> piece;
  piece.reserve(kStatesPerPiece * kDoublesPerState);
  for (std::size_t first = 0; first < tr.states.size(); first += kStatesPerPiece) {
    piece.clear();
    for (std::size_t i = first; i < std::min(first + kStatesPerPiece, tr.states.size()); ++i) {
      const BodyState& b = tr.states[i];
      for (double v : {b.position.x(), b.position.y(), b.position.z(), b.velocity.x(), b.velocity.y(), b.velocity.z(),
                       b.angle, b.angularVelocity})
        piece.push_back(v);
    }
    write(reinterpret_cast<const char*>(piece.data()), piece.size() * sizeof(double));
  }
}

Trajectory readRun(const ByteSource& read) {
  RunHeader h;
  readExactly(read, reinterpret_cast<char*>(&h), sizeof h);
  if (std::memcmp(h.magic, kRunMagic, sizeof h.magic) != 0) throw std::runtime_error("not a run's message");
  if (h.status < 0 || h.status > static_cast<std::int32_t>(RunStatus::Error))
    throw std::runtime_error("a run's status is out of range");
  if (h.stateCount > kMaxRunMessageBytes / kStateBytes) throw std::runtime_error("a run's message is too long");
  if (h.bodyCount == 0 ? h.stateCount != 0 : h.stateCount % h.bodyCount != 0)
    throw std::runtime_error("a run's states do not fill its bodies");
  Trajectory tr;
  tr.status = static_cast<RunStatus>(h.status);
  tr.dt = h.dt;
  tr.seconds = h.seconds;
  tr.bodyCount = static_cast<std::size_t>(h.bodyCount);
  tr.profile = readString(read, h.profileBytes);
  tr.message = readString(read, h.messageBytes);
  tr.settings = readString(read, h.settingsBytes);
  tr.states.resize(static_cast<std::size_t>(h.stateCount));
  std::vector<double> piece(kStatesPerPiece * kDoublesPerState);
  for (std::size_t first = 0; first < tr.states.size(); first += kStatesPerPiece) {
    const std::size_t count = std::min(kStatesPerPiece, tr.states.size() - first);
    readExactly(read, reinterpret_cast<char*>(piece.data()), count * kStateBytes);
    for (std::size_t i = 0; i < count; ++i) {
      const double* v = piece.data() + i * kDoublesPerState;
      BodyState& b = tr.states[first + i];
      b.position = Vec3(v[0], v[1], v[2]);
      b.velocity = Vec3(v[3], v[4], v[5]);
      b.angle = v[6];
      b.angularVelocity = v[7];
    }
  }
  char more;
  if (read(&more, 1) != 0) throw std::runtime_error("a run's message has more bytes");
  return tr;
}

std::string encodeResult(const SceneResult& r) {
  Json j = {{"version", kResultMessageVersion}, {"profiles", r.profiles}};
  j["runs"] = Json::array();
  j["rows"] = Json::array();
  for (const ReportedRun& run : r.runs) j["runs"].push_back(runJson(run));
  for (const Row& row : r.rows) j["rows"].push_back(rowJson(row));
  j["run_seconds"] = r.runSeconds;
  const std::vector<std::uint8_t> bytes = Json::to_cbor(j);
  return std::string(bytes.begin(), bytes.end());
}

SceneResult decodeResult(const std::string& bytes, const SceneFile& file) {
  try {
    const Json j = Json::from_cbor(bytes);  // strict: bytes after the message are an error too
    if (!j.is_object()) throw std::runtime_error("not a map");
    const int version = j.at("version").get<int>();
    if (version != kResultMessageVersion)
      throw std::runtime_error("version " + std::to_string(version) + ", not " + std::to_string(kResultMessageVersion));
    SceneResult r;
    r.file = file;
    r.profiles = j.at("profiles").get<std::vector<std::string>>();
    for (const Json& run : arrayAt(j, "runs")) r.runs.push_back(runOf(run, file.scene.bodies.size()));
    for (const Json& row : arrayAt(j, "rows")) r.rows.push_back(rowOf(row));
    const Json& seconds = j.at("run_seconds");
    if (!seconds.is_object()) throw std::runtime_error("run_seconds is not a map");
    r.runSeconds = seconds.get<std::map<std::string, double>>();
    return r;
  } catch (const Json::exception& e) {
    throw std::runtime_error(e.what());
  }
}

std::string readMessage(const ByteSource& read, std::size_t maxBytes) {
  std::string bytes;
  char piece[1 << 16];
  for (std::size_t n; (n = read(piece, sizeof piece)) > 0;) {
    if (bytes.size() + n > maxBytes) {
      while (read(piece, sizeof piece) > 0) {  // to its end, so that the worker is judged by how it exits
      }
      throw std::runtime_error("more than " + std::to_string(maxBytes) + " bytes");
    }
    bytes.append(piece, n);
  }
  return bytes;
}

}  // namespace pba::crosscheck
