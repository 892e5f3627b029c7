// SPDX-License-Identifier: MIT
// Explicit midpoint and RK4 on the state y = (x, v) of every body, with ẏ = (v, F(y)/m).
#include "core/integrators/runge_kutta.h"

namespace pba {
namespace {
// stage = y0 + h k, where the slope k = (v, F/m) is that of the state `from` with its forces `force`. `from` may
// be `stage` itself: body i reads only its own slope before overwriting it.
void advance(const std::vector<PointMass>& y0, const std::vector<PointMass>& from, const std::vector<Vec3>& force,
             double h, std::vector<PointMass>& stage) {
  stage.resize(y0.size());
  for (std::size_t i = 0; i < y0.size(); ++i) {
    const Vec3 slope = from[i].velocity;
    stage[i].invMass = y0[i].invMass;
    stage[i].position = y0[i].position + h * slope;
    stage[i].velocity = y0[i].velocity + (h * y0[i].invMass) * force[i];
  }
}
}  // namespace

void stepMidpoint(std::vector<PointMass>& bodies, const ForceFunction& forces, double dt, RungeKuttaScratch& s) {
  // Slope at the start, half a step along it, then the whole step along the slope found there.
  forces(bodies, s.force);
  advance(bodies, bodies, s.force, 0.5 * dt, s.stage);
  forces(s.stage, s.force);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    bodies[i].position += dt * s.stage[i].velocity;
    bodies[i].velocity += (dt * bodies[i].invMass) * s.force[i];
  }
}

void stepRungeKutta4(std::vector<PointMass>& bodies, const ForceFunction& forces, double dt, RungeKuttaScratch& s) {
  const std::size_t n = bodies.size();
  s.sumVelocity.assign(n, Vec3::Zero());
  s.sumAcceleration.assign(n, Vec3::Zero());
  // Weights 1, 2, 2, 1 of the slopes k1..k4; the stage of k(j+1) is y0 + h_j k_j with h = dt/2, dt/2, dt.
  const double weight[4] = {1.0, 2.0, 2.0, 1.0};
  const double h[3] = {0.5 * dt, 0.5 * dt, dt};
  s.stage = bodies;
  for (int j = 0; j < 4; ++j) {
    forces(s.stage, s.force);
    for (std::size_t i = 0; i < n; ++i) {
      s.sumVelocity[i] += weight[j] * s.stage[i].velocity;
      s.sumAcceleration[i] += (weight[j] * bodies[i].invMass) * s.force[i];
    }
    if (j < 3) advance(bodies, s.stage, s.force, h[j], s.stage);
  }
  for (std::size_t i = 0; i < n; ++i) {
    bodies[i].position += (dt / 6.0) * s.sumVelocity[i];
    bodies[i].velocity += (dt / 6.0) * s.sumAcceleration[i];
  }
}

}  // namespace pba
