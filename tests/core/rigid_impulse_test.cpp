// SPDX-License-Identifier: MIT
// F23, F27 and F28 on fixed cases: hand formulas, conservation laws and symmetry, in both formula variants.
#include <gtest/gtest.h>

#include <cmath>

#include "core/response/rigid_impulse.h"

namespace pba::rigid2d {
namespace {
constexpr double kRoundoff = 1e-12;  // m/s, rad/s, N s, kg m²/s, J or m: a few double operations on O(1) values

RigidBody body(const Vec2& x, const Vec2& v, double angle, double w, double m, double inertia) {
  RigidBody b;
  b.position = x;
  b.velocity = v;
  b.angle = angle;
  b.angularVelocity = w;
  b.invMass = 1.0 / m;
  b.invInertia = 1.0 / inertia;
  return b;
}

/// A 2 × 1 box of 2 kg falling and spinning, 0.3 rad from level (F19: I = 2·5/12).
RigidBody fallingBox() { return body(Vec2(0, 1), Vec2(0.5, -3), 0.3, 1.0, 2.0, 2.0 * 5.0 / 12.0); }
Vec2 lowerLeftCorner(const RigidBody& b) { return worldPoint(b, Vec2(-1, -0.5)); }

// Oracle: F23's j as printed, N·((PG × N) × PG) spelled out in components; then the definition of ε:
// the contact point leaves with −ε times its approach speed.
TEST(PlaneImpulse, BoxCornerReversesNormalVelocity) {
  const double e = 0.6;
  const Vec2 n(0, 1);
  RigidBody b = fallingBox();
  const Vec2 p = lowerLeftCorner(b);
  const Vec2 pg = b.position - p;
  const Vec2 vp = b.velocity + b.angularVelocity * Vec2(b.position.y() - p.y(), p.x() - b.position.x());
  ASSERT_LT(vp.y(), 0.0);                            // the corner approaches the floor
  const double s = pg.x() * n.y() - pg.y() * n.x();  // PG × N
  const Vec2 sxpg(-s * pg.y(), s * pg.x());          // (PG × N) × PG
  const double jHand = -(1 + e) * vp.dot(n) / (1.0 / 2.0 + n.dot(sxpg) * 12.0 / 10.0);
  const double j = applyPlaneImpulse(b, p, n, e, FormulaVariant::Corrected);
  EXPECT_NEAR(j, jHand, kRoundoff);
  EXPECT_NEAR(pointVelocity(b, p).dot(n), -e * vp.dot(n), kRoundoff);
  EXPECT_LE((b.velocity - Vec2(0.5, -3 + j / 2.0)).norm(), kRoundoff);
}

// Oracle: docs/formulas.md F23: the printed update ω += PG × jN has the opposite sign to the corrected one and is
// I_G times larger; j and v_G are the same in both.
TEST(PlaneImpulse, PrintedAngularUpdateHasOppositeSignAndNoInverseInertia) {
  const Vec2 n(0, 1);
  RigidBody c = fallingBox(), pr = fallingBox();
  const Vec2 p = lowerLeftCorner(c), pg = c.position - p;
  const double inertia = 2.0 * 5.0 / 12.0;
  const double jc = applyPlaneImpulse(c, p, n, 0.5, FormulaVariant::Corrected);
  const double jp = applyPlaneImpulse(pr, p, n, 0.5, FormulaVariant::Printed);
  EXPECT_NEAR(jp, jc, kRoundoff);
  EXPECT_LE((pr.velocity - c.velocity).norm(), kRoundoff);
  const double printed = 1.0 + (pg.x() * jp * n.y() - pg.y() * jp * n.x());  // ω0 + PG × jN, by hand
  EXPECT_NEAR(pr.angularVelocity, printed, kRoundoff);
  const double dc = c.angularVelocity - 1.0, dp = pr.angularVelocity - 1.0;
  EXPECT_LT(dc * dp, 0.0);
  EXPECT_NEAR(dp, -inertia * dc, kRoundoff);
}

class RigidVariant : public ::testing::TestWithParam<FormulaVariant> {};

// Oracle: the approach test of F23/F27 (both variants): a point moving out of the contact gets no impulse.
TEST_P(RigidVariant, NoImpulseWhenSeparating) {
  RigidBody b = fallingBox();
  b.velocity = Vec2(0.5, 4.0);
  const Vec2 p = lowerLeftCorner(b);
  ASSERT_GT(pointVelocity(b, p).y(), 0.0);
  EXPECT_EQ(applyPlaneImpulse(b, p, Vec2(0, 1), 0.8, GetParam()), 0.0);
  EXPECT_EQ(b.velocity, Vec2(0.5, 4.0));
  EXPECT_EQ(b.angularVelocity, 1.0);

  RigidBody b1 = body(Vec2(0, 1), Vec2(0, 1), 0, 0.2, 1, 1), b2 = body(Vec2(0, -1), Vec2(0, -1), 0, -0.3, 2, 1);
  EXPECT_EQ(applyPairImpulse(b1, b2, Vec2(0.1, 0), Vec2(0, 1), 0.8, GetParam()), 0.0);
  EXPECT_EQ(b1.velocity, Vec2(0, 1));
  EXPECT_EQ(b2.angularVelocity, -0.3);
}

// Oracle: symmetry: swapping the bodies and flipping n gives the same j and the same velocities.
TEST_P(RigidVariant, SwappingBodiesGivesSameResult) {
  const Vec2 p(0.1, 0.05), n(0.6, 0.8);
  RigidBody a = body(Vec2(0.3, 1.2), Vec2(-1, -2), 0.1, 0.5, 2.0, 0.4);
  RigidBody b = body(Vec2(-0.4, -0.9), Vec2(0.5, 1), -0.2, -1.5, 3.5, 1.1);
  RigidBody a2 = a, b2 = b;
  const double j = applyPairImpulse(a, b, p, n, 0.7, GetParam());
  const double jSwapped = applyPairImpulse(b2, a2, p, Vec2(-n), 0.7, GetParam());
  EXPECT_GT(j, 0.0);
  EXPECT_NEAR(jSwapped, j, kRoundoff);
  EXPECT_LE((a.velocity - a2.velocity).norm(), kRoundoff);
  EXPECT_LE((b.velocity - b2.velocity).norm(), kRoundoff);
  EXPECT_NEAR(a.angularVelocity, a2.angularVelocity, kRoundoff);
  EXPECT_NEAR(b.angularVelocity, b2.angularVelocity, kRoundoff);
}

INSTANTIATE_TEST_SUITE_P(BothForms, RigidVariant,
                         ::testing::Values(FormulaVariant::Corrected, FormulaVariant::Printed));

/// Angular momentum about p: I ω + m (G − p) × v_G.
double angularMomentum(const RigidBody& b, const Vec2& p) {
  const Vec2 r = b.position - p;
  return b.angularVelocity / b.invInertia + (r.x() * b.velocity.y() - r.y() * b.velocity.x()) / b.invMass;
}
Vec2 momentum(const RigidBody& a, const RigidBody& b) { return a.velocity / a.invMass + b.velocity / b.invMass; }
double energy(const RigidBody& b) {
  return 0.5 * (b.velocity.squaredNorm() / b.invMass + b.angularVelocity * b.angularVelocity / b.invInertia);
}

// Oracle: conservation laws for an oblique, off-centre hit: momentum of the pair, angular momentum of each
// body about P (the impulse passes through P), and the definition of ε at P.
TEST(PairImpulse2D, ConservesMomentumAndAngularMomentumAboutContact) {
  const Vec2 p(0.1, 0.05), n(0.6, 0.8);
  const double e = 0.4;
  RigidBody a = body(Vec2(0.3, 1.2), Vec2(-1, -2), 0.1, 0.5, 2.0, 0.4);
  RigidBody b = body(Vec2(-0.4, -0.9), Vec2(0.5, 1), -0.2, -1.5, 3.5, 1.1);
  const Vec2 p0 = momentum(a, b);
  const double la = angularMomentum(a, p), lb = angularMomentum(b, p);
  const double vn = (pointVelocity(a, p) - pointVelocity(b, p)).dot(n);
  ASSERT_LT(vn, 0.0);
  EXPECT_GT(applyPairImpulse(a, b, p, n, e, FormulaVariant::Corrected), 0.0);
  EXPECT_LE((momentum(a, b) - p0).norm(), kRoundoff);
  EXPECT_NEAR(angularMomentum(a, p), la, kRoundoff);
  EXPECT_NEAR(angularMomentum(b, p), lb, kRoundoff);
  EXPECT_NEAR((pointVelocity(a, p) - pointVelocity(b, p)).dot(n), -e * vn, kRoundoff);
}

// Oracle: the same law pins the printed defect: PG × jN turns the wrong way, so L about P changes.
TEST(PairImpulse2D, PrintedFormBreaksAngularMomentumAboutContact) {
  const Vec2 p(0.1, 0.05), n(0.6, 0.8);
  RigidBody a = body(Vec2(0.3, 1.2), Vec2(-1, -2), 0.1, 0.5, 2.0, 0.4);
  RigidBody b = body(Vec2(-0.4, -0.9), Vec2(0.5, 1), -0.2, -1.5, 3.5, 1.1);
  const double la = angularMomentum(a, p);
  applyPairImpulse(a, b, p, n, 0.4, FormulaVariant::Printed);
  EXPECT_GT(std::abs(angularMomentum(a, p) - la), 0.1);
}

// Oracle: 1D elastic closed form on the line of centres (no lever arm, so no rotation), and energy at ε = 1.
TEST(PairImpulse2D, ElasticOnLineOfCentresConservesEnergy) {
  const double m1 = 1.5, m2 = 4.0, u1 = -2.0, u2 = 1.0;
  RigidBody a = body(Vec2(0, 1), Vec2(0.3, u1), 0, 0, m1, 0.7), b = body(Vec2(0, -1), Vec2(-0.2, u2), 0, 0, m2, 2.0);
  const double e0 = energy(a) + energy(b);
  applyPairImpulse(a, b, Vec2(0, 0.1), Vec2(0, 1), 1.0, FormulaVariant::Corrected);
  EXPECT_NEAR(a.velocity.y(), ((m1 - m2) * u1 + 2 * m2 * u2) / (m1 + m2), kRoundoff);
  EXPECT_NEAR(b.velocity.y(), ((m2 - m1) * u2 + 2 * m1 * u1) / (m1 + m2), kRoundoff);
  EXPECT_EQ(a.velocity.x(), 0.3);
  EXPECT_EQ(a.angularVelocity, 0.0);
  EXPECT_EQ(b.angularVelocity, 0.0);
  EXPECT_NEAR(energy(a) + energy(b), e0, kRoundoff);
}

// Oracle: energy at ε = 1 also with lever arms (a frictionless impulse with the right effective mass).
TEST(PairImpulse2D, ElasticOffCentreConservesEnergy) {
  const Vec2 p(0.1, 0.05), n(0.6, 0.8);
  RigidBody a = body(Vec2(0.3, 1.2), Vec2(-1, -2), 0.1, 0.5, 2.0, 0.4);
  RigidBody b = body(Vec2(-0.4, -0.9), Vec2(0.5, 1), -0.2, -1.5, 3.5, 1.1);
  const double e0 = energy(a) + energy(b);
  applyPairImpulse(a, b, p, n, 1.0, FormulaVariant::Corrected);
  EXPECT_NEAR(energy(a) + energy(b), e0, kRoundoff * 10);
}

// Oracle: F28 by hand with m1 = 1 kg, m2 = 3 kg, D = 0.2 m: corrected moves body 1 by 0.15 and body 2 by 0.05;
// printed the other way round. Both move the pair apart by exactly D.
TEST(RigidPairCorrection, CorrectedMovesLighterBodyPrintedHeavier) {
  const Vec2 n(0.6, 0.8);
  for (FormulaVariant f : {FormulaVariant::Corrected, FormulaVariant::Printed}) {
    RigidBody a = body(Vec2(1, 2), Vec2::Zero(), 0, 0, 1.0, 1), b = body(Vec2(-1, 0), Vec2::Zero(), 0, 0, 3.0, 1);
    correctPairPositions(a, b, 0.2, n, f);
    const double s1 = f == FormulaVariant::Corrected ? 0.15 : 0.05, s2 = 0.2 - s1;
    EXPECT_LE((a.position - (Vec2(1, 2) + s1 * n)).norm(), kRoundoff);
    EXPECT_LE((b.position - (Vec2(-1, 0) - s2 * n)).norm(), kRoundoff);
    EXPECT_NEAR((a.position - b.position).dot(n) - (Vec2(2, 2)).dot(n), 0.2, kRoundoff);
  }
}

// Oracle: the plane limit of F28: the body takes the whole depth along n.
TEST(RigidPairCorrection, PlaneCorrectionMovesBodyByDepth) {
  RigidBody b = fallingBox();
  correctPlanePosition(b, 0.07, Vec2(0.6, 0.8));
  EXPECT_LE((b.position - Vec2(0.042, 1.056)).norm(), kRoundoff);
}

}  // namespace
}  // namespace pba::rigid2d
