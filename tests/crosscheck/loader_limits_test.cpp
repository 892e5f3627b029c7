// SPDX-License-Identifier: MIT
// The loader's whole-scene checks: bodies overlapping at the start, runs too large to keep, files too large to
// read (docs/bad-inputs.md); each message names file:line:col and the key, and says what to do.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/scene/trajectory_csv.h"
#include "loader_messages.h"

namespace pba::crosscheck {
namespace {
using pba::testing::errorsOf;
using pba::testing::hasMessageContaining;
namespace fs = std::filesystem;

std::string header(const std::string& extra = "", const std::string& duration = "1.0") {
  return "name = \"t\"\ntitle = \"T\"\nnote = \"N\"\ndt = 0.01\nduration = " + duration + "\n" + extra;
}

std::string sphere(const std::string& name, double x, double y, double r = 0.5) {
  return "[[bodies]]\nname = \"" + name + "\"\nshape = \"sphere\"\nradius = " + std::to_string(r) +
         "\nmass = 1.0\nposition = [" + std::to_string(x) + ", " + std::to_string(y) + ", 0.0]\n";
}

std::string box(const std::string& name, double x, double y, double angle = 0.0) {
  return "[[bodies]]\nname = \"" + name + "\"\nshape = \"box\"\nsize = [1.0, 1.0]\nmass = 1.0\nposition = [" +
         std::to_string(x) + ", " + std::to_string(y) + ", 0.0]\nangle = " + std::to_string(angle) + "\n";
}

const std::string kGround = "[[planes]]\nname = \"ground\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\n";

TEST(LoaderStart, OverlappingSpheresAreRefusedAtTheSecondBodysPosition) {
  // Lines 1-5 header, a: 6-11, b: 12-17 (position on line 17).
  const auto m = errorsOf(header() + sphere("a", 0.0, 5.0) + sphere("b", 0.7, 5.0));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].rfind("t.toml:17:12: bodies[1].position: 'b' overlaps 'a' by 0.3 m at the start", 0), 0u) << m[0];
  EXPECT_NE(m[0].find("allow_initial_overlap = true"), std::string::npos);
}

TEST(LoaderStart, TouchingBodiesAreNotAnOverlap) {
  EXPECT_TRUE(errorsOf(header() + kGround + sphere("a", 0.0, 0.5) + sphere("b", 1.0, 0.5)).empty());
  EXPECT_TRUE(errorsOf(header("dimension = 2\ngravity = [0.0, -9.81, 0.0]\n") + kGround + box("a", 0.0, 0.5) +
                       box("b", 0.0, 1.5) + box("c", 1.0, 0.5))
                  .empty())
      << "a stack and a row of boxes written touching";
}

TEST(LoaderStart, ABodyBehindAPlaneIsRefused) {
  const auto m = errorsOf(header() + kGround + sphere("a", 0.0, 0.25));
  EXPECT_TRUE(hasMessageContaining(m, "bodies[0].position: 'a' starts 0.25 m behind the plane 'ground'")) << m.size();
}

TEST(LoaderStart, OverlappingBoxesAreFoundByTheSeparatingAxisTest) {
  // Bounding circles overlap (centres 1.3 m apart, radii 0.707) but the boxes, turned 45°, do not:
  // corner to face, 1.3 - 0.5 - 0.707 = 0.093 m apart.
  const std::string twoD = header("dimension = 2\ngravity = [0.0, 0.0, 0.0]\n");
  EXPECT_TRUE(errorsOf(twoD + box("a", 0.0, 0.0) + box("b", 1.3, 0.0, 0.7853981633974483)).empty());
  const auto m = errorsOf(twoD + box("a", 0.0, 0.0) + box("b", 0.9, 0.0));
  EXPECT_TRUE(hasMessageContaining(m, "'b' overlaps 'a' by 0.1 m at the start"));
}

TEST(LoaderStart, AllowInitialOverlapLetsAScenePinTheCorrection) {
  EXPECT_TRUE(
      errorsOf(header("allow_initial_overlap = true\n") + sphere("a", 0.0, 5.0) + sphere("b", 0.7, 5.0)).empty());
  const auto m = errorsOf(header("allow_initial_overlap = 1\n") + sphere("a", 0.0, 5.0));
  EXPECT_TRUE(hasMessageContaining(m, "t.toml:6:25: allow_initial_overlap: expected true or false, found an integer"))
      << (m.empty() ? "" : m[0]);
}

// Oracle: (steps + 1) x bodies x sizeof(BodyState) = 64 bytes, against the limit of 2.5e8 bytes.
TEST(LoaderLimits, ARunTooLargeToKeepIsRefusedWithWhatItWouldNeed) {
  const auto m = errorsOf(header("", "100000.0") + sphere("a", 0.0, 5.0));  // 1e7 steps
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0],
            "t.toml:5:12: duration: a run keeps the state of every body at every step for the checks: 10000001 "
            "states x 1 bodies x 64 bytes = 640 MB per profile, more than the limit of 250 MB; use a larger "
            "dt, a shorter duration or fewer bodies");
  EXPECT_TRUE(errorsOf(header("", "10000.0") + sphere("a", 0.0, 5.0)).empty()) << "64 MB is within the limit";
}

// A check of `metric` on the sphere 'a' (one body, dt = 0.01, duration = 1) with `extra` keys.
std::string withCheck(const std::string& metric, const std::string& extra, const std::string& duration = "1.0") {
  return header("", duration) + sphere("a", 0.0, 5.0) + "[[checks]]\nmetric = \"" + metric +
         "\"\nbody = \"a\"\nprofiles = [\"core\"]\nreference = \"analytic\"\ntolerance = 0.1\nwhy = \"w\"\n" + extra;
}

TEST(LoaderLimits, EveryCountHasAStatedLimit) {
  // Issue 12: each ran unbounded, or said "must be >= 1" of a number too large for an int.
  EXPECT_TRUE(hasMessageContaining(errorsOf(header("sample_every = 9223372036854775807\n") + sphere("a", 0.0, 5.0)),
                                   "sample_every: too large: must be in [1, 100000000], found 9223372036854775807"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(header("[core]\ncollision_passes = 2147483647\n") + sphere("a", 0.0, 5.0)),
                                   "core.collision_passes: too large: must be in [1, 1000], found 2147483647"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("apex_heights", "count = 20000000\n")),
                                   "checks[0].count: too large: must be in [1, 1000], found 20000000"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", "passes = [1, 1001]\n")),
                                   "checks[0].passes[1]: too large: must be in [1, 1000], found 1001"));
  EXPECT_TRUE(errorsOf(withCheck("apex_heights", "count = 1000\npasses = [1000]\n")).empty()) << "the limits";
  std::string outline =
      "dimension = 2\n[[bodies]]\nname = \"p\"\nshape = \"polygon\"\nmass = 1.0\n"
      "position = [0.0, 5.0, 0.0]\nvertices = [";
  for (int k = 0; k < 257; ++k) {
    const double a = 2 * M_PI * k / 257;
    outline += (k ? ", [" : "[") + std::to_string(std::cos(a)) + ", " + std::to_string(std::sin(a)) + "]";
  }
  EXPECT_TRUE(hasMessageContaining(errorsOf(header("gravity = [0.0, -9.81, 0.0]\n") + outline + "]\n"),
                                   "bodies[0].vertices: has 257 points, more than the limit of 256"));
  std::string passes = "passes = [1";
  for (int n = 2; n <= 21; ++n) passes += ", " + std::to_string(n);
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", passes + "]\n")),
                                   "checks[0].passes: has 21 pass counts, more than the limit of 20"));
  std::string quantities = "quantities = [\"vx\"";
  for (int n = 0; n < 100; ++n) quantities += ", \"vy\"";
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", quantities + "]\n")),
                                   "checks[0].quantities: has 101 entries, more than the limit of 100"));
}

TEST(LoaderLimits, AnArrayOfTablesHasAtMostTenThousand) {
  std::string text = header();
  for (int i = 0; i <= 10000; ++i) text += "[[springs]]\n";  // the limit is checked before any table is read
  const auto m = errorsOf(text);
  ASSERT_EQ(m.size(), 1u) << m.front();
  EXPECT_EQ(m[0].rfind("t.toml:6:1: springs: has 10001 tables, more than the limit of 10000", 0), 0u) << m[0];
}

TEST(LoaderLimits, SweepTimeStepsDivideTheDurationAndFitInMemory) {
  auto dts = [](const std::string& list) {
    return errorsOf(withCheck("convergence_order", "expected = 1\ndts = " + list + "\n"));
  };
  EXPECT_TRUE(dts("[0.004, 0.002, 0.001]").empty());
  EXPECT_TRUE(hasMessageContaining(dts("[0.003, 0.002, 0.001]"),
                                   "checks[0].dts[0]: is not a whole number of time steps (duration / dt = "
                                   "333.333333333333); the nearest valid dt is 0.003003003003003 s (333 steps)"));
  EXPECT_TRUE(hasMessageContaining(dts("[2, 0.002, 0.001]"), "checks[0].dts[0]: is larger than duration = 1 s"));
  EXPECT_TRUE(hasMessageContaining(dts("[0.002, 0.002, 0.001]"), "checks[0].dts[1]: time step 0.002 is given twice"));
  EXPECT_TRUE(hasMessageContaining(dts("[4e-8, 2e-8, 1e-8]"),
                                   "checks[0].dts[2]: the run at this dt keeps the state of every body at every step "
                                   "for the checks: 100000001 states x 1 bodies x 64 bytes = 6.4 GB per profile"));
  // With a window the sweep runs up to `until`: its dts divide that.
  EXPECT_TRUE(hasMessageContaining(dts("[0.3, 0.2, 0.1]\nuntil = 0.5"),
                                   "checks[0].dts[0]: is not a whole number of time steps (until / dt = "
                                   "1.66666666666667)"));
}

TEST(LoaderLimits, AllTheRunsOfAScenesChecksTogetherFitInMemory) {
  // One run of 64 MB per report column (18) at the scene's dt (1e6 steps), plus 4 dts x 5 profiles (4 judged and the
  // reference) of 80 to 200 MB: 4.0 GB together, each run within 250 MB.
  std::string text = withCheck("convergence_order", "expected = 1\ndts = [1e-6, 8e-7, 5e-7, 4e-7, 3.2e-7]\n");
  text.replace(text.find("dt = 0.01"), 9, "dt = 0.000001");
  text.replace(text.find("profiles = [\"core\"]"), 19,
               "profiles = [\"core\", \"core-symplectic\", \"core-midpoint\", \"core-rk4\"]");
  const auto m = errorsOf(text);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("checks[0]: with the runs of this check (20 more"), std::string::npos) << m[0];
  EXPECT_NE(m[0].find("= 3.99 GB of states in memory, more than the limit of 3 GB (12 runs of 250 MB)"),
            std::string::npos)
      << m[0];
  text.replace(text.find(", 3.2e-7"), 8, "");
  EXPECT_TRUE(errorsOf(text).empty()) << "2.7 GB";
}

TEST(LoaderNames, SceneAndBodyNamesAreFileSafe) {
  auto named = [](const std::string& scene, const std::string& body) {
    std::string text = header() + sphere(body, 0.0, 5.0);
    return errorsOf(text.replace(text.find("name = \"t\""), 10, "name = \"" + scene + "\""));
  };
  EXPECT_TRUE(named("bounce-e0.8_v2", std::string(64, 'b')).empty()) << "the allowed set, 64 characters";
  const std::string rule = "names use at most 64 of the characters A-Z a-z 0-9 _ . - and do not start with a dot";
  EXPECT_TRUE(hasMessageContaining(named("..", "a"), "t.toml:1:8: name: '..' starts with a dot; " + rule));
  EXPECT_TRUE(hasMessageContaining(named(".", "a"), "name: '.' starts with a dot"));
  EXPECT_TRUE(hasMessageContaining(named(std::string(250, 'x'), "a"), "name: is 250 characters long; " + rule));
  EXPECT_TRUE(hasMessageContaining(named("t", "a/b"), "bodies[0].name: 'a/b' has the character '/'; " + rule));
  EXPECT_TRUE(hasMessageContaining(named("t", "a b"), "bodies[0].name: 'a b' has the character byte 0x20"));
  EXPECT_TRUE(hasMessageContaining(named("t", "caf\xc3\xa9"), "has the character byte 0xc3"));
  EXPECT_TRUE(hasMessageContaining(named("t", std::string(65, 'b')), "bodies[0].name: is 65 characters long"));
}

TEST(LoaderChecks, QuantitiesAreTheMetricsItems) {
  // Issue 12: quantities = ["nope"] ran the scene and failed the check as "nothing to measure" (exit 1).
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", "quantities = [\"nope\"]\n")),
                                   "t.toml:19:15: checks[0].quantities[0]: metric 'final_velocity' does not measure "
                                   "'nope' on 'a' (a sphere or particle); it measures vx, vy, vz"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", "quantities = [\"omega\"]\n")),
                                   "does not measure 'omega' on 'a' (a sphere or particle)"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("final_velocity", "quantities = [\"vx\", \"vx\"]\n")),
                                   "checks[0].quantities[1]: 'vx' is given twice"));
  EXPECT_TRUE(
      hasMessageContaining(errorsOf(withCheck("apex_heights", "quantities = [\"apex_0\"]\n")), "it measures apex_<n>"));
  for (const std::string ok : {"quantities = [\"apex_1\", \"apex_12\"]\n"})
    EXPECT_TRUE(errorsOf(withCheck("apex_heights", ok)).empty()) << ok;
  const std::string sweep = "expected = 1\ndts = [0.01, 0.005]\n";
  EXPECT_TRUE(errorsOf(withCheck("error_sign", sweep + "quantities = [\"sign_dt_0.005\"]\n")).empty());
  EXPECT_TRUE(hasMessageContaining(errorsOf(withCheck("error_sign", sweep + "quantities = [\"sign_dt_0.002\"]\n")),
                                   "does not measure 'sign_dt_0.002'"));
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("pba_limits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                     "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string loadError(const std::string& path) {
  try {
    loadSceneFile(path);
  } catch (const InputError& e) {
    return e.messages().front();
  }
  return "";
}

using LoaderFiles = TempDir;

TEST_F(LoaderFiles, AHugeFileIsRefusedBeforeItIsRead) {
  const fs::path p = dir_ / "huge.toml";
  { std::ofstream(p) << header(); }
  fs::resize_file(p, (16u << 20) + 1);  // sparse: no 16 MiB written
  EXPECT_EQ(loadError(p.string()), p.string() +
                                       ":1:1: (file): cannot read: the file is 16777217 bytes; scene files are "
                                       "limited to 16 MiB (16777216 bytes), nothing was parsed");
}

TEST_F(LoaderFiles, ATrajectoryLargerThanTheSceneAllowsIsRefused) {
  const Scene scene = parseSceneText(header() + sphere("a", 0.0, 5.0), "t.toml").scene;  // 101 steps x 1 body
  const fs::path p = dir_ / "big.csv";
  { std::ofstream(p) << "t,body,x,y\n"; }
  fs::resize_file(p, 101 * 512 + 4096 + 1);
  try {
    readTrajectoryCsv(p.string(), scene, "mine");
    FAIL() << "read a trajectory too large for its scene";
  } catch (const InputError& e) {
    EXPECT_EQ(e.messages().front(), p.string() +
                                        ":1:1: (file): is 55809 bytes, more than a trajectory of 't' can be (101 "
                                        "steps x 1 bodies x 512 bytes a row = 55808 bytes); nothing was read");
  }
}

// Issue 12: a FIFO with no writer hung `run` and `list`; /dev/zero was read until bad_alloc; a folder was "empty".
TEST_F(LoaderFiles, OnlyARegularFileIsRead) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo.toml").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir_ / "zero.toml");
  fs::create_directory(dir_ / "folder.toml");
  const std::string p = dir_.string() + "/";
  EXPECT_EQ(loadError(p + "fifo.toml"), p + "fifo.toml:1:1: (file): cannot read: is a FIFO, not a regular file");
  EXPECT_EQ(loadError(p + "zero.toml"),
            p + "zero.toml:1:1: (file): cannot read: is a character device (like /dev/zero), not a regular file");
  EXPECT_EQ(loadError(p + "folder.toml"), p + "folder.toml:1:1: (file): cannot read: is a directory, not a file");
  const Scene scene = parseSceneText(header() + sphere("a", 0.0, 5.0), "t.toml").scene;
  for (const std::string name : {"fifo.toml", "zero.toml", "folder.toml"}) {
    try {
      readTrajectoryCsv(p + name, scene, "mine");
      ADD_FAILURE() << "read " << name;
    } catch (const InputError& e) {
      EXPECT_NE(e.messages().front().find(":1:1: (file): cannot open it: is a"), std::string::npos) << e.what();
    }
  }
  // A symlink to a regular file is read as that file.
  { std::ofstream(dir_ / "real.toml") << header() << sphere("a", 0.0, 5.0); }
  fs::create_symlink(dir_ / "real.toml", dir_ / "t.toml");
  EXPECT_EQ(loadError(p + "t.toml"), "");
}

// Issue 12: two scenes of one name in a run, the second overwrote the first's report files.
TEST_F(LoaderFiles, ASceneNameIsUniqueWithinARun) {
  for (const char* folder : {"a", "b"}) {
    fs::create_directory(dir_ / folder);
    std::string text = header() + sphere("ball", 0.0, 5.0);
    std::ofstream(dir_ / folder / "x.toml") << text.replace(text.find("name = \"t\""), 10, "name = \"x\"");
  }
  const std::string a = (dir_ / "a" / "x.toml").string(), b = (dir_ / "b" / "x.toml").string();
  try {
    loadSuite({a, b}, PBA_SCENES_DIR);
    ADD_FAILURE() << "two scenes 'x' in one run";
  } catch (const InputError& e) {
    EXPECT_EQ(e.messages().front().rfind("(command line):1:1: scene: '" + a + "' and '" + b +
                                             "' are both the scene 'x'; the report names its files after the scene",
                                         0),
              0u)
        << e.what();
  }
  // The same file twice, by name and by path too, is one scene of the run.
  EXPECT_EQ(loadSuite({a, a, (dir_ / "a" / ".." / "a" / "x.toml").string()}, PBA_SCENES_DIR).size(), 1u);
  EXPECT_EQ(loadSuite({"free_fall", std::string(PBA_SCENES_DIR) + "/free_fall.toml"}, PBA_SCENES_DIR).size(), 1u);
}

TEST_F(LoaderFiles, ACsvWithAByteOrderMarkIsRead) {
  const Scene scene = parseSceneText(header() + sphere("a", 0.0, 5.0), "t.toml").scene;
  std::string rows;
  for (int k = 0; k <= 100; ++k) rows += std::to_string(k * 0.01) + ",a,0,5\n";
  { std::ofstream(dir_ / "plain.csv") << "t,body,x,y\n" << rows; }
  { std::ofstream(dir_ / "bom.csv") << "\xEF\xBB\xBFt,body,x,y\n" << rows; }
  const Trajectory plain = readTrajectoryCsv((dir_ / "plain.csv").string(), scene, "mine");
  const Trajectory bom = readTrajectoryCsv((dir_ / "bom.csv").string(), scene, "mine");
  EXPECT_EQ(bom.sampleCount(), plain.sampleCount());
  EXPECT_EQ(bom.at(100, 0).position, plain.at(100, 0).position);
}

}  // namespace
}  // namespace pba::crosscheck
