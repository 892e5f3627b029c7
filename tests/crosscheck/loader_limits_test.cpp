// SPDX-License-Identifier: MIT
// The loader's whole-scene checks: bodies overlapping at the start, runs too large to keep, files too large to
// read (DESIGN.md "Errors"); each message names file:line:col and the key, and says what to do.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "crosscheck/loader.h"
#include "crosscheck/trajectory_csv.h"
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
  EXPECT_TRUE(errorsOf(header("allow_initial_overlap = true\n") + sphere("a", 0.0, 5.0) + sphere("b", 0.7, 5.0)).empty());
  const auto m = errorsOf(header("allow_initial_overlap = 1\n") + sphere("a", 0.0, 5.0));
  EXPECT_TRUE(hasMessageContaining(m, "t.toml:6:25: allow_initial_overlap: expected true or false, found an integer"))
      << (m.empty() ? "" : m[0]);
}

// Oracle: (steps + 1) x bodies x sizeof(BodyState) = 64 bytes, against the limit of 2.5e8 bytes.
TEST(LoaderLimits, ARunTooLargeToKeepIsRefusedWithWhatItWouldNeed) {
  const auto m = errorsOf(header("", "100000.0") + sphere("a", 0.0, 5.0));  // 1e7 steps
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "t.toml:5:12: duration: a run keeps the state of every body at every step for the checks: 10000001 "
                  "states x 1 bodies x 64 bytes = 640 MB per profile, more than the limit of 250 MB; use a larger "
                  "dt, a shorter duration or fewer bodies");
  EXPECT_TRUE(errorsOf(header("", "10000.0") + sphere("a", 0.0, 5.0)).empty()) << "64 MB is within the limit";
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pba_limits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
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
  EXPECT_EQ(loadError(p.string()), p.string() + ":1:1: (file): cannot read: the file is 16777217 bytes; scene files are "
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
    EXPECT_EQ(e.messages().front(), p.string() + ":1:1: (file): is 55809 bytes, more than a trajectory of 't' can be (101 "
                                                 "steps x 1 bodies x 512 bytes a row = 55808 bytes); nothing was read");
  }
}

}  // namespace
}  // namespace pba::crosscheck
