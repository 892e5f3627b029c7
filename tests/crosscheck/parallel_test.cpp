// SPDX-License-Identifier: MIT
// `crosscheck run -j N`: a worker's message (CBOR) is bit-exact and holds sampled states, not every one; the report
// and stdout do not depend on N, an engine crash costs its profile's rows (exit 3), progress is one line per case,
// and neither Ctrl-C, SIGTERM, SIGHUP nor kill -9 leaves a worker behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "crosscheck/metrics/metrics.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/workers/parallel.h"
#include "crosscheck/workers/result_message.h"
#include "shell.h"

extern char** environ;

namespace fs = std::filesystem;

namespace pba::crosscheck {
namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

Result run(const fs::path& dir, const std::string& args, const std::string& env = "") {
  return pba::testing::shell(dir, env + " '" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' " + args);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
// The message keeps every double bit for bit, and a NaN a NaN (the report prints every NaN as "").
bool sameDouble(double a, double b) { return sameBits(a, b) || (std::isnan(a) && std::isnan(b)); }

void expectSameBits(const BodyState& a, const BodyState& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(sameBits(a.position[i], b.position[i]));
    EXPECT_TRUE(sameBits(a.velocity[i], b.velocity[i]));
  }
  EXPECT_TRUE(sameBits(a.angle, b.angle));
  EXPECT_TRUE(sameBits(a.angularVelocity, b.angularVelocity));
}

void expectSame(const SampledStates& a, const SampledStates& b) {
  EXPECT_EQ(a.every, b.every);
  EXPECT_EQ(a.bodyCount, b.bodyCount);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t k = 0; k < a.states.size(); ++k) expectSameBits(a.states[k], b.states[k]);
}

void expectSame(const SceneResult& a, const SceneResult& b) {
  EXPECT_EQ(a.profiles, b.profiles);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const ReportedRun &x = a.runs[i], &y = b.runs[i];
    EXPECT_EQ(std::tie(x.profile, x.status, x.message, x.settings, x.bodyCount, x.sampleCount),
              std::tie(y.profile, y.status, y.message, y.settings, y.bodyCount, y.sampleCount));
    EXPECT_TRUE(sameBits(x.dt, y.dt));
    expectSame(x.csv, y.csv);
    for (const PlotCurves ReportedRun::*series : {&ReportedRun::heights, &ReportedRun::angles}) {
      EXPECT_EQ((x.*series).every, (y.*series).every);
      ASSERT_EQ((x.*series).curves.size(), (y.*series).curves.size());
      for (std::size_t c = 0; c < (x.*series).curves.size(); ++c) {
        const std::vector<double>&u = (x.*series).curves[c], &v = (y.*series).curves[c];
        ASSERT_EQ(u.size(), v.size());
        for (std::size_t k = 0; k < u.size(); ++k) EXPECT_TRUE(sameBits(u[k], v[k]));
      }
    }
    expectSame(x.replay, y.replay);
  }
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const Row &x = a.rows[i], &y = b.rows[i];
    EXPECT_EQ(std::tie(x.scene, x.engine, x.check, x.quantity, x.unit, x.verdict, x.note, x.checkIndex),
              std::tie(y.scene, y.engine, y.check, y.quantity, y.unit, y.verdict, y.note, y.checkIndex));
    EXPECT_TRUE(sameDouble(x.measured, y.measured) && sameDouble(x.reference, y.reference) &&
                sameDouble(x.deviation, y.deviation) && sameDouble(x.tolerance, y.tolerance))
        << x.scene << " " << x.engine << " " << x.check << " " << x.quantity;
  }
}

// Every file under `a` and `b`, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
  return files;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A scene whose only check fails (F4 is not exact): failures on stdout for the order test.
void writeFailingScene(const fs::path& p, const std::string& name, double duration) {
  std::ofstream(p) << "name = \"" << name << "\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.001\nduration = " << duration
                   << "\n"
                   << "[[bodies]]\nname = \"b\"\nshape = \"particle\"\nmass = 1.0\nposition = [0, 10, 0]\n"
                   << "[[checks]]\nmetric = \"trajectory\"\nbody = \"b\"\nprofiles = [\"core\", \"core-symplectic\"]\n"
                   << "reference = \"analytic\"\ntolerance = \"1e-6\"\nwhy = \"must fail\"\n";
}

// Oracle: the message's contract: decode(encode(r)) is r, every double bit for bit: those of real runs, and the
// ones a 64-bit float needs care for (-0, subnormals, the largest, infinities, values a 32-bit float rounds).
TEST(Codec, RoundTripOfARealResultIsBitExact) {
  const std::vector<SceneFile> files = loadSuite({"bounce_e08"}, PBA_SCENES_DIR);
  ASSERT_EQ(files.size(), 1u);
  SceneResult r = runScene(files[0], {});
  ASSERT_FALSE(r.runs.empty());
  ASSERT_FALSE(r.rows.empty());
  static const char odd[] = "odd \0 bytes, \xff and \"quotes\"";
  r.rows.front().note = std::string(odd, sizeof odd - 1);  // strings are bytes, not text
  r.rows.front().measured = std::numeric_limits<double>::quiet_NaN();
  r.rows.front().reference = -0.0;
  using L = std::numeric_limits<double>;
  BodyState& s = r.runs.front().csv.states.front();
  s.position = Vec3(-0.0, L::denorm_min(), L::max());
  s.velocity = Vec3(L::infinity(), -L::infinity(), 0.1);
  s.angle = -L::min();
  s.angularVelocity = 1.0f + 1e-30;
  ASSERT_GT(r.runSeconds.count("core"), 0u);  // each profile's runs timed, the references' too
  EXPECT_GT(r.runSeconds.at("core"), 0.0);
  const std::string bytes = encodeResult(r);
  const SceneResult d = decodeResult(bytes, files[0]);
  EXPECT_EQ(d.file.scene.name, "bounce_e08");
  EXPECT_EQ(d.runSeconds, r.runSeconds);
  expectSame(r, d);
  EXPECT_TRUE(std::isnan(d.rows.front().measured));
  EXPECT_EQ(encodeResult(d), bytes);

  // Read from a source that gives a few bytes at a time (a pipe): the same bytes.
  std::size_t at = 0;
  const std::string piped = readMessage(ByteSource([&](char* to, std::size_t n) {
                                          const std::size_t k = std::min({n, bytes.size() - at, std::size_t{7}});
                                          std::memcpy(to, bytes.data() + at, k);
                                          at += k;
                                          return k;
                                        }),
                                        bytes.size());
  EXPECT_EQ(piped, bytes);
}

std::string cbor(const nlohmann::json& j) {
  const std::vector<std::uint8_t> b = nlohmann::json::to_cbor(j);
  return std::string(b.begin(), b.end());
}

// Oracle: bytes cut anywhere, followed by more, not CBOR, of another version, with a field missing or of another
// type, or with states that do not fill the scene's bodies, are refused with std::runtime_error.
TEST(Codec, TruncatedOrBadBytesThrow) {
  const std::vector<SceneFile> files = loadSuite({"free_fall"}, PBA_SCENES_DIR);
  const std::string bytes = encodeResult(runScene(files[0], {"core"}));
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{8}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(decodeResult(bytes.substr(0, n), files[0]), std::runtime_error) << n;
  EXPECT_THROW(decodeResult(bytes + "x", files[0]), std::runtime_error);
  EXPECT_THROW(decodeResult("PBAR\x01garbage", files[0]), std::runtime_error);
  EXPECT_THROW(decodeResult(cbor(42), files[0]), std::runtime_error);
  const nlohmann::json good = nlohmann::json::from_cbor(bytes);
  auto refused = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    EXPECT_THROW(decodeResult(cbor(j), files[0]), std::runtime_error) << j.dump().substr(0, 200);
  };
  refused([](nlohmann::json& j) { j["version"] = kResultMessageVersion + 1; });
  refused([](nlohmann::json& j) { j.erase("rows"); });
  refused([](nlohmann::json& j) { j["rows"] = "rows"; });
  refused([](nlohmann::json& j) { j["rows"][0]["measured"] = "1.0"; });
  refused([](nlohmann::json& j) { j["runs"][0]["status"] = 9; });
  refused([](nlohmann::json& j) { j["runs"][0]["csv"]["states"].erase(0); });  // 7 doubles short
  refused([](nlohmann::json& j) { j["runs"][0]["bodyCount"] = 2; });           // the scene has 1
  refused([](nlohmann::json& j) { j["runs"][0]["replay"]["every"] = 0; });
  refused([](nlohmann::json& j) { j.erase("run_seconds"); });
  refused([](nlohmann::json& j) { j["run_seconds"] = 1.0; });
  refused([](nlohmann::json& j) { j["run_seconds"] = {{"core", "fast"}}; });
  // An array that says it holds 2^60 elements: refused at the end of the bytes, without a huge allocation.
  EXPECT_THROW(decodeResult(std::string("\x9b\x10\0\0\0\0\0\0\0\x01", 10), files[0]), std::runtime_error);
}

// Oracle: a message longer than the bound is refused, and the source is still read to its end (a worker is then
// judged by how it exits, not left blocked on a full pipe).
TEST(Codec, ReadMessageRefusesMoreThanItsBound) {
  std::size_t left = 1000000;
  const ByteSource source = [&](char* to, std::size_t n) {
    const std::size_t k = std::min(n, left);
    std::memset(to, 'x', k);
    left -= k;
    return k;
  };
  EXPECT_THROW(readMessage(source, 1000), std::runtime_error);
  EXPECT_EQ(left, 0u);
}

// A run's message in memory: writeRun() into a string, readRun() from it a few bytes at a time (a pipe).
std::string runBytes(const Trajectory& tr) {
  std::string bytes;
  writeRun(tr, [&](const char* p, std::size_t n) { bytes.append(p, n); });
  return bytes;
}
Trajectory readRunFrom(const std::string& bytes) {
  std::size_t at = 0;
  return readRun([&](char* to, std::size_t n) {
    const std::size_t k = std::min({n, bytes.size() - at, std::size_t{4099}});
    std::memcpy(to, bytes.data() + at, k);
    at += k;
    return k;
  });
}

// Oracle: the contract of a run ahead (parallel.h): the run comes back whole, every double bit for bit (those of
// a real run, and -0, subnormals, the largest, infinities, a NaN's bits), its strings as bytes.
TEST(Codec, ARunAheadComesBackBitForBit) {
  const SceneFile file = loadSuite({"head_on"}, PBA_SCENES_DIR).front();
  Trajectory tr = runProfile(file.scene, "bullet");
  ASSERT_TRUE(tr.ok());
  ASSERT_GT(tr.states.size(), 1000u);
  static const char odd[] = "odd \0 bytes, \xff";
  tr.message = std::string(odd, sizeof odd - 1);
  using L = std::numeric_limits<double>;
  tr.states[1].position = Vec3(-0.0, L::denorm_min(), L::max());
  tr.states[1].velocity = Vec3(L::infinity(), -L::infinity(), L::quiet_NaN());
  tr.states[1].angle = -L::min();
  const Trajectory back = readRunFrom(runBytes(tr));
  EXPECT_EQ(std::tie(back.profile, back.status, back.message, back.settings, back.bodyCount),
            std::tie(tr.profile, tr.status, tr.message, tr.settings, tr.bodyCount));
  EXPECT_TRUE(sameBits(back.dt, tr.dt));
  EXPECT_GT(tr.seconds, 0.0);  // runProfile() timed it
  EXPECT_TRUE(sameBits(back.seconds, tr.seconds));
  ASSERT_EQ(back.states.size(), tr.states.size());
  for (std::size_t k = 0; k < tr.states.size(); ++k) expectSameBits(back.states[k], tr.states[k]);
  Trajectory none;  // an n/a run: no state, no body
  none.status = RunStatus::NotApplicable;
  EXPECT_EQ(readRunFrom(runBytes(none)).status, RunStatus::NotApplicable);
}

// Oracle: a run's message cut anywhere, followed by more, of another kind, with a status out of range or states
// that do not fill its bodies is refused with std::runtime_error (the case then makes the run itself).
TEST(Codec, ABadRunMessageIsRefused) {
  Trajectory tr;
  tr.profile = "core";
  tr.bodyCount = 2;
  tr.states.resize(6);
  const std::string bytes = runBytes(tr);
  for (std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(readRunFrom(bytes.substr(0, n)), std::runtime_error) << n;
  EXPECT_THROW(readRunFrom(bytes + "x"), std::runtime_error);
  std::string other = bytes;
  other[0] = 'q';
  EXPECT_THROW(readRunFrom(other), std::runtime_error);
  std::string status = bytes;
  status[8] = 9;  // the status follows the 8 bytes of the magic
  EXPECT_THROW(readRunFrom(status), std::runtime_error);
  tr.states.resize(5);
  EXPECT_THROW(readRunFrom(runBytes(tr)), std::runtime_error);
}

// The runs a scene's runScene() starts, in order (RunWatch::starting).
std::vector<RunKey> runsStarted(const SceneFile& file, PreloadedRuns preloaded = {}) {
  std::vector<RunKey> started;
  RunWatch watch;
  watch.starting = [&](const RunKey& key) { started.push_back(key); };
  runScene(file, {}, &watch, std::move(preloaded));
  return started;
}
bool sameKeys(std::vector<RunKey> a, std::vector<RunKey> b) {
  const auto same = [](const RunKey& x, const RunKey& y) { return !(x < y) && !(y < x); };
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), same);
}

// Oracle: the plan of a split scene is the runs its case makes: on every suite scene without a dt sweep (whose
// runs at other time steps are not planned) and light enough for a unit test, plannedRuns() is exactly the runs
// runScene() starts, each once (no run ahead is wasted); with them preloaded, runScene() starts none and its result
// is the same. The scenes include F16 sweeps (bounce_e08, box_drop_tilted) and windows (`until`).
TEST(Parallel, ThePlannedRunsAreTheRunsASceneMakes) {
  int compared = 0;
  for (const SceneFile& file : loadSuite({}, PBA_SCENES_DIR)) {
    const bool sweep =
        std::any_of(file.checks.begin(), file.checks.end(), [](const CheckSpec& c) { return !c.dts.empty(); });
    if (sweep || static_cast<double>(file.scene.bodies.size()) * file.scene.stepCount > 2e4) continue;
    const std::vector<RunKey> planned = plannedRuns(file, {});
    const std::vector<RunKey> started = runsStarted(file);
    EXPECT_TRUE(sameKeys(planned, started))
        << file.scene.name << ": " << planned.size() << " planned, " << started.size() << " started";
    PreloadedRuns preloaded;
    const RunCache cache(file.scene);
    for (const RunKey& key : planned) preloaded.emplace_back(key, runProfile(cache.sceneOf(key), key.profile));
    EXPECT_TRUE(runsStarted(file, preloaded).empty()) << file.scene.name;
    expectSame(runScene(file, {}, nullptr, std::move(preloaded)), runScene(file, {}));
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

// Oracle: F16: a core profile at the scene's own number of passes is the run without a sweep, one run.
TEST(Parallel, TheScenesOwnPassesAreTheRunWithoutASweep) {
  const SceneFile file = loadSuite({"bounce_e08"}, PBA_SCENES_DIR).front();
  RunCache cache(file.scene);
  const RunKey plain = cache.keyOf("core", file.scene.timeStep);
  cache.setCorePasses(file.scene.core.collisionPasses);
  const RunKey own = cache.keyOf("core", file.scene.timeStep);
  EXPECT_TRUE(sameKeys({plain}, {own}));
  cache.setCorePasses(file.scene.core.collisionPasses + 1);
  EXPECT_EQ(cache.keyOf("core", file.scene.timeStep).passes, file.scene.core.collisionPasses + 1);
  EXPECT_EQ(cache.keyOf("bullet", file.scene.timeStep).passes, 0);  // passes are core's only
}

// Oracle: issue 13: a worker sends what the report uses, not every state. bounce_e08 (10 000 steps, one body):
// the trajectory CSV keeps one state in sampleEvery and the replay its frames, each the run's own state at that step,
// the height plot one value per sample, at most kPlotPoints + 1; the message is less than a third of the states.
TEST(Codec, AWorkerSendsTheSampledStatesNotEveryState) {
  const SceneFile file = loadSuite({"bounce_e08"}, PBA_SCENES_DIR).front();
  const SceneResult r = runScene(file, {"core", "core-symplectic"});
  std::size_t everyState = 0;
  for (const ReportedRun& run : r.runs) {
    const Trajectory full = runProfile(file.scene, run.profile);
    everyState += full.states.size() * sizeof(BodyState);
    ASSERT_TRUE(run.ok()) << run.profile;
    EXPECT_EQ(run.sampleCount, full.sampleCount());
    EXPECT_EQ(run.csv.every, static_cast<std::size_t>(file.scene.sampleEvery));
    EXPECT_GT(run.replay.count(), 1u);
    const HeightFrame ground = HeightFrame::of(file.scene, 0);
    ASSERT_EQ(run.heights.curves.size(), 1u);
    EXPECT_LE(run.heights.curves[0].size(), kPlotPoints + 1);
    EXPECT_GE(run.heights.curves[0].size(), kPlotPoints);
    for (std::size_t k = 0; k < run.heights.curves[0].size(); ++k)
      EXPECT_TRUE(sameBits(run.heights.curves[0][k], ground.height(full.at(k * run.heights.every, 0))));
    EXPECT_TRUE(run.angles.curves.empty());  // no 2D rigid body: no angle plot
    for (const SampledStates* s : {&run.csv, &run.replay}) {
      ASSERT_GT(s->count(), 0u);
      for (std::size_t k = 0; k < s->count(); ++k) expectSameBits(s->at(k, 0), full.at(s->step(k), 0));
    }
    EXPECT_GE(run.csv.step(run.csv.count() - 1) + run.csv.every, full.sampleCount());  // to the end of the run
  }
  EXPECT_LT(encodeResult(r).size() * 3, everyState);
}

// Oracle: the task: output identical for any -j (every report file, stdout with its failures in suite order), and
// --in-process (the debugging path) writes the same. A slow failing scene first: with -j 2 the fast failing one
// after it finishes before it, and its failures must still be printed after the slow one's.
TEST(Parallel, ReportAndStdoutDoNotDependOnJobs) {
  const fs::path d = freshDir("parallel_same");
  writeFailingScene(d / "wrong_slow.toml", "wrong_slow", 60.0);
  writeFailingScene(d / "wrong_fast.toml", "wrong_fast", 0.1);
  const std::string scenes =
      "wrong_slow.toml wrong_fast.toml free_fall head_on box_drop_flat spring_oscillator torque bounce_e08";
  const Result one = run(d, "run " + scenes + " --out r1 -j 1");
  const Result two = run(d, "run " + scenes + " --out r2 -j 2");
  const Result in = run(d, "run " + scenes + " --out r0 --in-process");
  EXPECT_EQ(one.code, 1) << one.out << one.err;
  EXPECT_EQ(two.code, 1) << two.out << two.err;
  EXPECT_EQ(in.code, 1) << in.out << in.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out, in.out);
  EXPECT_LT(one.out.find("fail: wrong_slow "), one.out.find("fail: wrong_fast ")) << one.out;
  const auto files = tree(d / "r1");
  EXPECT_GT(files.size(), 10u);
  EXPECT_TRUE(files == tree(d / "r2"));
  EXPECT_TRUE(files == tree(d / "r0"));
}

// Oracle: issue 16 item 4, "without changing any result": with every scene split (CROSSCHECK_TEST_SPLIT=0: its runs
// made ahead in workers of their own, then its case), every report file and stdout are those of -j 1, on scenes with
// F16 sweeps, windows, a dt sweep (runs no plan foresees) and failures. The run prints its wall time.
TEST(Parallel, SplitScenesGiveTheSameReport) {
  const fs::path d = freshDir("parallel_split");
  writeFailingScene(d / "wrong_fast.toml", "wrong_fast", 0.1);
  const std::string scenes = "wrong_fast.toml bounce_e08 box_drop_tilted point_force dt_sweep head_on";
  const Result one = run(d, "run " + scenes + " --out r1 -j 1");
  const Result split = run(d, "run " + scenes + " --out r2 -j 2", "CROSSCHECK_TEST_SPLIT=0");
  EXPECT_EQ(one.code, 1) << one.out << one.err;
  EXPECT_EQ(split.code, 1) << split.out << split.err;
  EXPECT_EQ(one.out, split.out);
  const auto files = tree(d / "r1");
  EXPECT_GT(files.size(), 10u);
  EXPECT_TRUE(files == tree(d / "r2"));
  EXPECT_NE(split.err.find("crosscheck: 6 scene(s) in "), std::string::npos) << split.err;
  EXPECT_NE(split.err.find(" s of wall time (-j 2): loading "), std::string::npos) << split.err;
  // Where the running went, the runs made ahead included: every profile of these scenes that ran is named.
  for (const Result* r : {&one, &split}) {
    const std::size_t at = r->err.find("crosscheck: engine runs ");
    ASSERT_NE(at, std::string::npos) << r->err;
    const std::string line = r->err.substr(at, r->err.find('\n', at) - at);
    for (const char* profile : {" core ", " bullet ", " ode ", " analytic "})
      EXPECT_NE(line.find(profile), std::string::npos) << profile << " in " << line;
  }
}

// Oracle: the task: not on a terminal, one "[k/N] <scene> (1.23 s)" line per case, k = 1..N, every scene once.
TEST(Parallel, ProgressIsOneLinePerCaseWhenNotATerminal) {
  const fs::path d = freshDir("parallel_progress");
  const std::vector<std::string> scenes = {"free_fall", "bounce_e08", "head_on", "torque"};
  const Result r = run(d, "run free_fall bounce_e08 head_on torque --engine core --out rep -j 2");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  // "[k/4] <scene> (s.ss s)", read without std::regex (GCC 12 at -O1 warns inside <regex>, and -Werror is on).
  std::set<std::string> seen;
  std::size_t k = 0;
  for (const std::string& l : lines(r.err)) {
    if (l.rfind("[", 0) != 0) continue;
    unsigned index = 0;
    char name[64] = {}, close = 0;
    double seconds = 0.0;
    int used = 0;
    ASSERT_EQ(std::sscanf(l.c_str(), "[%u/4] %63s (%lf s%c%n", &index, name, &seconds, &close, &used), 4) << l;
    EXPECT_EQ(close, ')') << l;
    EXPECT_EQ(static_cast<std::size_t>(used), l.size()) << l;
    EXPECT_EQ(l[l.size() - 6], '.') << l << ": seconds with two decimals";
    EXPECT_EQ(index, ++k);
    seen.insert(name);
  }
  EXPECT_EQ(k, 4u) << r.err;
  EXPECT_EQ(seen, std::set<std::string>(scenes.begin(), scenes.end()));
}

// Oracle: the task: on a terminal, one line rewritten in place, ended by a newline.
TEST(Parallel, ProgressOnATerminalIsOneUpdatedLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p(f, true);
  p.update({1, 1, 3, 2, 0.5, false}, "free_fall");
  p.update({0, 2, 3, 1, 0.7, false}, "bounce_e08");
  p.finish();
  std::rewind(f);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), "\r\033[K[1/3] free_fall (2 running)\r\033[K[2/3] bounce_e08 (1 running)\n");
}

// The rows of checks.csv, without the header.
std::vector<std::string> csvRows(const fs::path& report) {
  std::vector<std::string> rows = lines(slurp(report / "checks.csv"));
  if (!rows.empty()) rows.erase(rows.begin());
  return rows;
}

// A row of checks.csv without its last column, the use: it then ends with the verdict.
std::string withoutUse(const std::string& row) { return row.substr(0, row.rfind(',')); }

// Oracle: issue 12 item 7: an engine that crashes costs its own rows only. With bullet crashing inside its first
// step, bullet's rows of the scene are verdict error with a note naming the signal, and every other row, and every
// trajectory file of the other profiles, is byte for byte the run without the crash; the run exits 3.
void expectCrashCostsItsProfileOnly(const std::string& how, const std::string& signalText,
                                    const std::string& env = "") {
  const fs::path d = freshDir("parallel_crash_" + how + (env.empty() ? "" : "_split"));
  const std::string scenes = "run free_fall dt_sweep bounce_e08 -j 2 --out ";
  const Result clean = run(d, scenes + "clean");
  const Result r = run(d, scenes + "rep", env + " CROSSCHECK_TEST_CRASH=free_fall:bullet:" + how);
  ASSERT_EQ(clean.code, 0) << clean.out << clean.err;
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const std::string note = "the engine crashed: killed by signal " + signalText + " in step 1";
  EXPECT_NE(r.out.find("error: free_fall bullet trajectory(ball) vs core-symplectic "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(" + note + ")"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal"), std::string::npos) << r.out;
  EXPECT_NE(slurp(d / "rep" / "results.json").find(note), std::string::npos);
  std::vector<std::string> expected, bullet;
  for (const std::string& l : csvRows(d / "clean")) {
    if (l.rfind("free_fall,bullet,", 0) != 0) expected.push_back(l);
  }
  std::vector<std::string> rows = csvRows(d / "rep"), others;
  for (const std::string& l : rows) (l.rfind("free_fall,bullet,", 0) == 0 ? bullet : others).push_back(l);
  EXPECT_EQ(others, expected);
  ASSERT_FALSE(bullet.empty());
  for (const std::string& l : bullet) EXPECT_EQ(withoutUse(l).substr(withoutUse(l).size() - 6), ",error") << l;
  const auto ofFreeFall = [](const std::string& l) { return l.rfind("free_fall,", 0) == 0; };
  EXPECT_GT(std::count_if(expected.begin(), expected.end(), ofFreeFall), 3) << "free_fall's other profiles have rows";
  const fs::path trajectories = d / "rep" / "trajectories" / "free_fall";
  EXPECT_FALSE(fs::exists(trajectories / "bullet.csv"));
  for (const char* p : {"core.csv", "analytic.csv", "ode.csv"})
    EXPECT_EQ(slurp(trajectories / p), slurp(d / "clean" / "trajectories" / "free_fall" / p)) << p;
  EXPECT_TRUE(tree(d / "rep" / "trajectories" / "dt_sweep") == tree(d / "clean" / "trajectories" / "dt_sweep"));
}

TEST(Parallel, SegfaultingEngineCostsItsProfileOnly) {
  expectCrashCostsItsProfileOnly("segv", "11 (Segmentation fault)");
}
TEST(Parallel, AbortingEngineCostsItsProfileOnly) { expectCrashCostsItsProfileOnly("abort", "6 (Aborted)"); }
// The same in a split scene: the run ahead that crashed is not sent, the case makes it under its watch.
TEST(Parallel, AbortingEngineInASplitSceneCostsItsProfileOnly) {
  expectCrashCostsItsProfileOnly("abort", "6 (Aborted)", "CROSSCHECK_TEST_SPLIT=0");
}

// Oracle: the task: a worker killed outside any engine run (here after the scene's runs, before its checks) is
// that scene's internal error: one "internal" row per profile; the rest runs, the report is written, exit 3.
TEST(Parallel, CrashOutsideAnEngineRunIsAnInternalErrorOfItsScene) {
  const fs::path d = freshDir("parallel_crash_harness");
  const Result r = run(d, "run free_fall bounce_e08 --out rep -j 2", "CROSSCHECK_TEST_CRASH=free_fall:harness:abort");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const std::string note = "internal error: the worker running this scene was killed by signal 6 (Aborted)";
  EXPECT_NE(r.out.find("error: free_fall core internal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(note), std::string::npos) << r.out;
  int internal = 0, passes = 0;
  for (const std::string& l : csvRows(d / "rep")) {
    if (l.rfind("free_fall,", 0) == 0) {
      EXPECT_NE(l.find(",internal,"), std::string::npos) << l;
      EXPECT_EQ(withoutUse(l).substr(withoutUse(l).size() - 6), ",error") << l;
      ++internal;
    }
    if (l.rfind("bounce_e08,", 0) == 0) {
      EXPECT_EQ(l.find(",error"), std::string::npos) << l;
      passes += withoutUse(l).substr(withoutUse(l).size() - 5) == ",pass";
    }
  }
  EXPECT_GT(internal, 0);
  EXPECT_GT(passes, 5);
  EXPECT_TRUE(fs::exists(d / "rep" / "trajectories" / "bounce_e08" / "core.csv"));
  EXPECT_FALSE(fs::exists(d / "rep" / "trajectories" / "free_fall"));
}

// Oracle: docs/cli.md exit code 4 for bad command lines: -j must be at least 1.
TEST(Parallel, JobsBelowOneIsBadInput) {
  const fs::path d = freshDir("parallel_jobs");
  EXPECT_EQ(run(d, "run free_fall -j 0").code, 4);
  EXPECT_EQ(run(d, "run free_fall --jobs x").code, 4);
  EXPECT_FALSE(fs::exists(d / "reports"));
}

// Starts `crosscheck --scenes <suite> <args>` in a process group of its own (what is left of it can be asked for
// by the group), its stdout and stderr in out.txt and err.txt of `d`, the stop signals at their defaults.
pid_t startRun(const fs::path& d, std::vector<std::string> args) {
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, (d / "out.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&io, 2, (d / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int sig : kStopSignals) sigaddset(&defaults, sig);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  args.insert(args.begin(), {PBA_CROSSCHECK_EXE, "--scenes", PBA_SCENES_DIR});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, PBA_CROSSCHECK_EXE, &io, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  posix_spawnattr_destroy(&attr);
  return error == 0 ? pid : -1;
}

// The processes whose parent is `parent` (from /proc/<pid>/stat: "pid (comm) state ppid ..."), with their state.
std::map<pid_t, char> childrenOf(pid_t parent) {
  std::map<pid_t, char> children;
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = slurp(e.path() / "stat");
    const std::size_t close = stat.rfind(')');
    char state = 0;
    int ppid = 0;
    if (close == std::string::npos || std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) != 2) continue;
    if (ppid == parent) children[std::stoi(name)] = state;
  }
  return children;
}

// Whether `pid` is still running: there and not a zombie (whoever reaps the orphans may not have yet).
bool running(pid_t pid) {
  const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z' && stat[close + 2] != 'X';
}

// Oracle: the task and issue 12 item 3: Ctrl-C, SIGTERM or SIGHUP during a parallel run exits 2 at once with the
// "interrupted" message, the previous report untouched, no temporary folder, and no process of the run left (the
// workers are killed and reaped).
void expectStoppedBy(int signal, const std::string& name) {
  const fs::path d = freshDir("parallel_stop_" + name);
  fs::create_directories(d / "D");
  std::ofstream(d / "D" / "marker") << "previous report\n";
  std::ofstream(d / "D" / pba::crosscheck::kReportMarker) << pba::crosscheck::reportMarkerText({"marker"});  // a report
  const pid_t pid = startRun(d, {"run", "--out", (d / "D").string(), "-j", "2"});
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  EXPECT_FALSE(childrenOf(pid).empty()) << "the run has no worker to stop";
  ASSERT_EQ(::kill(pid, signal), 0);
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  pid_t done = 0;
  while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(10))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << "crosscheck did not stop within 10 s of " << name;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3)) << name << " must wake the parent";
  ASSERT_TRUE(WIFEXITED(status)) << name << ": " << status;
  EXPECT_EQ(WEXITSTATUS(status), 2) << slurp(d / "out.txt") << slurp(d / "err.txt");
  EXPECT_NE(slurp(d / "out.txt")
                .find("crosscheck: interrupted; the previous report in " + (d / "D").string() + " was left as it was"),
            std::string::npos)
      << slurp(d / "out.txt");
  errno = 0;
  EXPECT_EQ(::kill(-pid, 0), -1) << "a process of the run is still there";
  EXPECT_EQ(errno, ESRCH);
  EXPECT_EQ(slurp(d / "D" / "marker"), "previous report\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d / "D"), fs::directory_iterator{}), 2);  // and the marker
  for (const fs::directory_entry& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().rfind(".crosscheck-", 0), std::string::npos) << e.path();
}

TEST(Parallel, InterruptKillsTheWorkersAndLeavesTheReport) { expectStoppedBy(SIGINT, "SIGINT"); }
TEST(Parallel, SigtermKillsTheWorkersAndLeavesTheReport) { expectStoppedBy(SIGTERM, "SIGTERM"); }
TEST(Parallel, SighupKillsTheWorkersAndLeavesTheReport) { expectStoppedBy(SIGHUP, "SIGHUP"); }

// Oracle: issue 12 item 3: after kill -9 of the main process mid-run (nothing of it can clean up), no worker is
// alive 2 s later. The two scenes take seconds each, far longer than the test waits.
TEST(Parallel, WorkersDieWithTheMainProcess) {
  const fs::path d = freshDir("parallel_kill9");
  const pid_t pid = startRun(d, {"run", "box_settle", "elastic_gas", "--out", (d / "rep").string(), "-j", "2"});
  ASSERT_GT(pid, 0);
  std::map<pid_t, char> workers;
  for (int i = 0; i < 500 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    workers = childrenOf(pid);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the workers are in their scenes' runs
  workers = childrenOf(pid);  // the two workers, and the engines' servers of their slots where there are (Jolt's)
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_GE(workers.size(), 2u) << "workers seen";
  std::this_thread::sleep_for(std::chrono::seconds(2));
  for (const auto& [worker, state] : workers) {
    EXPECT_FALSE(running(worker)) << "worker " << worker << " is still running 2 s after its parent was killed";
    if (running(worker)) ::kill(worker, SIGKILL);  // not left to burn the CPU for the rest of the tests
  }
}

// Oracle: an engine's server busy with a long run (Jolt's, box_settle: seconds of node) dies with the main process
// too: after kill -9 of the main process, none of its children or theirs is alive 2 s later.
TEST(Parallel, EngineServersDieWithTheMainProcess) {
  std::string served;
  for (const ProfileInfo& p : profileTable())
    if (p.keepsAServer && p.make && served.empty()) served = p.name;
  if (served.empty()) GTEST_SKIP() << "no engine with a server was built";
  const fs::path d = freshDir("parallel_kill9_servers");
  const pid_t pid = startRun(d, {"run", "box_settle", "--engine", served, "--out", (d / "rep").string(), "-j", "2"});
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // its runs ahead have started, the server's too
  std::map<pid_t, char> family = childrenOf(pid);
  for (const auto& [child, state] : childrenOf(pid))
    for (const auto& grandchild : childrenOf(child)) family.insert(grandchild);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_GE(family.size(), 2u) << "a worker and a server seen";
  std::this_thread::sleep_for(std::chrono::seconds(2));
  for (const auto& [process, state] : family) {
    EXPECT_FALSE(running(process)) << "process " << process << " is still running 2 s after the main one was killed";
    if (running(process)) ::kill(process, SIGKILL);
  }
}

}  // namespace
}  // namespace pba::crosscheck
