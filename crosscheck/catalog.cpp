// SPDX-License-Identifier: MIT
#include "crosscheck/catalog.h"

#include <algorithm>

namespace pba::crosscheck {
const std::vector<std::string>& profileNames() {
  // The Runge-Kutta profiles come last: a profile's place sets its column and its plot style in every report, so
  // appending them left the earlier reports as they were.
  static const std::vector<std::string> names = {"analytic", "core", "core-symplectic", "core-printed", "bullet",
                                                 "bullet-defaults", "ode", "ode-defaults", "box2d",
                                                 "box2d-defaults", "core-midpoint", "core-rk4"};
  return names;
}

namespace {
/// One metric: whether it is taken over all bodies, and the quantities each of its items carries (Item::vars, set
/// in metrics*.cpp and checks.cpp; metrics_test checks that they set exactly these).
struct MetricEntry {
  std::string name;
  bool sceneWide;
  std::vector<std::string> itemQuantities;
};

const std::vector<MetricEntry>& metricTable() {
  static const std::vector<MetricEntry> table = {
      {"apex_heights", false, {"t", "k", "v_impact"}},
      {"impact_times", false, {"t", "k", "v_impact"}},
      {"rest_height", false, {"t", "k"}},
      {"max_depth", false, {"t", "k"}},
      {"time_to_rest", false, {"t", "k", "v_rest"}},
      {"trajectory", false, {"t", "k"}},
      {"energy_drift", false, {"t", "k", "m", "v_impact"}},
      {"convergence_order", false, {}},
      {"error_sign", false, {"dt"}},
      {"final_velocity", false, {"t"}},
      {"final_direction", false, {"t"}},
      {"rebound_velocity", false, {"t", "v_impact"}},
      {"angle", false, {"t", "k"}},
      {"rest_tilt", false, {"t", "k"}},
      {"displacement", false, {"t"}},
      {"period", false, {"t", "k"}},
      {"amplitude_growth", false, {"t", "k"}},
      {"stability_limit", false, {"t", "omega"}},
      {"divergence_step", false, {}},
      // over all bodies (no `body` key):
      {"total_momentum_change", true, {"t"}},
      {"total_energy_change", true, {"t"}},
      {"max_penetration", true, {"t"}},
      {"mean_height", true, {"t"}},
      {"max_speed", true, {"t"}},
      {"kinetic_energy", true, {"t"}},
      {"mass_center_drift", true, {"t"}},
  };
  return table;
}

const MetricEntry* findMetric(const std::string& metric) {
  for (const MetricEntry& m : metricTable())
    if (m.name == metric) return &m;
  return nullptr;
}
}  // namespace

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricEntry& m : metricTable()) out.push_back(m.name);
    return out;
  }();
  return names;
}

bool isSceneWideMetric(const std::string& metric) {
  const MetricEntry* m = findMetric(metric);
  return m && m->sceneWide;
}

const std::vector<std::string>& metricItemQuantities(const std::string& metric) {
  static const std::vector<std::string> none;
  const MetricEntry* m = findMetric(metric);
  return m ? m->itemQuantities : none;
}
}  // namespace pba::crosscheck
