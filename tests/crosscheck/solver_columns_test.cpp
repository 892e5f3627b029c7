// SPDX-License-Identifier: MIT
// `crosscheck run --solver NAME=CMD` (docs/solver-protocol.md, "run --solver"): a program as a column of the report,
// graded as verify grades a file; whatever it does costs its own rows only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/workers/solver_process.h"
#include "shell.h"
#include "student_csv.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;

// The lines of a checks.csv whose engine (second field) is `engine`, or every other line with `others`.
std::vector<std::string> rowsOf(const std::string& csv, const std::string& engine, bool others = false) {
  std::vector<std::string> out;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const bool mine = a != std::string::npos && line.substr(a + 1, b - a - 1) == engine;
    if (mine != others) out.push_back(line);
  }
  return out;
}

// `model`'s run of `scene` written where a solver can replay it (`cat FILE #`: the appended scene path ignored).
std::string replaying(const fs::path& d, const std::string& scene, const std::string& model) {
  const pba::Scene s = loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + scene + ".toml").scene;
  const fs::path csv = d / (model + ".csv");
  pba::testing::writeStudentCsv(runProfile(s, model), s, csv);
  return "cat '" + csv.string() + "' #";
}

pba::testing::Result run(const fs::path& d, const std::string& args) {
  return pba::testing::shell(d, std::string(PBA_CROSSCHECK_EXE) + " run " + args + " -j 2");
}

TEST(SolverColumns, ACorrectSolverPassesAndTheOtherColumnsAreUnchanged) {
  const fs::path d = pba::testing::freshDir("solver_columns");
  ASSERT_EQ(run(d, "bounce_e08 --out plain").code, 0);
  const auto r = run(d, "bounce_e08 --out with --solver \"mine=" + replaying(d, "bounce_e08", "core") + "\"");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const std::string plain = pba::testing::slurp(d / "plain" / "checks.csv"),
                    with = pba::testing::slurp(d / "with" / "checks.csv");
  EXPECT_EQ(rowsOf(with, "mine", true), rowsOf(plain, "mine", true));  // every other row as without it
  const std::vector<std::string> mine = rowsOf(with, "mine");
  ASSERT_FALSE(mine.empty());
  for (const std::string& row : mine) EXPECT_EQ(row.find(",fail,"), std::string::npos) << row;
  EXPECT_NE(pba::testing::slurp(d / "with" / "summary.md").find("| mine |"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "with" / "trajectories" / "bounce_e08" / "mine.csv"));
  fs::remove_all(d);
}

TEST(SolverColumns, AMistakeFailsWithVerifysHint) {
  const fs::path d = pba::testing::freshDir("solver_columns_mistake");
  const auto r =
      run(d, "bounce_e08 --out rep --solver \"mine=" + replaying(d, "bounce_e08", "core+no-correction") + "\"");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  std::size_t failed = 0;
  for (const std::string& row : rowsOf(pba::testing::slurp(d / "rep" / "checks.csv"), "mine"))
    failed += row.find(",fail,") != std::string::npos;
  EXPECT_GT(failed, 0u);
  // The hint is in the failed rows' notes, which summary.md lists under the check ("mine: ... hint: ...").
  const std::string summary = pba::testing::slurp(d / "rep" / "summary.md");
  EXPECT_NE(summary.find("hint: no position correction"), std::string::npos) << summary;
  fs::remove_all(d);
}

// Oracle: core-symplectic's run is the other scheme of core's (x += v_new dt), so the column's scheme row fails when it
// claims core and passes when it claims core-symplectic, as verify's scheme line judges a file.
TEST(SolverColumns, TheOtherSchemeFailsTheSchemeRow) {
  const fs::path d = pba::testing::freshDir("solver_columns_scheme");
  const std::string solver = " --solver \"mine=" + replaying(d, "bounce_e08", "core-symplectic") + "\"";
  const auto asCore = run(d, "bounce_e08 --out core" + solver);
  EXPECT_EQ(asCore.code, 1) << asCore.out << asCore.err;
  const auto asSymplectic = run(d, "bounce_e08 --out symplectic --as core-symplectic" + solver);
  EXPECT_EQ(asSymplectic.code, 0) << asSymplectic.out << asSymplectic.err;
  const auto schemeRow = [&](const std::string& folder) {
    for (const std::string& row : rowsOf(pba::testing::slurp(d / folder / "checks.csv"), "mine"))
      if (row.find(",integration scheme vs ") != std::string::npos) return row;
    return std::string();
  };
  EXPECT_NE(schemeRow("core").find(",fail,"), std::string::npos) << schemeRow("core");
  EXPECT_NE(schemeRow("symplectic").find(",pass,"), std::string::npos) << schemeRow("symplectic");
  const std::string summary = pba::testing::slurp(d / "core" / "summary.md");
  EXPECT_NE(summary.find("FAIL: it is core-symplectic, not core"), std::string::npos) << summary;
  fs::remove_all(d);
}

// Oracle: each misbehaviour gives its own rows the verdict the doc's table gives; the engines' rows are as without.
TEST(SolverColumns, ACrashAHangGarbageOrAnUnsupportedSceneCostsItsOwnRowsOnly) {
  const fs::path d = pba::testing::freshDir("solver_columns_bad");
  ASSERT_EQ(run(d, "bounce_e08 --out plain").code, 0);
  const auto r = run(d,
                     "bounce_e08 --out rep --solver-seconds 2 --solver 'crash=kill -SEGV $$ #' --solver 'hang=sleep "
                     "60 #' --solver 'garbage=echo hello' --solver 'nope=echo no spheres here >&2; exit 3'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // error rows are failures of the columns, not of the run
  const std::string csv = pba::testing::slurp(d / "rep" / "checks.csv");
  for (const char* bad : {"crash", "hang", "garbage"})
    for (const std::string& row : rowsOf(csv, bad)) EXPECT_NE(row.find(",error,"), std::string::npos) << row;
  for (const std::string& row : rowsOf(csv, "nope")) EXPECT_NE(row.find(",n/a,"), std::string::npos) << row;
  EXPECT_FALSE(rowsOf(csv, "hang").empty());
  std::vector<std::string> others;  // the engines' rows: every line whose engine is none of the solvers
  for (const std::string& row : rowsOf(csv, "", true)) {
    bool solver = false;
    for (const char* name : {"crash", "hang", "garbage", "nope"}) solver = solver || !rowsOf(row, name).empty();
    if (!solver) others.push_back(row);
  }
  EXPECT_EQ(others, rowsOf(pba::testing::slurp(d / "plain" / "checks.csv"), "", true));
  const std::string summary = pba::testing::slurp(d / "rep" / "summary.md");
  EXPECT_NE(summary.find("its time limit"), std::string::npos);
  EXPECT_NE(summary.find("no spheres here"), std::string::npos);
  fs::remove_all(d);
}

// Oracle: error rows have no apex to plot. projectile's apex check is not its first, and the plots took every row of
// it, the solver's error rows too (no apex_<k> quantity): an internal error (exit 3) instead of the column's errors.
TEST(SolverColumns, ErrorRowsOfAnApexCheckThatIsNotTheFirstAreNotPlotted) {
  const fs::path d = pba::testing::freshDir("solver_columns_apex");
  const auto r = run(d, "projectile --out rep --solver 'garbage=echo hello'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const std::vector<std::string> rows = rowsOf(pba::testing::slurp(d / "rep" / "checks.csv"), "garbage");
  ASSERT_FALSE(rows.empty());
  for (const std::string& row : rows) EXPECT_NE(row.find(",error,"), std::string::npos) << row;
  fs::remove_all(d);
}

// Oracle: dt_sweep's checks run the scene at other time steps, which no solver's one run can give: the column has an
// n/a row for each, saying why, rather than no row.
TEST(SolverColumns, ACheckNoOutputCanPassIsAnNaRowThatSaysWhy) {
  const fs::path d = pba::testing::freshDir("solver_columns_na");
  const auto r = run(d, "dt_sweep --out rep --solver \"mine=" + replaying(d, "dt_sweep", "core") + "\"");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  std::size_t notApplicable = 0;
  for (const std::string& row : rowsOf(pba::testing::slurp(d / "rep" / "checks.csv"), "mine"))
    notApplicable += row.find(",n/a,") != std::string::npos;
  EXPECT_GT(notApplicable, 0u);
  const std::string summary = pba::testing::slurp(d / "rep" / "summary.md");
  EXPECT_NE(summary.find("mine: not graded from a solver's output: it runs the scene at other time steps"),
            std::string::npos)
      << summary;
  fs::remove_all(d);
}

TEST(SolverColumns, ASandboxedSolverCannotDeleteTheTeachersFile) {
  const fs::path d = pba::testing::freshDir("solver_columns_sandbox");
  std::ofstream(d / "teacher.txt") << "grades\n";
  const std::string target = (d / "teacher.txt").string();
  if (!sandboxAvailable()) GTEST_SKIP() << "bubblewrap is not installed (scripts/setup installs it)";
  const auto r = run(d, "bounce_e08 --out rep --sandbox --solver 'evil=rm -f " + target + "; exit 3 #'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;  // its rows n/a; the engines pass
  EXPECT_EQ(pba::testing::slurp(d / "teacher.txt"), "grades\n");
  fs::remove_all(d);
}

}  // namespace
