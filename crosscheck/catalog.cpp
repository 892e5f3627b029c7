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
}  // namespace pba::crosscheck
