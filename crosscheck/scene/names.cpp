// SPDX-License-Identifier: MIT
#include "crosscheck/scene/names.h"

namespace pba::crosscheck {
const std::vector<std::string>& profileNames() {
  // The Runge-Kutta profiles come last: a profile's place sets its column and its plot style in every report, so
  // appending them left the earlier reports as they were.
  static const std::vector<std::string> names = {"analytic", "core", "core-symplectic", "core-printed", "bullet",
                                                 "bullet-defaults", "ode", "ode-defaults", "box2d",
                                                 "box2d-defaults", "core-midpoint", "core-rk4"};
  return names;
}

}  // namespace pba::crosscheck
