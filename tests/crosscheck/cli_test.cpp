// SPDX-License-Identifier: MIT
// The CLI contract (docs/cli.md): exit codes, the closing line, and bad input leaving the report alone.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include "crosscheck/report/report_folder.h"
#include "shell.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

// Runs the built `crosscheck` with arguments in `dir`, capturing stdout, stderr and the exit code.
Result run(const fs::path& dir, const std::string& args) {
  return pba::testing::shell(dir, "'" PBA_CROSSCHECK_EXE "' " + args);
}

// Oracle: docs/cli.md: bad input exits 4 naming file:line:col and the key, and writes nothing.
TEST(Cli, BadSceneExitsFourAndLeavesReportIntact) {
  const fs::path d = freshDir("bad");
  fs::create_directories(d / "reports");
  std::ofstream(d / "reports" / "summary.md") << "previous report\n";
  std::ofstream(d / "reports" / pba::crosscheck::kReportMarker) << pba::crosscheck::reportMarkerText({"summary.md"});
  std::ofstream(d / "broken.toml") << "name = \"broken\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.01\nduration = 1.0\n"
                                      "[[bodies]]\nname = \"b\"\nshape = \"sphere\"\nradius = 0.5\nmass = -1.0\n"
                                      "position = [0, 1, 0]\n";
  const Result r = run(d, "run broken.toml --out reports");
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("broken.toml:10:8: bodies[0].mass: must be > 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bodies[0].mass"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "reports" / "summary.md"), "previous report\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d / "reports"), fs::directory_iterator{}), 2);  // and the marker
}

// Oracle: docs/cli.md: unknown scene names and profiles are bad input (4).
TEST(Cli, UnknownSceneAndProfileExitFour) {
  const fs::path d = freshDir("unknown");
  EXPECT_EQ(run(d, "run no_such_scene").code, 4);
  EXPECT_EQ(run(d, "run free_fall --engine no_such_engine").code, 4);
  EXPECT_EQ(run(d, "run --no-such-flag").code, 4);
  EXPECT_FALSE(fs::exists(d / "reports"));
}

// Oracle: docs/cli.md: a passing run exits 0 and its last line is the closing line.
TEST(Cli, PassingRunEndsWithClosingLine) {
  const fs::path d = freshDir("pass");
  const Result r = run(d, "run free_fall --engine core --out rep");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("crosscheck: 1 passed, 0 failed, 0 skipped\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(d / "rep" / "checks.csv"));
  EXPECT_TRUE(fs::exists(d / "rep" / "summary.md"));
  EXPECT_TRUE(fs::exists(d / "rep" / "trajectories" / "free_fall" / "core.csv"));
}

// Oracle: a failing check must make the run exit 1 (a test that the harness can fail).
TEST(Cli, FailingCheckExitsOne) {
  const fs::path d = freshDir("fail");
  std::ofstream(d / "wrong.toml")
      << "name = \"wrong\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.01\nduration = 1.0\n"
         "[[bodies]]\nname = \"b\"\nshape = \"particle\"\nmass = 1.0\nposition = [0, 10, 0]\n"
         "[[checks]]\nmetric = \"trajectory\"\nbody = \"b\"\nprofiles = [\"core\"]\n"
         "reference = \"analytic\"\ntolerance = \"1e-6\"\nwhy = \"F4 is not exact: must fail\"\n";
  const Result r = run(d, "run wrong.toml --out rep");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("crosscheck: 0 passed, 1 failed, 0 skipped"), std::string::npos) << r.out;
}
}  // namespace
