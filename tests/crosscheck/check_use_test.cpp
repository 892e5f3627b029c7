// SPDX-License-Identifier: MIT
// A check's use, |deviation| / tolerance (checks.h): computed per row and per check, shown in every report file, and
// a judged agree check of the suite below 1 % of its tolerance says why in its `why` (kLowUseMarker).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "crosscheck/checks/checks.h"
#include "crosscheck/scene/loader.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using pba::crosscheck::CheckMode;
using pba::crosscheck::Row;
using pba::crosscheck::Verdict;

Row row(double deviation, double tolerance, Verdict v = Verdict::Pass, std::size_t check = 0) {
  Row w;
  w.deviation = deviation, w.tolerance = tolerance, w.verdict = v, w.checkIndex = check, w.engine = "core";
  return w;
}

TEST(CheckUse, RowUseIsTheDeviationInTolerances) {
  EXPECT_DOUBLE_EQ(pba::crosscheck::rowUse(row(-0.5, 2.0)), 0.25);
  EXPECT_EQ(pba::crosscheck::rowUse(row(0.0, 0.0)), 0.0);  // an exact match asked for and met
  EXPECT_EQ(pba::crosscheck::rowUse(row(1e-300, 0.0)), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(pba::crosscheck::rowUse(row(std::nan(""), 1.0))));
  EXPECT_TRUE(std::isnan(pba::crosscheck::rowUse(row(1.0, std::nan("")))));
  Row differ = row(3.0, 1.0);
  differ.mode = CheckMode::Differ;  // the same ratio: a differ row passes above 1
  EXPECT_DOUBLE_EQ(pba::crosscheck::rowUse(differ), 3.0);
}

TEST(CheckUse, CheckUseIsTheWorstRowOfItsKind) {
  const std::vector<Row> rows = {row(1.0, 10.0), row(-4.0, 10.0, Verdict::Fail), row(9.0, 1.0, Verdict::Info),
                                 row(50.0, 1.0, Verdict::NotApplicable), row(5.0, 10.0, Verdict::Pass, 1)};
  EXPECT_DOUBLE_EQ(pba::crosscheck::checkUse(rows, 0, false), 0.4);  // judged: pass and fail rows only
  EXPECT_DOUBLE_EQ(pba::crosscheck::checkUse(rows, 0, true), 9.0);   // informational: the departure
  EXPECT_DOUBLE_EQ(pba::crosscheck::checkUse(rows, 1, false), 0.5);
  EXPECT_TRUE(std::isnan(pba::crosscheck::checkUse(rows, 1, true)));
  EXPECT_TRUE(std::isnan(pba::crosscheck::checkUse(rows, 0, false, "bullet")));
}

// Every report file shows the use: a column of checks.csv, a field of each row and each check in results.json, a
// column and a sentence per check in summary.md and index.html.
TEST(CheckUse, EveryReportFileShowsIt) {
  const fs::path d = pba::testing::freshDir("check_use");
  const auto r = pba::testing::shell(d, std::string(PBA_CROSSCHECK_EXE) + " run free_fall --out rep");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = pba::testing::slurp(d / "rep" / "checks.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scene,engine,check,quantity,measured,reference,deviation,tolerance,unit,verdict,use");
  const auto json = nlohmann::json::parse(pba::testing::slurp(d / "rep" / "results.json"));
  const auto& scene = json.at("scenes").at(0);
  EXPECT_TRUE(scene.at("rows").at(0).contains("use"));
  EXPECT_EQ(scene.at("checks").at(0).at("index"), 1);
  EXPECT_FALSE(scene.at("checks").at(0).at("use").get<std::string>().empty());
  for (const char* file : {"summary.md", "index.html"}) {
    const std::string text = pba::testing::slurp(d / "rep" / file);
    EXPECT_NE(text.find("Use (worst "), std::string::npos) << file;
    EXPECT_NE(text.find(file == std::string("index.html") ? "<th>use</th>" : "| tolerance | use |"), std::string::npos)
        << file;
  }
  fs::remove_all(d);
}

// The suite's report (reports/results.json, which the suite regenerates byte for byte): a judged agree check whose
// use is below kLowUse carries kLowUseMarker and its reason in its why, and one at or above it does not (a stale
// reason is a wrong one). A tighter derived bound is the other way out: it raises the use to 1 % or more.
TEST(CheckUse, AJudgedCheckBelowOnePercentStatesWhy) {
  const auto json = nlohmann::json::parse(pba::testing::slurp(fs::path(PBA_SOURCE_DIR) / "reports" / "results.json"));
  int low = 0;
  for (const auto& scene : json.at("scenes")) {
    const std::string name = scene.at("name").get<std::string>();
    const auto file = pba::crosscheck::loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + name + ".toml");
    ASSERT_EQ(scene.at("checks").size(), file.checks.size()) << name << ": regenerate reports/";
    for (const auto& check : scene.at("checks")) {
      const std::string use = check.at("use").get<std::string>();
      if (check.at("mode") != "agree" || use.empty()) continue;
      const std::size_t index = check.at("index").get<std::size_t>();
      const std::string& why = file.checks.at(index - 1).why;
      const bool marked = why.find(pba::crosscheck::kLowUseMarker) != std::string::npos;
      const bool below = std::stod(use) < pba::crosscheck::kLowUse;
      low += below;
      EXPECT_EQ(marked, below) << name << " check " << index << " (" << check.at("metric").get<std::string>()
                               << "): use " << use << (below ? ", no reason given: add \"" : ", remove \"")
                               << pba::crosscheck::kLowUseMarker << " ...\" to its why";
    }
  }
  EXPECT_GT(low, 0);  // the suite has exact checks: a report without uses would pass this test vacuously
}

}  // namespace
