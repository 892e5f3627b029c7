// SPDX-License-Identifier: MIT
// F13–F15 and the point/sphere and point/triangle tests on crafted cases, in both formula variants.
#include <gtest/gtest.h>

#include <random>

#include "core/collision/sphere_sphere.h"
#include "core/response/sphere_sphere.h"

namespace pba {
namespace {
constexpr double kRoundoff = 1e-12;  // kg·m/s or J or m: a handful of double operations on O(1) values

SphereState sphere(const Vec3& p, const Vec3& v, double m) { return {p, v, 1.0 / m}; }
Vec3 momentum(const SphereState& a, const SphereState& b) { return a.velocity / a.invMass + b.velocity / b.invMass; }
double energy(const SphereState& a, const SphereState& b) {
  return 0.5 * (a.velocity.squaredNorm() / a.invMass + b.velocity.squaredNorm() / b.invMass);
}

// Oracle: conservation of momentum for any ε, of energy at ε = 1 (F14), on random oblique hits.
TEST(PairImpulse, ConservesMomentumAlwaysEnergyWhenElastic) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), m(0.2, 5.0), e(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    SphereState a = sphere(Vec3(0, 0, 0), Vec3(u(rng), u(rng), u(rng)) * 3, m(rng));
    SphereState b = sphere(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)) * 3, m(rng));
    const double eps = k % 2 ? 1.0 : e(rng);
    const Vec3 p0 = momentum(a, b);
    const double e0 = energy(a, b);
    const double j = applyPairImpulse(a, b, eps, FormulaVariant::Corrected);
    EXPECT_LE((momentum(a, b) - p0).norm(), kRoundoff * 10);
    if (eps == 1.0) {
      EXPECT_NEAR(energy(a, b), e0, kRoundoff * 100);
    }
    EXPECT_LE(energy(a, b), e0 + kRoundoff * 100);  // an impulse never creates energy (ε ≤ 1)
    if (j != 0.0) {
      EXPECT_GE((b.velocity - a.velocity).dot(b.position - a.position), -kRoundoff);  // now separating
    }
  }
}

// Oracle: symmetry: swapping the spheres flips N, so the impulse vector j N on "sphere 2" flips while the
// velocities come out the same.
TEST(PairImpulse, SwappingTheSpheresFlipsTheImpulse) {
  SphereState a = sphere(Vec3(0, 0, 0), Vec3(2, 0.5, 0), 1.0), b = sphere(Vec3(0.9, 0.3, 0), Vec3(-1, 0, 0), 3.0);
  SphereState a2 = a, b2 = b;
  const Vec3 N = b.position - a.position;
  const double j = applyPairImpulse(a, b, 0.7, FormulaVariant::Corrected);
  const double jSwapped = applyPairImpulse(b2, a2, 0.7, FormulaVariant::Corrected);
  EXPECT_GT(j, 0.0);  // approaching: (v2 - v1)·N < 0
  const Vec3 onSecond = j * N, onSecondSwapped = jSwapped * Vec3(-N);
  EXPECT_LE((onSecond + onSecondSwapped).norm(), kRoundoff);  // the impulse on "sphere 2" flips
  EXPECT_LE((a.velocity - a2.velocity).norm(), kRoundoff);
  EXPECT_LE((b.velocity - b2.velocity).norm(), kRoundoff);
}

// Oracle: head-on closed form vA' = (m1 − e m2)/(m1+m2) v, vB' = (1+e) m1/(m1+m2) v (momentum + restitution).
TEST(PairImpulse, HeadOnClosedForm) {
  SphereState a = sphere(Vec3(0, 0, 0), Vec3(2, 0, 0), 1.0), b = sphere(Vec3(0.99, 0, 0), Vec3::Zero(), 3.0);
  applyPairImpulse(a, b, 0.5, FormulaVariant::Corrected);
  EXPECT_NEAR(a.velocity.x(), (1.0 - 0.5 * 3.0) / 4.0 * 2.0, kRoundoff);
  EXPECT_NEAR(b.velocity.x(), 1.5 / 4.0 * 2.0, kRoundoff);
}

// Oracle: docs/formulas.md F14: the corrected form leaves separating spheres alone; the printed one pulls them back.
TEST(PairImpulse, PrintedFormActsOnSeparatingSpheres) {
  SphereState a = sphere(Vec3(0, 0, 0), Vec3(-1, 0, 0), 1.0), b = sphere(Vec3(0.9, 0, 0), Vec3(1, 0, 0), 1.0);
  SphereState a2 = a, b2 = b;
  EXPECT_EQ(applyPairImpulse(a, b, 1.0, FormulaVariant::Corrected), 0.0);
  EXPECT_EQ(a.velocity, Vec3(-1, 0, 0));
  applyPairImpulse(a2, b2, 1.0, FormulaVariant::Printed);
  EXPECT_GT(a2.velocity.x(), 0.0);  // reversed: the pair now approaches again
}

// Oracle: F15 corrected with ε = 0 leaves the pair exactly touching, moving the lighter one more.
TEST(PairCorrection, CorrectedLeavesPairTouching) {
  SphereState a = sphere(Vec3(0, 0, 0), Vec3::Zero(), 1.0), b = sphere(Vec3(0.6, 0.8, 0) * 0.7, Vec3::Zero(), 3.0);
  const double D = sphereSeparation(a.position, 0.5, b.position, 0.5);  // 0.7 − 1 = −0.3
  ASSERT_NEAR(D, -0.3, kRoundoff);
  const Vec3 a0 = a.position, b0 = b.position;
  correctPairPositions(a, b, D, 0.0, FormulaVariant::Corrected);
  EXPECT_NEAR(sphereSeparation(a.position, 0.5, b.position, 0.5), 0.0, kRoundoff);
  EXPECT_NEAR((a.position - a0).norm(), 3.0 * (b.position - b0).norm(), kRoundoff);  // m2/m1 = 3
}

// Oracle: docs/formulas.md F15: the printed N/(N·N) moves the spheres by D/‖N‖ instead of D (here ‖N‖ = 0.5).
TEST(PairCorrection, PrintedMovesByDOverNorm) {
  SphereState a = sphere(Vec3(0, 0, 0), Vec3::Zero(), 1.0), b = sphere(Vec3(0.5, 0, 0), Vec3::Zero(), 1.0);
  const double D = sphereSeparation(a.position, 0.5, b.position, 0.5);  // −0.5
  correctPairPositions(a, b, D, 0.0, FormulaVariant::Printed);
  EXPECT_NEAR(b.position.x() - a.position.x(), 0.5 + 0.5 / 0.5 * 1.0, kRoundoff);  // moved apart by |D|/‖N‖ = 1
}

// Oracle: hand cases for point/sphere and the point/triangle inside test.
TEST(StaticColliders, PointSphereAndTriangleByHand) {
  Vec3 n;
  EXPECT_NEAR(pointSphereDistance(Vec3(0, 3, 0), 0.5, Vec3::Zero(), 2.0, &n), 0.5, kRoundoff);
  EXPECT_EQ(n, Vec3(0, 1, 0));
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 0, -1);  // normal (b−a)×(c−a) = +y
  EXPECT_TRUE(projectsInsideTriangle(Vec3(0.2, 5.0, -0.2), a, b, c));
  EXPECT_TRUE(projectsInsideTriangle(Vec3(0.5, -1.0, -0.5), a, b, c));  // on the edge bc
  EXPECT_FALSE(projectsInsideTriangle(Vec3(0.8, 0.0, -0.8), a, b, c));
  EXPECT_FALSE(projectsInsideTriangle(Vec3(-0.1, 0.0, -0.1), a, b, c));
}
}  // namespace
}  // namespace pba
