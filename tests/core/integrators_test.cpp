// SPDX-License-Identifier: MIT
// F4 and semi-implicit Euler against their exact discrete sums; F6, F7.
#include <gtest/gtest.h>

#include "core/forces/forces.h"
#include "core/integrators/euler.h"

namespace pba {
namespace {
constexpr double kRoundoff = 1e-12;  // m: sums of a few hundred doubles of size ~10

// Oracle: F4 summed over n steps from rest, x_n = x0 + ½ g dt² n(n-1); F2 would give n².
TEST(ExplicitEuler, FreeFallMatchesDiscreteSum) {
  const double dt = 0.01;
  const int n = 200;
  const Vec3 g(0.0, -9.81, 0.0);
  PointMass p;
  p.position = Vec3(0.0, 10.0, 0.0);
  p.invMass = 0.5;
  for (int i = 0; i < n; ++i) stepExplicitEuler(p, weightForce(2.0, g), dt);
  const double k = n;
  const Vec3 expected = Vec3(0.0, 10.0, 0.0) + (0.5 * dt * dt * k * (k - 1.0)) * g;
  EXPECT_LE((p.position - expected).norm(), kRoundoff);
  EXPECT_LE((p.velocity - g * (k * dt)).norm(), kRoundoff);
}

// Oracle: semi-implicit Euler from rest, x_n = x0 + ½ g dt² n(n+1) (docs/formulas.md, F4 note).
TEST(SymplecticEuler, FreeFallMatchesDiscreteSum) {
  const double dt = 0.01;
  const int n = 200;
  const Vec3 g(0.0, -9.81, 0.0);
  PointMass p;
  for (int i = 0; i < n; ++i) stepSymplecticEuler(p, weightForce(1.0, g), dt);
  const double k = n;
  EXPECT_LE((p.position - (0.5 * dt * dt * k * (k + 1.0)) * g).norm(), kRoundoff);
}

// Oracle: the two integrators differ from F2 by ∓½ g dt t, of opposite signs (docs/formulas.md).
TEST(Integrators, ErrorsHaveOppositeSigns) {
  const double dt = 0.001, t = 1.0;
  const Vec3 g(0.0, -9.81, 0.0);
  PointMass a, b;
  for (int i = 0; i < 1000; ++i) {
    stepExplicitEuler(a, g, dt);
    stepSymplecticEuler(b, g, dt);
  }
  const double exact = 0.5 * g.y() * t * t;
  EXPECT_NEAR(a.position.y() - exact, +0.5 * 9.81 * dt * t, 1e-12);
  EXPECT_NEAR(b.position.y() - exact, -0.5 * 9.81 * dt * t, 1e-12);
}

// Oracle: F7 with g = 0 under F4 is v_n = v0 (1 - k dt / m)^n exactly (a geometric sequence).
TEST(Damping, ExplicitEulerIsGeometric) {
  const double dt = 1.0 / 240.0, k = 0.5;
  PointMass p;
  p.velocity = Vec3(10.0, 0.0, 0.0);
  for (int i = 0; i < 480; ++i) stepExplicitEuler(p, dampingForce(k, p.velocity), dt);
  EXPECT_NEAR(p.velocity.x(), 10.0 * std::pow(1.0 - k * dt, 480), 1e-12);
  EXPECT_NEAR(p.velocity.x(), 3.674959, 1e-6);  // docs/findings.md, measured in all three engines
}

// Oracle: F6 and F7 by hand.
TEST(Forces, WeightAndDampingByHand) {
  EXPECT_EQ(weightForce(2.0, Vec3(0, -9.81, 0)), Vec3(0, -19.62, 0));
  EXPECT_EQ(dampingForce(0.5, Vec3(2, -4, 6)), Vec3(-1, 2, -3));
}

}  // namespace
}  // namespace pba
