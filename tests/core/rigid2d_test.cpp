// SPDX-License-Identifier: MIT
// Polygon geometry and inertia (F19), point velocity (F17), moment (F18) and the rotation integrators (F20–F21).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/rigid2d/polygon.h"
#include "core/rigid2d/rigid_body.h"

namespace pba::rigid2d {
namespace {
constexpr double kRoundoff = 1e-12;     // m, m², m/s, N m or rad: a few double operations on O(1) values
constexpr double kRelRoundoff = 1e-12;  // relative: the same, for inertias of any size
constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> box(const Vec2& c, double l, double h) {
  return {c + Vec2(-l / 2, -h / 2), c + Vec2(l / 2, -h / 2), c + Vec2(l / 2, h / 2), c + Vec2(-l / 2, h / 2)};
}

// Oracle: hand values: a 2 × 3 box has area 6; the same outline clockwise has −6; a right triangle 0.5·3·4.
TEST(PolygonArea, SignFollowsOrientation) {
  std::vector<Vec2> v = box(Vec2(5, -7), 2, 3);
  EXPECT_NEAR(polygonArea(v), 6.0, kRoundoff);
  std::reverse(v.begin(), v.end());
  EXPECT_NEAR(polygonArea(v), -6.0, kRoundoff);
  EXPECT_NEAR(polygonArea({Vec2(1, 1), Vec2(4, 1), Vec2(1, 5)}), 6.0, kRoundoff);
}

// Oracle: a different route: the quad split by hand into two triangles, each weighing its area at
// (v0 + v1 + v2)/3. A vertex mean (1.75, 1.25) would be wrong.
TEST(PolygonCentroid, OffCentreQuadMatchesTriangleSplit) {
  const Vec2 shift(10.0, -5.0);
  const std::vector<Vec2> v = {shift + Vec2(0, 0), shift + Vec2(4, 0), shift + Vec2(3, 2), shift + Vec2(0, 3)};
  const double a1 = 4.0, a2 = 4.5;  // (0,0),(4,0),(3,2) and (0,0),(3,2),(0,3)
  const Vec2 c1(7.0 / 3.0, 2.0 / 3.0), c2(1.0, 5.0 / 3.0);
  const Vec2 expected = shift + (a1 * c1 + a2 * c2) / (a1 + a2);
  EXPECT_LE((polygonCentroid(v) - expected).norm(), kRoundoff * 10);
  const std::vector<Vec2> clockwise(v.rbegin(), v.rend());
  EXPECT_LE((polygonCentroid(clockwise) - expected).norm(), kRoundoff * 10);
}

// Oracle: F19 closed form for a rectangle, computed by hand: 3 (2² + 1²)/12 = 1.25.
TEST(PolygonInertia, BoxClosedFormByHand) { EXPECT_NEAR(boxInertia(3.0, 2.0, 1.0), 1.25, kRoundoff); }

// Oracle: F19 rectangle closed form against the triangle-fan integral, for an off-origin box.
TEST(PolygonInertia, BoxOutlineMatchesBoxInertia) {
  const double m = 2.5, l = 3.0, h = 0.4;
  const double expected = boxInertia(m, l, h);
  EXPECT_NEAR(polygonInertia(box(Vec2(3, 4), l, h), m), expected, kRelRoundoff * expected);
}

// Oracle: regular hexagon of side s = six equilateral triangles of side s; each has I = m_t s²/12 about its
// centroid, which is s/√3 from the centre, so by parallel axes I = m (1/12 + 1/3) s² = m (5/12) s².
TEST(PolygonInertia, RegularHexagonClosedForm) {
  const double m = 1.7, s = 0.8, phase = 0.3;
  std::vector<Vec2> v;
  for (int k = 0; k < 6; ++k) {
    const double t = phase + k * kPi / 3;
    v.push_back(Vec2(-2, 1) + s * Vec2(std::cos(t), std::sin(t)));
  }
  const double expected = m * 5.0 / 12.0 * s * s;
  EXPECT_NEAR(polygonInertia(v, m), expected, kRelRoundoff * expected);
  EXPECT_LE((polygonCentroid(v) - Vec2(-2, 1)).norm(), kRoundoff);
}

// Oracle: the definition: convex CCW outlines pass; each defect is rejected and named.
TEST(PolygonValidation, AcceptsConvexCounterClockwise) {
  std::string why;
  EXPECT_TRUE(isConvexCounterClockwise(box(Vec2(1, 2), 1, 1), 1e-9, &why)) << why;
  EXPECT_TRUE(isConvexCounterClockwise({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, 1e-9, nullptr));
}

TEST(PolygonValidation, RejectsEachDefect) {
  std::string why;
  std::vector<Vec2> cw = box(Vec2::Zero(), 1, 1);
  std::reverse(cw.begin(), cw.end());
  EXPECT_FALSE(isConvexCounterClockwise(cw, 1e-9, &why));
  EXPECT_NE(why.find("clockwise"), std::string::npos) << why;

  why.clear();  // a chevron: vertex 2 turns right
  EXPECT_FALSE(isConvexCounterClockwise({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0.5), Vec2(2, 2), Vec2(0, 2)}, 1e-9, &why));
  EXPECT_NE(why.find("vertex 2"), std::string::npos) << why;

  why.clear();  // a repeated vertex: a zero-length edge, even with minEdge = 0
  const std::vector<Vec2> dup = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  EXPECT_FALSE(isConvexCounterClockwise(dup, 1e-9, &why));
  EXPECT_NE(why.find("edge 1"), std::string::npos) << why;
  EXPECT_FALSE(isConvexCounterClockwise(dup, 0.0, nullptr));

  why.clear();  // an edge of 1 mm under a 1 cm minimum
  EXPECT_FALSE(isConvexCounterClockwise({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0.999, 1)}, 0.01, &why));
  EXPECT_NE(why.find("edge 2"), std::string::npos) << why;

  why.clear();
  EXPECT_FALSE(isConvexCounterClockwise({Vec2(0, 0), Vec2(1, 0)}, 1e-9, &why));
  EXPECT_NE(why.find("fewer than 3"), std::string::npos) << why;

  why.clear();  // a pentagram turns left at every vertex but winds twice
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) star.push_back(Vec2(std::cos(k * 4 * kPi / 5), std::sin(k * 4 * kPi / 5)));
  EXPECT_FALSE(isConvexCounterClockwise(star, 1e-9, &why));
  EXPECT_NE(why.find("winds"), std::string::npos) << why;
}

// Oracle: rotation by hand: a quarter turn takes (1, 0) to (0, 1).
TEST(RigidBody, WorldPointRotatesThenTranslates) {
  RigidBody b;
  b.position = Vec2(1, 2);
  b.angle = kPi / 2;
  EXPECT_LE((worldPoint(b, Vec2(1, 0)) - Vec2(1, 3)).norm(), kRoundoff);
  std::vector<Vec2> out(7);
  worldVertices(b, {Vec2(1, 0), Vec2(0, 2)}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_LE((out[1] - Vec2(-1, 2)).norm(), kRoundoff);
}

// Oracle: F17 by hand: v_P = v_G + ω × GP = (1, 2) + 3·(−0.4, 0.2) = (−0.2, 2.6).
TEST(RigidBody, PointVelocityByHand) {
  RigidBody b;
  b.position = Vec2(0.5, -1);
  b.velocity = Vec2(1, 2);
  b.angularVelocity = 3.0;
  EXPECT_LE((pointVelocity(b, Vec2(0.7, -0.6)) - Vec2(-0.2, 2.6)).norm(), kRoundoff);
}

// Oracle: F18 by hand: a force +y at +x turns counter-clockwise (+); the moment depends on the lever about P.
TEST(RigidBody, MomentSignAndLever) {
  EXPECT_NEAR(moment(Vec2(0, 2), Vec2(3, 0), Vec2::Zero()), 6.0, kRoundoff);
  EXPECT_NEAR(moment(Vec2(0, 2), Vec2(3, 1), Vec2(1, 5)), 4.0, kRoundoff);
  EXPECT_NEAR(moment(Vec2(1, 0), Vec2(0, 1), Vec2::Zero()), -1.0, kRoundoff);
  // F × AP written out: F = (2, 1), A = (1, 1), P = (0, 3), AP = (−1, 2): 2·2 − 1·(−1) = 5.
  EXPECT_NEAR(moment(Vec2(2, 1), Vec2(1, 1), Vec2(0, 3)), 5.0, kRoundoff);
}

RigidBody spinning() {
  RigidBody b;
  b.position = Vec2(1, -2);
  b.velocity = Vec2(0.5, 1);
  b.angle = 0.3;
  b.angularVelocity = -0.7;
  b.invMass = 0.5;
  b.invInertia = 0.25;
  return b;
}

// Oracle: F21 summed over n steps under a constant torque: ω_n = ω0 + α n dt,
// θ_n = θ0 + ω0 n dt + α dt² n(n−1)/2 (and the same sum for x under a constant force).
TEST(RigidBodyExplicitEuler, ConstantTorqueMatchesDiscreteSum) {
  const double dt = 0.01, torque = 2.0, alpha = torque * 0.25, k = 150;
  const Vec2 force(1.0, -3.0), a = force * 0.5;
  RigidBody b = spinning();
  for (int i = 0; i < int(k); ++i) stepExplicitEuler(b, force, torque, dt);
  EXPECT_NEAR(b.angularVelocity, -0.7 + alpha * k * dt, kRoundoff);
  EXPECT_NEAR(b.angle, 0.3 - 0.7 * k * dt + alpha * dt * dt * k * (k - 1) / 2, kRoundoff);
  const Vec2 x = Vec2(1, -2) + Vec2(0.5, 1) * (k * dt) + a * (dt * dt * k * (k - 1) / 2);
  EXPECT_LE((b.position - x).norm(), kRoundoff);
}

// Oracle: the semi-implicit sum: θ_n = θ0 + ω0 n dt + α dt² n(n+1)/2 (docs/formulas.md, F4 note).
TEST(RigidBodySymplecticEuler, ConstantTorqueMatchesDiscreteSum) {
  const double dt = 0.01, torque = 2.0, alpha = torque * 0.25, k = 150;
  const Vec2 force(1.0, -3.0), a = force * 0.5;
  RigidBody b = spinning();
  for (int i = 0; i < int(k); ++i) stepSymplecticEuler(b, force, torque, dt);
  EXPECT_NEAR(b.angularVelocity, -0.7 + alpha * k * dt, kRoundoff);
  EXPECT_NEAR(b.angle, 0.3 - 0.7 * k * dt + alpha * dt * dt * k * (k + 1) / 2, kRoundoff);
  const Vec2 x = Vec2(1, -2) + Vec2(0.5, 1) * (k * dt) + a * (dt * dt * k * (k + 1) / 2);
  EXPECT_LE((b.position - x).norm(), kRoundoff);
}

}  // namespace
}  // namespace pba::rigid2d
