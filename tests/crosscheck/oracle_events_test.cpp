// SPDX-License-Identifier: MIT
// Issue 14, item 1: the analytic oracle at a resting start and at simultaneous events (several bodies, or one body and
// several planes, at one instant), and the invariants every reference run is checked against.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "crosscheck/checks/checks.h"
#include "crosscheck/oracle/analytic_engine.h"
#include "crosscheck/run/reference_invariants.h"
#include "crosscheck/run/runner.h"

namespace pba::crosscheck {
namespace {
constexpr double kG = 9.81;

Body ball(const std::string& name, const Vec3& at, double radius = 0.5, const Vec3& velocity = Vec3::Zero()) {
  Body b;
  b.name = name;
  b.shape = Shape::Sphere;
  b.radius = radius;
  b.position = at;
  b.velocity = velocity;
  return b;
}

Plane plane(const std::string& name, const Vec3& point, const Vec3& normal) {
  Plane p;
  p.name = name;
  p.point = point;
  p.normal = normal;
  return p;
}

Scene ground(std::vector<Body> bodies, double restitution, double duration = 2.0) {
  Scene s;
  s.name = "t";
  s.timeStep = 1e-3;
  s.stepCount = static_cast<int>(std::lround(duration / s.timeStep));
  s.bodies = std::move(bodies);
  s.planes = {plane("ground", Vec3::Zero(), Vec3::UnitY())};
  s.defaultMaterial.restitution = restitution;
  return s;
}

// Runs the oracle to the end of the scene: every state is kept by the runner.
Trajectory oracleRun(const Scene& s) { return runProfile(s, "analytic"); }

// Oracle: y = r, v = 0 for all t (the contact balances the weight from t = 0). Before: the ball fell freely, y = -19 m
// at t = 2 s, status ok.
TEST(Analytic, BallAtRestOnThePlaneStaysThere) {
  const Trajectory tr = oracleRun(ground({ball("ball", Vec3(0, 0.5, 0))}, 0.5));
  ASSERT_TRUE(tr.ok()) << tr.message;
  for (std::size_t k = 0; k < tr.sampleCount(); ++k) {
    ASSERT_EQ(tr.at(k, 0).position, Vec3(0, 0.5, 0)) << "step " << k;
    ASSERT_EQ(tr.at(k, 0).velocity, Vec3::Zero()) << "step " << k;
  }
  const BounceSequence b = BounceSequence::build(0.0, 0.0, -kG, 0.5, 2.0);
  EXPECT_EQ(b.restTime, 0.0);
  for (double e : {0.0, 1.0}) EXPECT_EQ(BounceSequence::build(0.0, 0.0, -kG, e, 2.0).restTime, 0.0) << e;
}

// Oracle: a ball on the plane moving into it at t = 0 bounces at once with e of its speed.
TEST(Analytic, BallMovingIntoThePlaneAtStartBouncesAtOnce) {
  const BounceSequence b = BounceSequence::build(0.0, -2.0, -kG, 0.5, 2.0);
  ASSERT_FALSE(b.impactTimes.empty());
  EXPECT_EQ(b.impactTimes[0], 0.0);
  EXPECT_EQ(b.outSpeeds[0], 1.0);
}

// Oracle: three balls whose bottoms are at 10 m hit the ground at one instant t0 = sqrt(2 h0 / g), and each follows
// one ball's closed form: the apex e^2 h0 at t0 (1 + e), the second impact at t0 (1 + 2 e). Before: only the first
// contact of the instant was resolved, and the balls fell through after it.
TEST(Analytic, SimultaneousImpactsAllBounce) {
  const double h0 = 10.0, e = 0.8, t0 = std::sqrt(2.0 * h0 / kG);
  const Scene s = ground(
      {ball("a", Vec3(-3, 10.25, 0), 0.25), ball("b", Vec3(0, 10.5, 0), 0.5), ball("c", Vec3(3, 11, 0), 1.0)}, e, 4.0);
  AnalyticEngine oracle;
  oracle.load(s);
  EventSimulation sim;
  sim.build(s, s.duration());
  for (double t : {t0 * (1.0 + e), t0 * (1.0 + 2.0 * e) + 0.1}) {
    const std::vector<BodyState> now = sim.at(t);
    double height = 0.0, speed = 0.0;
    BounceSequence::build(h0, 0.0, -kG, e, 10.0).at(t, &height, &speed);
    for (std::size_t i = 0; i < now.size(); ++i) {
      EXPECT_NEAR(now[i].position.y() - s.bodies[i].radius, height, 1e-9) << s.bodies[i].name << " at t = " << t;
      EXPECT_NEAR(now[i].velocity.y(), speed, 1e-9) << s.bodies[i].name << " at t = " << t;
    }
  }
  EXPECT_NEAR(sim.at(t0 * (1.0 + e))[0].position.y() - 0.25, e * e * h0, 1e-9);
  const Trajectory tr = oracleRun(s);
  EXPECT_TRUE(tr.ok()) << tr.message;
}

// Oracle: a ball that reaches a floor and a wall at the same instant (a corner) leaves with both normal components
// reversed and scaled by e: (−e vx, e g t0).
TEST(Analytic, CornerImpactReflectsOffBothPlanes) {
  const double h0 = 10.0, e = 0.5, t0 = std::sqrt(2.0 * h0 / kG), vx = 2.0;
  Scene s = ground({ball("ball", Vec3(0, 10.5, 0), 0.5, Vec3(vx, 0, 0))}, e, 2.0);
  s.planes.push_back(plane("wall", Vec3(0.5 + vx * t0, 0, 0), -Vec3::UnitX()));
  AnalyticEngine oracle;
  std::string why;
  ASSERT_TRUE(oracle.supports(s, &why)) << why;
  const Trajectory tr = oracleRun(s);
  ASSERT_TRUE(tr.ok()) << tr.message;
  const std::size_t after = static_cast<std::size_t>(std::ceil((t0 + 0.01) / s.timeStep));
  const double tau = tr.time(after) - t0;
  EXPECT_NEAR(tr.at(after, 0).velocity.x(), -e * vx, 1e-9);
  EXPECT_NEAR(tr.at(after, 0).velocity.y(), e * kG * t0 - kG * tau, 1e-9);
  EXPECT_GT(tr.at(after, 0).position.y(), 0.5);
}

// Oracle: among several bodies (the events), a ball resting on the ground at t = 0, or left on it by e = 0, cannot be
// followed: the run is refused with the reason, never a fall through the floor.
TEST(EventOracle, RestingContactIsRefusedWithTheReason) {
  for (double e : {0.5, 0.0}) {
    const double y = e > 0.0 ? 0.5 : 3.0;
    const Trajectory tr = oracleRun(ground({ball("low", Vec3(0, y, 0)), ball("other", Vec3(5, 3, 0))}, e));
    EXPECT_EQ(tr.status, RunStatus::Error) << e;
    EXPECT_NE(tr.message.find("rests on 'ground'"), std::string::npos) << tr.message;
  }
}

// Oracle: a trajectory below the ground, one that gains energy, one whose momentum drifts: each invariant names
// what broke and where; a correct one breaks none.
TEST(OracleInvariants, EachBrokenInvariantIsNamed) {
  Scene s = ground({ball("ball", Vec3(0, 0.5, 0))}, 0.5, 0.002);
  Trajectory tr;
  tr.profile = "analytic";
  tr.dt = s.timeStep;
  tr.bodyCount = 1;
  tr.states = {{Vec3(0, 0.5, 0), Vec3::Zero(), 0, 0},
               {Vec3(0, 0.5, 0), Vec3::Zero(), 0, 0},
               {Vec3(0, 0.5, 0), Vec3::Zero(), 0, 0}};
  EXPECT_EQ(brokenInvariant(s, tr), "");
  tr.states[2].position.y() = 0.5 - 1e-9;
  EXPECT_NE(brokenInvariant(s, tr).find("below plane 'ground' at step 2"), std::string::npos) << brokenInvariant(s, tr);
  tr.states[2] = {Vec3(0, 0.5, 0), Vec3(1e-6, 0, 0), 0, 0};
  EXPECT_NE(brokenInvariant(s, tr).find("energy"), std::string::npos) << brokenInvariant(s, tr);
  s.planes.clear();              // free fall: P = P0 + M g t
  const double dt = s.timeStep;  // step 2 keeps step 1's velocity (no g dt added) and loses energy: only P is off
  tr.states = {{Vec3(0, 0.5, 0), Vec3::Zero(), 0, 0},
               {Vec3(0, 0.5 - 0.5 * kG * dt * dt, 0), Vec3(0, -kG * dt, 0), 0, 0},
               {Vec3(0, 0.5 - 2.0 * kG * dt * dt, 0), Vec3(0, -kG * dt, 0), 0, 0}};
  EXPECT_EQ(brokenInvariant(s, tr).find("energy"), std::string::npos) << brokenInvariant(s, tr);
  EXPECT_NE(brokenInvariant(s, tr).find("momentum"), std::string::npos) << brokenInvariant(s, tr);
}

// Oracle: a check of core against an oracle run that sinks through the floor is an error row that says which
// invariant broke where (before: compared, and core "failed" or passed against a wrong answer).
TEST(OracleInvariants, ABrokenReferenceMakesAnErrorRow) {
  SceneFile f;
  f.scene = ground({ball("ball", Vec3(0, 0.5, 0))}, 0.5, 0.1);
  CheckSpec c;
  c.metric = "trajectory";
  c.body = "ball";
  c.profiles = {"core"};
  c.reference = "analytic";
  c.tolerance = "1";
  c.why = "test";
  f.checks = {c};
  Trajectory sinking = runProfile(f.scene, "analytic");
  ASSERT_TRUE(sinking.ok()) << sinking.message;
  for (std::size_t k = 0; k < sinking.sampleCount(); ++k)  // the old oracle's free fall from rest on the plane
    sinking.states[k].position.y() = 0.5 - 0.5 * kG * sinking.time(k) * sinking.time(k);
  RunCache runs(f.scene);
  runs.inject("analytic", sinking);
  const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core"});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].verdict, Verdict::Error);
  EXPECT_NE(rows[0].note.find("the reference broke an invariant: body 'ball' is"), std::string::npos) << rows[0].note;
  EXPECT_NE(rows[0].note.find("below plane 'ground' at step 1"), std::string::npos) << rows[0].note;
}
}  // namespace
}  // namespace pba::crosscheck
