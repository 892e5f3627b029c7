// SPDX-License-Identifier: MIT
// Runge-Kutta integrators for particles and spheres: explicit midpoint (RK2) and the classic RK4. The course
// names Runge-Kutta ("take several instants into account") without a formula; these are the textbook tableaux.
#pragma once
#include <functional>
#include <vector>

#include "core/integrators/euler.h"

namespace pba {

/// Total force on each body at a state of all bodies, N (e.g. ForceField::evaluate).
using ForceFunction = std::function<void(const std::vector<PointMass>&, std::vector<Vec3>&)>;

/// Buffers reused from step to step (a step allocates nothing once they have grown).
struct RungeKuttaScratch {
  std::vector<PointMass> stage;
  std::vector<Vec3> force, sumVelocity, sumAcceleration;
};

/// Explicit midpoint (RK2): y_half = y + dt/2 f(y); y' = y + dt f(y_half), with y = (x, v), f = (v, F/m).
/// One-step factor on y' = λy: 1 + z + z²/2, z = λ dt.
void stepMidpoint(std::vector<PointMass>& bodies, const ForceFunction& forces, double dt, RungeKuttaScratch& s);
/// Classic RK4: slopes k1..k4 at t, t + dt/2 (twice), t + dt; y' = y + dt (k1 + 2 k2 + 2 k3 + k4)/6.
/// One-step factor on y' = λy: 1 + z + z²/2 + z³/6 + z⁴/24.
void stepRungeKutta4(std::vector<PointMass>& bodies, const ForceFunction& forces, double dt, RungeKuttaScratch& s);

}  // namespace pba
