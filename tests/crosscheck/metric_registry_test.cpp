// SPDX-License-Identifier: MIT
// The metric registry: one entry per metric, each with its measure function, the labels of its items and the
// quantities they carry; and the verdicts' text, the one table every report writes them from.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/suite.h"

namespace pba::crosscheck {
namespace {
// True if `label` is named by `pattern` ("apex_<n>" names apex_1, apex_2, ...; a plain pattern names itself).
bool named(const std::string& pattern, const std::string& label) {
  const std::size_t open = pattern.find('<');
  if (open == std::string::npos) return label == pattern;
  return label.size() > open && label.compare(0, open, pattern, 0, open) == 0;
}

bool namedByAny(const std::vector<std::string>& patterns, const std::string& label) {
  for (const std::string& p : patterns)
    if (named(p, label)) return true;
  return false;
}

// Oracle: every entry is complete: a unique name, a measure function, labels, and the properties its kind of runs
// needs (a deviation metric the unit of its offset, a sweep the fewest time steps it measures with).
TEST(MetricRegistry, EveryMetricHasItsMeasureFunctionLabelsAndProperties) {
  std::set<std::string> names;
  for (const MetricDef& m : metricRegistry()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " is registered twice";
    EXPECT_NE(m.measure, nullptr) << m.name;
    EXPECT_FALSE(m.itemLabels.empty()) << m.name;
    EXPECT_EQ(m.runs == MetricRuns::Deviation, !m.offsetUnit.empty()) << m.name;
    EXPECT_EQ(m.runs == MetricRuns::DtSweep, m.minDts >= 1) << m.name;
    EXPECT_TRUE(!m.sweepAlongGravity || m.runs == MetricRuns::DtSweep) << m.name;
    EXPECT_EQ(findMetric(m.name), &m);
  }
  EXPECT_EQ(metricNames().size(), metricRegistry().size());
  EXPECT_EQ(findMetric("no_such_metric"), nullptr);
  EXPECT_THROW(metricDef("no_such_metric"), std::invalid_argument);
}

// Oracle: the loader's messages list the metrics of a kind from the table, in its order.
TEST(MetricRegistry, MessagesNameTheMetricsOfAKindFromTheTable) {
  EXPECT_EQ(metricNamesWhere([](const MetricDef& m) { return m.runs == MetricRuns::Deviation; }),
            "'trajectory' and 'angle'");
  EXPECT_EQ(metricNamesWhere([](const MetricDef& m) { return m.runs == MetricRuns::DtSweep; }),
            "'convergence_order' and 'error_sign'");
  EXPECT_EQ(metricNamesWhere([](const MetricDef& m) { return m.name.rfind("max_", 0) == 0; }),
            "'max_depth', 'max_penetration' and 'max_speed'");
  EXPECT_EQ(metricNamesWhere([](const MetricDef&) { return false; }), "");
}

// Oracle: measured through the table on a real bounce (core against the analytic motion), every metric's items
// carry labels its entry names and exactly the quantities its entry lists: the function, the labels and the
// quantities of one entry belong together. Only the oscillator metrics find nothing to measure (no spring).
TEST(MetricRegistry, EachMeasureFunctionGivesTheLabelsAndQuantitiesOfItsEntry) {
  const std::vector<SceneFile> files = loadSuite({"bounce_e08"}, PBA_SCENES_DIR);
  ASSERT_EQ(files.size(), 1u);
  RunCache runs(files[0].scene);
  const Trajectory& run = runs.get("core");
  const Trajectory& reference = runs.get("analytic");
  ASSERT_TRUE(run.ok() && reference.ok());
  const std::vector<double> offset, dts = {0.004, 0.002, 0.001}, errors = {4e-3, -2e-3, 1e-3};
  std::set<std::string> measured;
  for (const MetricDef& m : metricRegistry()) {
    std::string note, failure;
    const MeasureInput in{m.name, files[0].scene, run, &reference, 0, offset, dts, errors, OneStep(), &note, &failure};
    const std::vector<Item> items = m.measure(in);
    if (!items.empty()) measured.insert(m.name);
    std::vector<std::string> labels = m.itemLabels;
    labels.insert(labels.end(), m.rigidLabels.begin(), m.rigidLabels.end());
    for (const Item& it : items) {
      EXPECT_TRUE(namedByAny(labels, it.label)) << m.name << " gave an item '" << it.label << "'";
      std::set<std::string> carried;
      for (const auto& [key, value] : it.vars) carried.insert(key);
      EXPECT_EQ(carried, std::set<std::string>(m.itemQuantities.begin(), m.itemQuantities.end())) << m.name;
    }
  }
  EXPECT_EQ(measured.size(), metricRegistry().size() - 3) << "period, amplitude_growth, stability_limit need a spring";
  EXPECT_FALSE(measured.count("period") || measured.count("amplitude_growth") || measured.count("stability_limit"));
}

// Oracle: each verdict's text is what the reports have always written, and reads back to the verdict.
TEST(Verdict, TextIsTheReportsAndRoundTrips) {
  const std::vector<std::pair<Verdict, std::string>> all = {{Verdict::Pass, "pass"},          {Verdict::Info, "info"},
                                                            {Verdict::NotApplicable, "n/a"},  {Verdict::Fail, "fail"},
                                                            {Verdict::Diverged, "diverged"},  {Verdict::Error, "error"},
                                                            {Verdict::NotBuilt, "not built"}, {Verdict::Ran, "ran"}};
  for (const auto& [v, text] : all) {
    EXPECT_EQ(verdictText(v), text);
    EXPECT_EQ(verdictFromText(text), v) << text;
  }
  EXPECT_FALSE(verdictFromText("FAIL"));
  EXPECT_FALSE(verdictFromText(""));
  EXPECT_FALSE(verdictFromText("passed"));
}

// Oracle: the worst verdict of a group wins in the report (error > diverged > fail > n/a > info > pass), by the
// enum's order; the failures are the ones that make `crosscheck` exit 1.
TEST(Verdict, SeverityOrderAndFailures) {
  EXPECT_LT(Verdict::Pass, Verdict::Info);
  EXPECT_LT(Verdict::Info, Verdict::NotApplicable);
  EXPECT_LT(Verdict::NotApplicable, Verdict::Fail);
  EXPECT_LT(Verdict::Fail, Verdict::Diverged);
  EXPECT_LT(Verdict::Diverged, Verdict::Error);
  for (Verdict v : {Verdict::Fail, Verdict::Diverged, Verdict::Error}) EXPECT_TRUE(isFailure(v)) << verdictText(v);
  for (Verdict v : {Verdict::Pass, Verdict::Info, Verdict::NotApplicable, Verdict::NotBuilt, Verdict::Ran})
    EXPECT_FALSE(isFailure(v)) << verdictText(v);
}
}  // namespace
}  // namespace pba::crosscheck
