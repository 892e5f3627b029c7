// SPDX-License-Identifier: MIT
#include "crosscheck/scene/names.h"

#include <algorithm>

namespace pba::crosscheck {
namespace {
/// One metric: whether it is taken over all bodies, the labels of its items as a check's `quantities` names them
/// (metrics*.cpp and checks.cpp give them these labels; a pattern ends in <n>: 1, 2, ...; <t>: a time; <dt>: a dt of
/// the sweep), the labels it adds for a box or polygon only, and the quantities each item carries for the check's
/// expressions (Item::vars, set in metrics*.cpp and checks.cpp; metrics_test checks that they set exactly these).
struct MetricEntry {
  std::string name;
  bool sceneWide;
  std::vector<std::string> itemLabels, rigidLabels, itemQuantities;
};

const std::vector<MetricEntry>& metricTable() {
  static const std::vector<MetricEntry> table = {
      {"apex_heights", false, {"apex_<n>"}, {}, {"t", "k", "v_impact"}},
      {"impact_times", false, {"impact_<n>"}, {}, {"t", "k", "v_impact"}},
      {"rest_height", false, {"rest_height"}, {}, {"t", "k"}},
      {"max_depth", false, {"max_depth"}, {}, {"t", "k"}},
      {"time_to_rest", false, {"time_to_rest"}, {}, {"t", "k", "v_rest"}},
      {"trajectory", false, {"max_deviation", "rms_deviation"}, {}, {"t", "k"}},
      {"energy_drift", false, {"energy_change"}, {}, {"t", "k", "m", "v_impact"}},
      {"convergence_order", false, {"order"}, {}, {}},
      {"error_sign", false, {"sign_dt_<dt>"}, {}, {"dt"}},
      {"final_velocity", false, {"vx", "vy", "vz"}, {"omega"}, {"t"}},
      {"final_direction", false, {"angle"}, {}, {"t"}},
      {"rebound_velocity", false, {"vx", "vy", "vz", "speed"}, {"omega"}, {"t", "v_impact"}},
      {"angle", false, {"max_angle_deviation"}, {}, {"t", "k"}},
      {"rest_tilt", false, {"rest_tilt"}, {}, {"t", "k"}},
      {"displacement", false, {"dx", "dy", "dz"}, {"d_angle"}, {"t"}},
      {"period", false, {"period"}, {}, {"t", "k"}},
      {"amplitude_growth", false, {"growth_per_step"}, {}, {"t", "k"}},
      {"stability_limit", false, {"dt_max"}, {}, {"t", "omega"}},
      {"divergence_step", false, {"step"}, {}, {}},
      // over all bodies (no `body` key):
      {"total_momentum_change", true, {"momentum_change"}, {}, {"t"}},
      {"total_energy_change", true, {"relative_energy_change"}, {}, {"t"}},
      {"max_penetration", true, {"max_penetration"}, {}, {"t"}},
      {"mean_height", true, {"mean_height"}, {}, {"t"}},
      {"max_speed", true, {"max_speed"}, {}, {"t"}},
      {"kinetic_energy", true, {"ke_t<t>"}, {}, {"t"}},
      {"mass_center_drift", true, {"mass_center_drift"}, {}, {"t"}},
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

std::vector<std::string> metricQuantities(const std::string& metric, bool rigid) {
  const MetricEntry* m = findMetric(metric);
  if (!m) return {};
  std::vector<std::string> out = m->itemLabels;
  if (rigid) out.insert(out.end(), m->rigidLabels.begin(), m->rigidLabels.end());
  return out;
}
}  // namespace pba::crosscheck
