// SPDX-License-Identifier: MIT
// The harness for 2D rigid bodies: the event-exact oracle against hand values of F2, F20 and F23, and the rigid
// metrics (lowest vertex, rest tilt, angle deviation, centre-of-mass drift) on states built by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "crosscheck/metrics/metrics.h"
#include "crosscheck/metrics/metrics_scene.h"
#include "crosscheck/oracle/analytic_engine.h"
#include "crosscheck/oracle/analytic_rigid.h"

namespace pba::crosscheck {
namespace {
constexpr double kG = 9.81;

Body box(const std::string& name, double l, double h, double m, const Vec3& at, double angle = 0.0) {
  Body b;
  b.name = name;
  b.shape = Shape::Box;
  b.size = Vec2(l, h);
  b.mass = m;
  b.position = at;
  b.angle = angle;
  return b;
}

Scene scene2D(double dt, int steps) {
  Scene s;
  s.name = "t";
  s.dimension = 2;
  s.timeStep = dt;
  s.stepCount = steps;
  return s;
}

Plane ground() { return {"ground", Vec3::Zero(), Vec3::UnitY()}; }

// Oracle: F23 by hand for a unit box (I = 1/6) landing on its lowest corner at 30°, from the exact free fall.
TEST(RigidOracle, TiltedDropFirstImpactIsF23ByHand) {
  Scene s = scene2D(1e-3, 1000);
  s.gravity = Vec3(0, -kG, 0);
  const double a = M_PI / 6.0, e = 0.5;
  s.bodies = {box("box", 1, 1, 1, Vec3(0, 3, 0), a)};
  s.planes = {ground()};
  s.materials = {{"box", "ground", e, 0.0}};
  RigidEventSimulation sim;
  std::string why;
  ASSERT_TRUE(sim.build(s, 0.75, &why)) << why;
  // The lowest corner, (-0.5, -0.5) turned by 30°, is 0.5 cos a + 0.5 sin a below G.
  const Vec2 r(-0.5 * std::cos(a) + 0.5 * std::sin(a), -0.5 * std::sin(a) - 0.5 * std::cos(a));  // G to P
  const double drop = 3.0 + r.y(), vIn = std::sqrt(2.0 * kG * drop), tHit = vIn / kG;
  const double rxn = r.x();  // r × (0, 1)
  const double j = (1.0 + e) * vIn / (1.0 + rxn * rxn * 6.0);
  const double t = tHit + 1e-6;  // just after the impact
  const BodyState after = sim.at(t)[0];
  EXPECT_NEAR(after.velocity.y(), -vIn + j - kG * 1e-6, 1e-9);
  EXPECT_NEAR(after.angularVelocity, 6.0 * rxn * j, 1e-9);
  EXPECT_NEAR(after.angularVelocity, -9.2471, 5e-4);  // docs/findings.md section 4, to its 4 decimals
  const BodyState before = sim.at(tHit - 1e-6)[0];
  EXPECT_EQ(before.angularVelocity, 0.0);
  EXPECT_NEAR(before.velocity.y(), -vIn + kG * 1e-6, 1e-9);
}

// Oracle: a couple of moment M about G gives theta = theta0 + omega0 t + M t² / (2 I) with G at rest.
TEST(RigidOracle, CoupleGivesQuadraticAngle) {
  Scene s = scene2D(0.01, 100);
  s.gravity = Vec3::Zero();
  Body b = box("wheel", 2, 1, 3, Vec3(1, 2, 0), 0.25);
  b.angularVelocity = 0.5;
  s.bodies = {b};
  s.pointForces = {{"wheel", Vec2(0, 4), Vec2(1, 0), ForceFrame::Body, 1e300},
                   {"wheel", Vec2(0, -4), Vec2(0, 0), ForceFrame::Body, 1e300}};
  const double I = 3.0 * (4.0 + 1.0) / 12.0;
  EXPECT_NEAR(RigidEventSimulation::angularAcceleration(s, 0), 4.0 / I, 1e-15);
  AnalyticEngine engine;
  std::string why;
  ASSERT_TRUE(engine.supports(s, &why)) << why;
  engine.load(s);
  for (int k = 0; k < 100; ++k) engine.step();
  const BodyState end = engine.state()[0];
  EXPECT_NEAR(end.angle, 0.25 + 0.5 * 1.0 + 0.5 * (4.0 / I) * 1.0, 1e-12);
  EXPECT_NEAR(end.angularVelocity, 0.5 + 4.0 / I, 1e-12);
  EXPECT_EQ(end.position, Vec3(1, 2, 0));
}

// Oracle: what the oracle cannot follow it refuses, with the reason (never a silent wrong reference).
TEST(RigidOracle, RefusesWhatHasNoEventExactSolution) {
  Scene s = scene2D(0.01, 1000);
  s.planes = {ground()};
  s.bodies = {box("a", 1, 1, 1, Vec3(0, 0.5, 0)), box("b", 1, 1, 1, Vec3(0, 1.5, 0))};
  std::string why;
  RigidEventSimulation sim;
  EXPECT_FALSE(sim.build(s, 10.0, &why));
  EXPECT_NE(why.find("start touching"), std::string::npos) << why;
  // A tilted box rocks to rest: an endless sequence of impacts.
  s.bodies = {box("a", 1, 1, 1, Vec3(0, 3, 0), 0.5)};
  s.defaultMaterial.restitution = 0.5;
  EXPECT_FALSE(sim.build(s, 10.0, &why));
  EXPECT_NE(why.find("to rest by rocking"), std::string::npos) << why;
  // A world-frame force at a point has a moment that changes as the body turns.
  s.pointForces = {{"a", Vec2(1, 0), Vec2(0.5, 0), ForceFrame::World, 1e300}};
  EXPECT_FALSE(RigidEventSimulation::fits(s, &why));
  EXPECT_NE(why.find("no closed form"), std::string::npos) << why;
}

// Oracle: a box lying flat drops like a point (offset h/2); a tilted one does not.
TEST(RigidOracle, FlatDropOffsetIsHalfTheHeight) {
  Scene s = scene2D(0.01, 100);
  s.planes = {ground()};
  s.bodies = {box("a", 2, 0.5, 1, Vec3(0, 3, 0))};
  EXPECT_DOUBLE_EQ(flatDropOffset(s, 0), 0.25);
  s.bodies[0].angle = M_PI / 2;  // standing on a short side: the offset is half the length
  EXPECT_NEAR(flatDropOffset(s, 0), 1.0, 1e-12);
  s.bodies[0].angle = 0.1;
  EXPECT_LT(flatDropOffset(s, 0), 0.0);
}

Trajectory oneState(const std::vector<BodyState>& first, const std::vector<BodyState>& last, double dt) {
  Trajectory tr;
  tr.dt = dt;
  tr.bodyCount = first.size();
  tr.states = first;
  tr.states.insert(tr.states.end(), last.begin(), last.end());
  return tr;
}

// Oracle: geometry by hand: a unit square turned 45° has its lowest corner √2/2 below G.
TEST(RigidMetrics, HeightIsThatOfTheLowestVertex) {
  Scene s = scene2D(0.01, 1);
  s.planes = {ground()};
  s.bodies = {box("a", 1, 1, 1, Vec3(0, 2, 0))};
  const HeightFrame f = HeightFrame::of(s, 0);
  BodyState st;
  st.position = Vec3(3, 2, 0);
  EXPECT_NEAR(f.height(st), 1.5, 1e-15);
  st.angle = M_PI / 4;
  EXPECT_NEAR(f.height(st), 2.0 - std::sqrt(0.5), 1e-15);
}

// Oracle: the tilt is the smallest angle between a side and the plane, whatever multiple of 90° the box turned.
TEST(RigidMetrics, RestTiltFoldsQuarterTurns) {
  Scene s = scene2D(0.01, 1);
  s.planes = {ground()};
  s.bodies = {box("a", 1, 1, 1, Vec3(0, 0.5, 0))};
  for (double turn : {0.0, M_PI / 2, -M_PI, 7 * M_PI / 2}) {
    BodyState st;
    st.angle = turn + 0.003;
    const Trajectory tr = oneState({BodyState{}}, {st}, 0.01);
    EXPECT_NEAR(restTilt(tr, s, 0)[0].value, 0.003, 1e-12) << turn;
  }
  BodyState st;
  st.angle = M_PI / 4;  // on a corner: 45° from either side
  EXPECT_NEAR(restTilt(oneState({BodyState{}}, {st}, 0.01), s, 0)[0].value, M_PI / 4, 1e-12);
}

// Oracle: equal and opposite moves weighted by mass leave the centre of mass; unequal ones are measured.
TEST(RigidMetrics, MassCenterDriftSeesOnlyUnbalancedMoves) {
  Scene s = scene2D(1.0, 1);
  s.gravity = Vec3::Zero();
  s.bodies = {box("a", 1, 1, 1, Vec3::Zero()), box("b", 1, 1, 3, Vec3(1, 0, 0))};
  BodyState a0, b0, a1, b1;
  b0.position = Vec3(1, 0, 0);
  a1.position = Vec3(-0.075, 0, 0);  // corrected F28 for D = 0.1: light moves 3/4 D, heavy 1/4 D
  b1.position = Vec3(1.025, 0, 0);
  EXPECT_NEAR(massCenterDrift(oneState({a0, b0}, {a1, b1}, 1.0), s)[0].value, 0.0, 1e-15);
  a1.position = Vec3(-0.025, 0, 0);  // printed F28: the weights swapped
  b1.position = Vec3(1.075, 0, 0);
  EXPECT_NEAR(massCenterDrift(oneState({a0, b0}, {a1, b1}, 1.0), s)[0].value, 0.05, 1e-15);
  // A uniform motion is not a drift.
  a0.velocity = b0.velocity = Vec3(2, 0, 0);
  a1.position = Vec3(2, 0, 0), b1.position = Vec3(3, 0, 0);
  EXPECT_NEAR(massCenterDrift(oneState({a0, b0}, {a1, b1}, 1.0), s)[0].value, 0.0, 1e-15);
}

// Oracle: the deviation is taken sample by sample after removing the expected offset.
TEST(RigidMetrics, AngleDeviationRemovesTheExpectedOffset) {
  Trajectory a, b;
  a.dt = b.dt = 0.1;
  a.bodyCount = b.bodyCount = 1;
  for (int k = 0; k <= 10; ++k) {
    BodyState x, y;
    x.angle = 0.1 * k + 0.01 * k;
    y.angle = 0.1 * k;
    a.states.push_back(x);
    b.states.push_back(y);
  }
  std::vector<double> offset;
  for (int k = 0; k <= 10; ++k) offset.push_back(0.01 * k);
  EXPECT_NEAR(angleDeviation(a, b, 0, offset)[0].value, 0.0, 1e-15);
  EXPECT_NEAR(angleDeviation(a, b, 0, {})[0].value, 0.1, 1e-15);
}

}  // namespace
}  // namespace pba::crosscheck
