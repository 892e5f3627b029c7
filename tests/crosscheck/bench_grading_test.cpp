// SPDX-License-Identifier: MIT
// `crosscheck bench --scenario grading` (docs/bench.md, "Grading"): it runs, and its tables hold a figure for each
// (scene, solver) and the rows the solver's run passed. No time is judged here: the benchmark prints them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "shell.h"

namespace {
namespace fs = std::filesystem;

TEST(BenchGrading, TimesEachSolverOnEachSceneAndCountsItsRows) {
  const fs::path d = pba::testing::freshDir("bench_grading");
  const std::string cmd = std::string(PBA_CROSSCHECK_EXE) +
                          " bench --scenario grading --solver cpp=" + PBA_CPP_SOLVER_EXE +
                          " --scene bounce_e08 --scene box_drop_tilted --out rep";
  const auto r = pba::testing::shell(d, cmd);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string md = pba::testing::slurp(d / "rep" / "bench_grading.md"),
                    csv = pba::testing::slurp(d / "rep" / "bench_grading.csv");
  EXPECT_NE(md.find("| cpp: solver s | reading s | judging s |"), std::string::npos) << md;
  for (const char* scene : {"bounce_e08", "box_drop_tilted"}) {
    EXPECT_NE(md.find(std::string("| ") + scene + " | "), std::string::npos) << md;
    const std::size_t at = csv.find(std::string("\n") + scene + ",");
    ASSERT_NE(at, std::string::npos) << csv;
    const std::string line = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(",cpp,"), std::string::npos) << line;
    EXPECT_EQ(line.substr(line.size() - 4), ",0,0") << line;  // no row failed, no error: the correct example
  }
  EXPECT_NE(md.find("| cpp | 2 |"), std::string::npos) << md;  // the totals over the two scenes
  fs::remove_all(d);
}
}  // namespace
