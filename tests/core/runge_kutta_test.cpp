// SPDX-License-Identifier: MIT
// Midpoint and RK4 against their exact one-step factors; explicit and semi-implicit Euler unchanged in CoreEngine;
// the names of the core profiles and hint models.
#include <gtest/gtest.h>

#include <cmath>

#include "core/engine/core_engine.h"
#include "core/forces/force_field.h"
#include "core/forces/forces.h"
#include "core/integrators/runge_kutta.h"

namespace pba {
namespace {
constexpr double kRoundoff = 1e-15;  // relative: one step of a few dozen operations on numbers of size ~1

// A particle of mass m on a spring of rest length 0 to the origin (F8 is then -k x: linear), with optional F7.
Scene oscillator(double k, double m, double c) {
  Scene s;
  s.gravity = Vec3::Zero();
  Body b;
  b.name = "p";
  b.shape = Shape::Particle;
  b.mass = m;
  s.bodies = {b};
  s.springs = {Spring{"p", "", Vec3::Zero(), k, 0.0}};
  if (c > 0.0) s.dampings = {LinearDamping{"p", c}};
  return s;
}

ForceFunction fieldOf(const Scene& s, ForceField& field) {
  field.load(s, FormulaVariant::Corrected);
  return [&field](const std::vector<PointMass>& y, std::vector<Vec3>& f) { field.evaluate(y, f); };
}

// Oracle: on y' = A y with A = [[0, 1], [-w², 0]] and h = dt, (hA)² = -(w h)² I, so the one-step maps are
// midpoint (1 - y²/2) I + hA and RK4 (1 - y²/2 + y⁴/24) I + (1 - y²/6) hA, with y = w h.
TEST(RungeKutta, OscillatorStepIsTheExactAmplificationMatrix) {
  const double k = 100.0, m = 1.0, w = 10.0, dt = 0.01, y = w * dt, x0 = 0.3, v0 = -2.0;
  const Scene s = oscillator(k, m, 0.0);
  ForceField field;
  const ForceFunction f = fieldOf(s, field);
  RungeKuttaScratch scratch;
  std::vector<PointMass> mid = {{Vec3(x0, 0, 0), Vec3(v0, 0, 0), 1.0 / m}}, rk4 = mid;
  stepMidpoint(mid, f, dt, scratch);
  stepRungeKutta4(rk4, f, dt, scratch);
  const double a2 = 1.0 - y * y / 2.0;
  EXPECT_NEAR(mid[0].position.x(), a2 * x0 + dt * v0, kRoundoff);
  EXPECT_NEAR(mid[0].velocity.x(), a2 * v0 - dt * w * w * x0, 10 * kRoundoff);
  const double a4 = 1.0 - y * y / 2.0 + std::pow(y, 4) / 24.0, b4 = 1.0 - y * y / 6.0;
  EXPECT_NEAR(rk4[0].position.x(), a4 * x0 + b4 * dt * v0, kRoundoff);
  EXPECT_NEAR(rk4[0].velocity.x(), a4 * v0 - b4 * dt * w * w * x0, 10 * kRoundoff);
}

// Oracle: F7 alone is v' = -(c/m) v: one step multiplies v by the method's polynomial in z = -c dt / m.
TEST(RungeKutta, DecayIsThePolynomialOfTheMethod) {
  const double c = 3.0, m = 2.0, dt = 0.1, z = -c * dt / m;
  Scene s = oscillator(1.0, m, c);
  s.springs.clear();
  ForceField field;
  const ForceFunction f = fieldOf(s, field);
  RungeKuttaScratch scratch;
  std::vector<PointMass> mid = {{Vec3::Zero(), Vec3(1, -2, 4), 1.0 / m}}, rk4 = mid;
  stepMidpoint(mid, f, dt, scratch);
  stepRungeKutta4(rk4, f, dt, scratch);
  const double r2 = 1.0 + z + z * z / 2.0, r4 = r2 + z * z * z / 6.0 + z * z * z * z / 24.0;
  EXPECT_LE((mid[0].velocity - r2 * Vec3(1, -2, 4)).norm(), 4 * kRoundoff);
  EXPECT_LE((rk4[0].velocity - r4 * Vec3(1, -2, 4)).norm(), 4 * kRoundoff);
}

// Oracle: the two Euler profiles of CoreEngine give, bit for bit, the loop of F4 (or semi-implicit Euler) on
// F6 + F7 as it was before forces were evaluated on a whole state.
TEST(CoreEngine, EulerSchemesAreBitIdenticalToTheDirectLoop) {
  Scene s;
  Body b;
  b.name = "p";
  b.shape = Shape::Particle;
  b.mass = 1.5;
  b.velocity = Vec3(5, 10, -1);
  s.bodies = {b};
  s.dampings = {LinearDamping{"p", 0.7}};
  s.timeStep = 0.001;
  for (const Integrator integrator : {Integrator::ExplicitEuler, Integrator::SymplecticEuler}) {
    CoreEngine core("core", {integrator, FormulaVariant::Corrected});
    core.load(s);
    PointMass p{b.position, b.velocity, 1.0 / b.mass};
    for (int i = 0; i < 500; ++i) {
      const Vec3 force = weightForce(1.0 / p.invMass, s.gravity) + dampingForce(0.7, p.velocity);
      if (integrator == Integrator::ExplicitEuler) stepExplicitEuler(p, force, s.timeStep);
      else stepSymplecticEuler(p, force, s.timeStep);
      core.step();
    }
    EXPECT_EQ(core.state()[0].position, p.position);
    EXPECT_EQ(core.state()[0].velocity, p.velocity);
  }
}

// Oracle: the rigid-body loop (F20, F21) has Euler forms only: RK4 and midpoint say so instead of running Euler.
TEST(CoreEngine, RungeKuttaRefusesBoxes) {
  Scene s;
  s.dimension = 2;
  Body b;
  b.name = "box";
  b.shape = Shape::Box;
  b.size = Vec2(1, 1);
  s.bodies = {b};
  std::string why;
  EXPECT_FALSE(CoreEngine("rk4", {Integrator::RungeKutta4}).supports(s, &why));
  EXPECT_NE(why.find("midpoint and RK4"), std::string::npos) << why;
  EXPECT_TRUE(CoreEngine("symplectic", {Integrator::SymplecticEuler}).supports(s, nullptr));
}

}  // namespace
}  // namespace pba
