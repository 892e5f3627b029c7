// SPDX-License-Identifier: MIT
// The metric table: one entry per metric, with the function that measures it from its MeasureInput.
#include "crosscheck/metrics/metric_registry.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "crosscheck/metrics/metrics_scene.h"

namespace pba::crosscheck {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

HeightFrame frame(const MeasureInput& in) { return HeightFrame::of(in.scene, in.body); }
bool rigid(const MeasureInput& in) { return isRigid2D(in.scene.bodies[in.body]); }

std::vector<Item> apexes(const MeasureInput& in) { return apexHeights(in.run, frame(in), in.body); }
std::vector<Item> impacts(const MeasureInput& in) { return impactTimes(in.run, frame(in), in.body); }
std::vector<Item> restingHeight(const MeasureInput& in) { return restHeight(in.run, frame(in), in.body); }
std::vector<Item> deepest(const MeasureInput& in) { return maxDepth(in.run, frame(in), in.body); }
std::vector<Item> rest(const MeasureInput& in) {
  return timeToRest(in.run, in.body, restSpeed(in.scene, in.body, in.scene.timeStep));
}
std::vector<Item> bodyEnergy(const MeasureInput& in) { return energyDrift(in.run, in.scene, in.body); }
std::vector<Item> velocity(const MeasureInput& in) { return finalVelocity(in.run, in.body, rigid(in)); }
std::vector<Item> direction(const MeasureInput& in) { return finalDirection(in.run, in.body); }
std::vector<Item> rebound(const MeasureInput& in) {
  return reboundVelocity(in.run, in.scene.gravity, in.body, rigid(in));
}
std::vector<Item> tilt(const MeasureInput& in) { return restTilt(in.run, in.scene, in.body); }
std::vector<Item> moved(const MeasureInput& in) { return displacement(in.run, in.body, rigid(in)); }
std::vector<Item> momentum(const MeasureInput& in) { return totalMomentumChange(in.run, in.scene); }
std::vector<Item> sceneEnergy(const MeasureInput& in) { return totalEnergyChange(in.run, in.scene); }
std::vector<Item> penetration(const MeasureInput& in) { return maxPenetration(in.run, in.scene); }
std::vector<Item> height(const MeasureInput& in) { return meanHeight(in.run, in.scene); }
std::vector<Item> speed(const MeasureInput& in) { return maxSpeed(in.run); }
std::vector<Item> kinetic(const MeasureInput& in) { return kineticEnergy(in.run, in.scene); }
std::vector<Item> massCenter(const MeasureInput& in) { return massCenterDrift(in.run, in.scene); }

std::vector<Item> deviation(const MeasureInput& in) {
  const Vec3 down = in.scene.gravity.norm() > 0 ? Vec3(in.scene.gravity.normalized()) : Vec3::Zero();
  return trajectoryDeviation(in.run, *in.reference, in.body, down, in.offset);
}
std::vector<Item> angleOff(const MeasureInput& in) { return angleDeviation(in.run, *in.reference, in.body, in.offset); }

// F8, F9: the body's oscillator or orbit, or none (with the reason in *failure).
std::optional<Oscillator> oscillator(const MeasureInput& in) {
  std::string why;
  std::optional<Oscillator> o = Oscillator::of(in.scene, in.body, &why);
  if (!o) *in.failure = in.metric + ": " + why;
  return o;
}
std::vector<Item> periodOf(const MeasureInput& in) {
  const std::optional<Oscillator> o = oscillator(in);
  return o ? period(in.run, *o) : std::vector<Item>{};
}
std::vector<Item> growth(const MeasureInput& in) {
  const std::optional<Oscillator> o = oscillator(in);
  return o ? amplitudeGrowth(in.run, *o) : std::vector<Item>{};
}
std::vector<Item> stability(const MeasureInput& in) {
  const std::optional<Oscillator> o = oscillator(in);
  if (!o) return {};
  if (!in.step) return *in.failure = in.metric + ": a closed form has no step map", std::vector<Item>{};
  return stabilityLimit(in.scene, *o, in.step, in.failure);
}

// The step k at which the run diverged; a run that did not fails the check.
std::vector<Item> divergence(const MeasureInput& in) {
  if (in.run.status == RunStatus::Diverged)
    return {Item{"step", static_cast<double>(in.run.sampleCount()), "step", {}}};
  *in.note = "did not diverge in " + std::to_string(in.scene.stepCount) + " steps";
  return {Item{"step", kNaN, "step", {}}};
}

std::vector<Item> order(const MeasureInput& in) {
  std::vector<double> magnitude;
  for (double e : in.sweepErrors) magnitude.push_back(std::fabs(e));
  return {Item{"order", fitOrder(in.dts, magnitude), "1", {}}};
}
std::vector<Item> signs(const MeasureInput& in) {
  std::vector<Item> out;
  for (std::size_t i = 0; i < in.sweepErrors.size(); ++i) {
    const double e = in.sweepErrors[i];
    char label[48];
    std::snprintf(label, sizeof label, "sign_dt_%.6g", in.dts[i]);
    out.push_back(Item{label, e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0), "1", {{"dt", in.dts[i]}}});
  }
  return out;
}

// An entry with its optional properties set by name: metric(...).rigid({"omega"}).hint(MetricHint::Bounce).
struct Entry : MetricDef {
  Entry(std::string name, MetricScope scope, std::vector<std::string> labels, std::vector<std::string> quantities,
        MeasureFunction fn) {
    this->name = std::move(name), this->scope = scope, itemLabels = std::move(labels);
    itemQuantities = std::move(quantities), measure = fn;
  }
  Entry rigid(std::vector<std::string> labels) { return rigidLabels = std::move(labels), *this; }
  Entry deviation(std::string unit) { return runs = MetricRuns::Deviation, offsetUnit = std::move(unit), *this; }
  Entry sweep(std::size_t fewest, bool alongG) {
    return runs = MetricRuns::DtSweep, minDts = fewest, sweepAlongGravity = alongG, *this;
  }
  Entry ofDivergence() { return judgesDivergence = true, *this; }
  Entry steppingTheEngine() { return stepsTheEngine = true, *this; }
  Entry drawnAsApexes() { return apexPanel = true, *this; }
  Entry hinting(MetricHint h) { return hint = h, *this; }
};
constexpr MetricScope kBody = MetricScope::Body, kScene = MetricScope::Scene;
using H = MetricHint;
}  // namespace

const std::vector<MetricDef>& metricRegistry() {
  static const std::vector<MetricDef> table = {
      Entry("apex_heights", kBody, {"apex_<n>"}, {"t", "k", "v_impact"}, apexes).hinting(H::Bounce).drawnAsApexes(),
      Entry("impact_times", kBody, {"impact_<n>"}, {"t", "k", "v_impact"}, impacts),
      Entry("rest_height", kBody, {"rest_height"}, {"t", "k"}, restingHeight).hinting(H::PositionCorrection),
      Entry("max_depth", kBody, {"max_depth"}, {"t", "k"}, deepest),
      Entry("time_to_rest", kBody, {"time_to_rest"}, {"t", "k", "v_rest"}, rest).hinting(H::PositionCorrection),
      Entry("trajectory", kBody, {"max_deviation", "rms_deviation"}, {"t", "k"}, deviation)
          .deviation("m along g")
          .hinting(H::Integration),
      Entry("energy_drift", kBody, {"energy_change"}, {"t", "k", "m", "v_impact"}, bodyEnergy).hinting(H::Integration),
      Entry("convergence_order", kBody, {"order"}, {}, order).sweep(3, false),  // an order needs two error ratios
      Entry("error_sign", kBody, {"sign_dt_<dt>"}, {"dt"}, signs).sweep(1, true),
      Entry("final_velocity", kBody, {"vx", "vy", "vz"}, {"t"}, velocity).rigid({"omega"}).hinting(H::PairImpulse),
      Entry("final_direction", kBody, {"angle"}, {"t"}, direction),
      Entry("rebound_velocity", kBody, {"vx", "vy", "vz", "speed"}, {"t", "v_impact"}, rebound)
          .rigid({"omega"})
          .hinting(H::Bounce),
      Entry("angle", kBody, {"max_angle_deviation"}, {"t", "k"}, angleOff).deviation("rad").hinting(H::Integration),
      Entry("rest_tilt", kBody, {"rest_tilt"}, {"t", "k"}, tilt),
      Entry("displacement", kBody, {"dx", "dy", "dz"}, {"t"}, moved).rigid({"d_angle"}),
      Entry("period", kBody, {"period"}, {"t", "k"}, periodOf),
      Entry("amplitude_growth", kBody, {"growth_per_step"}, {"t", "k"}, growth),
      Entry("stability_limit", kBody, {"dt_max"}, {"t", "omega"}, stability).steppingTheEngine(),
      Entry("divergence_step", kBody, {"step"}, {}, divergence).ofDivergence(),
      Entry("total_momentum_change", kScene, {"momentum_change"}, {"t"}, momentum).hinting(H::PairImpulse),
      Entry("total_energy_change", kScene, {"relative_energy_change"}, {"t"}, sceneEnergy).hinting(H::PairImpulse),
      Entry("max_penetration", kScene, {"max_penetration"}, {"t"}, penetration).hinting(H::PositionCorrection),
      Entry("mean_height", kScene, {"mean_height"}, {"t"}, height),
      Entry("max_speed", kScene, {"max_speed"}, {"t"}, speed),
      Entry("kinetic_energy", kScene, {"ke_t<t>"}, {"t"}, kinetic),
      Entry("mass_center_drift", kScene, {"mass_center_drift"}, {"t"}, massCenter),
  };
  return table;
}

const MetricDef* findMetric(const std::string& name) {
  for (const MetricDef& m : metricRegistry())
    if (m.name == name) return &m;
  return nullptr;
}

const MetricDef& metricDef(const std::string& name) {
  if (const MetricDef* m = findMetric(name)) return *m;
  throw std::invalid_argument("unknown metric '" + name + "'");
}

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricDef& m : metricRegistry()) out.push_back(m.name);
    return out;
  }();
  return names;
}

bool isSceneWideMetric(const std::string& metric) {
  const MetricDef* m = findMetric(metric);
  return m && m->scope == MetricScope::Scene;
}

const std::vector<std::string>& metricItemQuantities(const std::string& metric) {
  static const std::vector<std::string> none;
  const MetricDef* m = findMetric(metric);
  return m ? m->itemQuantities : none;
}

std::vector<std::string> metricQuantities(const std::string& metric, bool rigid) {
  const MetricDef* m = findMetric(metric);
  if (!m) return {};
  std::vector<std::string> out = m->itemLabels;
  if (rigid) out.insert(out.end(), m->rigidLabels.begin(), m->rigidLabels.end());
  return out;
}

std::string metricNamesWhere(const std::function<bool(const MetricDef&)>& has) {
  std::vector<std::string> names;
  for (const MetricDef& m : metricRegistry())
    if (has(m)) names.push_back("'" + m.name + "'");
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}
}  // namespace pba::crosscheck
