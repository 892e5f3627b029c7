// SPDX-License-Identifier: MIT
// The teaching oracle: the strict trajectory CSV reader (every bad line at file:line:col) and `crosscheck verify`
// on the example solver of docs/verify.md, correct and with a classic bug that it must catch and name.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/trajectory_csv.h"
#include "shell.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {
namespace {

Scene twoBodies() {
  Scene s;
  s.timeStep = 0.5;
  s.stepCount = 2;
  Body a, b;
  a.name = "a";
  b.name = "b";
  b.velocity = Vec3(1, 0, 0);
  s.bodies = {a, b};
  return s;
}

std::vector<std::string> errorsOf(const std::string& text, const Scene& s = twoBodies()) {
  try {
    parseTrajectoryCsv(text, "m.csv", s, "core");
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

const std::string kGood =
    "t,body,x,y\n"
    "0,a,0,0\n0,b,0,1\n"
    "0.5,a,0,-1\n0.5,b,0.5,1\n"
    "1.0,a,0,-3\n1,1,1,1\n";

// Oracle: the columns as written; velocities from backward differences, the scene's at t = 0.
TEST(TrajectoryCsv, ReadsNamesIndicesAndDerivesVelocities) {
  const Trajectory tr = parseTrajectoryCsv(kGood, "m.csv", twoBodies(), "core");
  ASSERT_EQ(tr.sampleCount(), 3u);
  EXPECT_EQ(tr.at(2, 1).position, Vec3(1, 1, 0));   // body given by its index
  EXPECT_EQ(tr.at(0, 1).velocity, Vec3(1, 0, 0));   // the scene's initial velocity
  EXPECT_EQ(tr.at(1, 0).velocity, Vec3(0, -2, 0));  // (x_1 - x_0) / dt
  EXPECT_EQ(tr.at(2, 0).velocity, Vec3(0, -4, 0));
}

// Oracle: each kind of bad input, at its line and column, with what was expected.
TEST(TrajectoryCsv, EveryBadLineIsReportedWhereItIs) {
  EXPECT_EQ(errorsOf(""), (std::vector<std::string>{
                              "m.csv:1:1: (file): empty: expected a header line naming the columns, e.g. t,body,x,y"}));
  auto has = [](const std::vector<std::string>& e, const std::string& part) {
    for (const std::string& m : e)
      if (m.find(part) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(errorsOf("t,body,x\n0,a,0\n"), "m.csv:1:1: (header): missing required column 'y'"));
  EXPECT_TRUE(has(errorsOf("t,body,x,yy\n"), "m.csv:1:10: (header): unknown column 'yy' (did you mean 'y'?)"));
  std::string comma = kGood;
  comma.replace(comma.find("0.5,a,0,-1"), 10, "0,5,a,0,-1");
  EXPECT_TRUE(
      has(errorsOf(comma), "m.csv:4:1: (row): expected 4 fields (as in the header), found 5; a decimal comma?"));
  std::string word = kGood;
  word.replace(word.find("0.5,b,0.5,1"), 11, "0.5,b,abc,1");
  EXPECT_TRUE(has(errorsOf(word), "m.csv:5:7: x: expected a number, found 'abc'"));
  // A state may be nan or inf (a run that diverged: runner.h's stopAtDivergence judges it), a time may not.
  std::string nan = kGood;
  nan.replace(nan.find("0.5,b,0.5,1"), 11, "0.5,b,nan,1");
  EXPECT_TRUE(errorsOf(nan).empty());
  std::string infTime = kGood;
  infTime.replace(infTime.find("0.5,b,0.5,1"), 11, "inf,b,0.5,1");
  EXPECT_TRUE(has(errorsOf(infTime), "m.csv:5:1: t: expected a finite number, found 'inf'"));
  std::string unsorted = "t,body,x,y\n0,a,0,0\n0.5,a,0,0\n0,b,0,1\n";
  EXPECT_TRUE(has(errorsOf(unsorted), "m.csv:4:1: t: times must not decrease"));
  // Found by fuzzing (tests/fuzz/regressions/trajectory_csv/negative_time): a negative time made a wrapped index.
  EXPECT_TRUE(
      has(errorsOf("t,body,x,y\n-.5,a,0,0\n"), "m.csv:2:1: t: t = -.5 is before the start of the scene, t = 0"));
  std::string offGrid = kGood;
  offGrid.replace(offGrid.find("0.5,a"), 5, "0.4,a");
  EXPECT_TRUE(has(errorsOf(offGrid), "m.csv:4:1: t: t = 0.4 is not a whole number of the scene's time steps"));
  std::string who = kGood;
  who.replace(who.find("0.5,b"), 5, "0.5,c");
  EXPECT_TRUE(has(errorsOf(who), "m.csv:5:5: body: unknown body 'c'; the scene's bodies are a, b"));
  std::string shortRun = "t,body,x,y\n0,a,0,0\n0,b,0,1\n";
  EXPECT_TRUE(has(errorsOf(shortRun), "no row for body 'a' at t = 0.5 s (step 1 of 2)"));
  // ...unless the run diverged: the file may end after the step where a value is nan, inf or beyond 1e12.
  EXPECT_TRUE(errorsOf("t,body,x,y\n0,a,0,0\n0,b,0,1\n0.5,a,0,2e12\n").empty());
  EXPECT_TRUE(has(errorsOf("t,body,x,y\n0,a,0,0\n0,b,0,1\n0.5,a,0,1e12\n"), "no row for body 'b' at t = 0.5 s"));
  std::string twice = kGood + "1.0,a,0,-3\n";
  EXPECT_TRUE(has(errorsOf(twice), "m.csv:8:1: t: body 'a' has a second row at t = 1.0"));
}

// --- the command, on the example solver -------------------------------------------------------------------
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::shell;

Result verify(const fs::path& dir, const std::string& bug) {
  const std::string solver = std::string("'") + PBA_BOUNCE_SOLVER_EXE + "'" + (bug.empty() ? "" : " --bug " + bug);
  EXPECT_EQ(std::system(("cd '" + dir.string() + "' && " + solver + " > mine.csv").c_str()), 0);
  return shell(dir, std::string("'") + PBA_CROSSCHECK_EXE +
                        "' --scenes '" PBA_SCENES_DIR "' verify --scene bounce_e08 --trajectory mine.csv");
}

TEST(Verify, TheCorrectExampleSolverPasses) {
  const Result r = verify(freshDir("verify_good"), "");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 failed"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("hint:"), std::string::npos) << r.out;
}

TEST(Verify, TheNewVelocityBugIsCaughtAndNamed) {
  const Result r = verify(freshDir("verify_newv"), "new-velocity");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("fail  max_deviation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hint: your positions move with the NEW velocity"), std::string::npos) << r.out;
}

TEST(Verify, TheMissingCorrectionBugIsCaughtAndNamed) {
  const Result r = verify(freshDir("verify_nocorr"), "no-correction");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("fail  max_depth"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hint: no position correction after the impulse"), std::string::npos) << r.out;
}

TEST(Verify, AMalformedTrajectoryIsBadInput) {
  const fs::path d = freshDir("verify_bad");
  std::ofstream(d / "mine.csv") << "t,body,x,y\n0,ball,0,10.5\n0.001,ball,0,10,49\n";
  const Result r = shell(d, std::string("'") + PBA_CROSSCHECK_EXE +
                                "' --scenes '" PBA_SCENES_DIR "' verify --scene bounce_e08 --trajectory mine.csv");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("mine.csv:3:1: (row): expected 4 fields (as in the header), found 5"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("check"), std::string::npos) << r.out;  // nothing graded
  const Result wrong =
      shell(d, std::string("'") + PBA_CROSSCHECK_EXE + "' verify --scene bounce_e08 --trajectory mine.csv --as bullet");
  EXPECT_EQ(wrong.code, 4) << wrong.out << wrong.err;
}

}  // namespace
}  // namespace pba::crosscheck
