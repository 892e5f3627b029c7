// SPDX-License-Identifier: MIT
#include "crosscheck/catalog.h"

#include <algorithm>
#include <map>

namespace pba::crosscheck {
const std::vector<std::string>& profileNames() {
  // The Runge-Kutta profiles come last: a profile's place sets its column and its plot style in every report, so
  // appending them left the earlier reports as they were.
  static const std::vector<std::string> names = {"analytic", "core", "core-symplectic", "core-printed", "bullet",
                                                 "bullet-defaults", "ode", "ode-defaults", "box2d",
                                                 "box2d-defaults", "core-midpoint", "core-rk4"};
  return names;
}
const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = {
      "apex_heights", "impact_times", "rest_height", "max_depth", "time_to_rest", "trajectory", "energy_drift",
      "convergence_order", "error_sign", "final_velocity", "final_direction", "rebound_velocity",
      "angle", "rest_tilt", "displacement", "period", "amplitude_growth", "stability_limit",
      "divergence_step",
      // over all bodies (no `body` key):
      "total_momentum_change", "total_energy_change", "max_penetration", "mean_height", "max_speed",
      "kinetic_energy", "mass_center_drift"};
  return names;
}

bool isSceneWideMetric(const std::string& metric) {
  static const std::vector<std::string> names = {"total_momentum_change", "total_energy_change", "max_penetration",
                                                 "mean_height", "max_speed", "kinetic_energy", "mass_center_drift"};
  return std::find(names.begin(), names.end(), metric) != names.end();
}

std::vector<std::string> metricQuantities(const std::string& metric, bool rigid) {
  static const std::map<std::string, std::vector<std::string>> items = {
      {"apex_heights", {"apex_<n>"}}, {"impact_times", {"impact_<n>"}}, {"rest_height", {"rest_height"}},
      {"max_depth", {"max_depth"}}, {"time_to_rest", {"time_to_rest"}},
      {"trajectory", {"max_deviation", "rms_deviation"}}, {"energy_drift", {"energy_change"}},
      {"convergence_order", {"order"}}, {"error_sign", {"sign_dt_<dt>"}}, {"final_velocity", {"vx", "vy", "vz"}},
      {"final_direction", {"angle"}}, {"rebound_velocity", {"vx", "vy", "vz", "speed"}},
      {"angle", {"max_angle_deviation"}}, {"rest_tilt", {"rest_tilt"}}, {"displacement", {"dx", "dy", "dz"}},
      {"period", {"period"}}, {"amplitude_growth", {"growth_per_step"}}, {"stability_limit", {"dt_max"}},
      {"divergence_step", {"step"}}, {"total_momentum_change", {"momentum_change"}},
      {"total_energy_change", {"relative_energy_change"}}, {"max_penetration", {"max_penetration"}},
      {"mean_height", {"mean_height"}}, {"max_speed", {"max_speed"}}, {"kinetic_energy", {"ke_t<t>"}},
      {"mass_center_drift", {"mass_center_drift"}}};
  const auto found = items.find(metric);
  if (found == items.end()) return {};
  std::vector<std::string> out = found->second;
  if (rigid && (metric == "final_velocity" || metric == "rebound_velocity")) out.push_back("omega");
  if (rigid && metric == "displacement") out.push_back("d_angle");
  return out;
}
}  // namespace pba::crosscheck
