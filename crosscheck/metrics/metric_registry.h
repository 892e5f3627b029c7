// SPDX-License-Identifier: MIT
// The metrics a check may name, in one table (metric_registry.cpp): each one's name, scope, the labels of its items,
// the quantities each item carries for the check's expressions, the runs it needs, and its measure function. The
// scene loader validates a check against it, checks.cpp measures with it, the report and verify read its properties.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "crosscheck/metrics/metrics.h"
#include "crosscheck/metrics/metrics_oscillator.h"

namespace pba::crosscheck {

/// A metric is taken on the check's body, or over all bodies of the scene (its checks have no `body`).
enum class MetricScope { Body, Scene };

/// The runs a metric measures beyond the profile's own run at the scene's dt.
enum class MetricRuns {
  Own,        ///< the profile's run only; the reference profile is measured the same way
  Deviation,  ///< the reference profile's run too: the items are deviations from it (their reference value is 0)
  DtSweep,    ///< the profile and the reference at each dt of the check's `dts`
};

/// Where `crosscheck verify` sends a student whose check of this metric failed (cli/verify.cpp words it).
enum class MetricHint { None, Bounce, PositionCorrection, Integration, PairImpulse };

/// What a measure function gets: the runs its MetricRuns asks for, prepared by checks.cpp.
struct MeasureInput {
  const std::string& metric;
  const Scene& scene;
  const Trajectory& run;              ///< the profile's run at the scene's dt
  const Trajectory* reference;        ///< MetricRuns::Deviation: the reference profile's run
  std::size_t body;                   ///< the check's body (0 for a scene-wide metric)
  const std::vector<double>& offset;  ///< Deviation: the expected offset at each sample (empty: none)
  const std::vector<double>& dts;     ///< DtSweep: the time steps, and the final error at each
  const std::vector<double>& sweepErrors;
  OneStep step;          ///< one step of the profile (stability_limit); empty for a closed form
  std::string* note;     ///< extra detail for the rows
  std::string* failure;  ///< why nothing could be measured
};
using MeasureFunction = std::vector<Item> (*)(const MeasureInput&);

/// One metric. The labels are a check's `quantities` names for its items: a pattern ends in <n> (1, 2, …: apex_<n>),
/// <t> (a time: ke_t<t>) or <dt> (a dt of the sweep: sign_dt_<dt>); `rigidLabels` are measured for a box or polygon
/// only. `itemQuantities` are the quantities each item carries (Item::vars; metrics_test checks they are exactly
/// these).
struct MetricDef {
  std::string name;
  MetricScope scope = MetricScope::Body;
  std::vector<std::string> itemLabels, itemQuantities;
  MeasureFunction measure = nullptr;
  std::vector<std::string> rigidLabels;
  MetricRuns runs = MetricRuns::Own;
  std::size_t minDts = 0;          ///< DtSweep: the fewest time steps it can measure with
  bool sweepAlongGravity = false;  ///< DtSweep: the error is taken along g, so the scene needs gravity
  std::string offsetUnit;          ///< Deviation: the unit of the check's `offset`, as the report words it
  bool judgesDivergence = false;   ///< a run that diverged is what it measures, not the end of the check
  bool stepsTheEngine = false;     ///< it takes single steps of the profile's engine (MeasureInput::step), which a
                                   ///< trajectory read from a file cannot give (verify does not grade it)
  bool apexPanel = false;          ///< its items are apexes: the report's apex panel draws its first check
  MetricHint hint = MetricHint::None;
};

/// Every metric, in the order `crosscheck list` and the docs give them.
const std::vector<MetricDef>& metricRegistry();
/// The metric named `name`, or nullptr.
const MetricDef* findMetric(const std::string& name);
/// The metric named `name`; throws std::invalid_argument for a name the loader would have refused.
const MetricDef& metricDef(const std::string& name);
/// Every metric's name.
const std::vector<std::string>& metricNames();
/// Metrics taken over all bodies of the scene: their checks have no `body`.
bool isSceneWideMetric(const std::string& metric);
/// The labels of a metric's items (with its rigid ones when `rigid`: the body is a box or polygon). Empty for an
/// unknown metric.
std::vector<std::string> metricQuantities(const std::string& metric, bool rigid);
/// The quantities every item of `metric` carries for its expressions (t, k, v_impact, ...). Empty for an unknown
/// metric.
const std::vector<std::string>& metricItemQuantities(const std::string& metric);
/// The names of the metrics that `has`, quoted and joined for a message: "'trajectory' and 'angle'".
std::string metricNamesWhere(const std::function<bool(const MetricDef&)>& has);

}  // namespace pba::crosscheck
