// SPDX-License-Identifier: MIT
// Metrics on synthetic trajectories whose answers are known by construction, and checks that must fail.
#include <gtest/gtest.h>

#include <cmath>

#include "crosscheck/checks/checks.h"
#include "crosscheck/metrics/metrics.h"
#include "crosscheck/run/runner.h"

namespace pba::crosscheck {
namespace {
constexpr double kG = 9.81;

// A 1-body trajectory sampled every dt from y(t), v(t).
template <class Y, class V>
Trajectory synthetic(double dt, int steps, Y y, V v) {
  Trajectory tr;
  tr.dt = dt;
  tr.bodyCount = 1;
  for (int i = 0; i <= steps; ++i) {
    BodyState s;
    s.position = Vec3(0.0, y(i * dt), 0.0);
    s.velocity = Vec3(0.0, v(i * dt), 0.0);
    tr.states.push_back(s);
  }
  return tr;
}

// An exact bounce with period T = 2 u / g from the ground at s = 0: |sin|-like parabolas.
double bounceY(double t, double u) {
  const double T = 2.0 * u / kG, tau = std::fmod(t, T);
  return u * tau - 0.5 * kG * tau * tau;
}
double bounceV(double t, double u) {
  const double T = 2.0 * u / kG, tau = std::fmod(t, T);
  return u - kG * tau;
}

HeightFrame ground() { return HeightFrame{}; }  // point 0, up +y, radius 0

// Oracle: the apex of a parabola u²/(2g) is recovered exactly by the three-point refinement (quadratic data).
TEST(Metrics, ApexOfSampledParabolaIsExact) {
  const double u = 7.0, dt = 0.001;
  const Trajectory tr = synthetic(
      dt, 4000, [&](double t) { return bounceY(t + 0.0003, u); }, [&](double t) { return bounceV(t + 0.0003, u); });
  const std::vector<Item> apexes = apexHeights(tr, ground(), 0);
  ASSERT_GE(apexes.size(), 2u);
  EXPECT_NEAR(apexes[0].value, u * u / (2.0 * kG), 1e-9);  // 1e-9 m: rounding of the fit
  EXPECT_NEAR(apexes[1].value, u * u / (2.0 * kG), 1e-9);
  EXPECT_EQ(apexes[0].label, "apex_1");
}

// Oracle: impacts of the synthetic bounce come every 2u/g, found on the first sample after the reversal.
TEST(Metrics, ImpactTimesOnTheGrid) {
  const double u = 4.905, dt = 0.001;  // period 1.0 s
  const Trajectory tr = synthetic(
      dt, 3500, [&](double t) { return bounceY(t, u); }, [&](double t) { return bounceV(t, u); });
  const std::vector<Item> impacts = impactTimes(tr, ground(), 0);
  ASSERT_EQ(impacts.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(impacts[k].value, static_cast<double>(k + 1), dt + 1e-12);
  EXPECT_NEAR(impacts[0].vars.at("v_impact"), u, kG * dt + 1e-12);
}

// Oracle: a body that stops moving at t = 2 s rests at 2 s; a body that never slows has no rest time (NaN).
TEST(Metrics, TimeToRestAndNeverResting) {
  const Trajectory stops = synthetic(
      0.01, 400, [](double t) { return t < 2.0 ? 2.0 - t : 0.0; }, [](double t) { return t < 2.0 ? -1.0 : 0.0; });
  EXPECT_NEAR(timeToRest(stops, 0, 1e-3)[0].value, 2.0, 0.01 + 1e-12);
  const Trajectory moving = synthetic(
      0.01, 100, [](double t) { return t; }, [](double) { return 1.0; });
  EXPECT_TRUE(std::isnan(timeToRest(moving, 0, 1e-3)[0].value));
  EXPECT_DOUBLE_EQ(restHeight(stops, ground(), 0)[0].value, 0.0);
}

// Oracle: deviation of y + c from y is c everywhere; removing an offset of c leaves 0.
TEST(Metrics, TrajectoryDeviationAndOffset) {
  const Trajectory a = synthetic(
      0.01, 100, [](double t) { return t * t; }, [](double t) { return 2 * t; });
  const Trajectory b = synthetic(
      0.01, 100, [](double t) { return t * t - 0.25; }, [](double t) { return 2 * t; });
  const std::vector<Item> d = trajectoryDeviation(a, b, 0, Vec3(0, -1, 0), {});
  EXPECT_NEAR(d[0].value, 0.25, 1e-12);
  EXPECT_NEAR(d[1].value, 0.25, 1e-12);
  const std::vector<double> offset(101, -0.25);  // a is 0.25 m higher: −0.25 m along ĝ = −y
  EXPECT_NEAR(trajectoryDeviation(a, b, 0, Vec3(0, -1, 0), offset)[0].value, 0.0, 1e-12);
}

// Oracle: E = ½ m v² + m g y is constant on an exact parabola; a 1 m jump up costs m g.
TEST(Metrics, EnergyDriftZeroOnExactMotion) {
  Scene s;
  Body b;
  b.mass = 2.0;
  s.bodies = {b};
  const Trajectory tr = synthetic(
      0.01, 100, [](double t) { return 3 * t - 0.5 * kG * t * t; }, [](double t) { return 3 - kG * t; });
  EXPECT_NEAR(energyDrift(tr, s, 0)[0].value, 0.0, 1e-12);
  Trajectory jumped = tr;
  jumped.states.back().position.y() += 1.0;
  EXPECT_NEAR(energyDrift(jumped, s, 0)[0].value, 2.0 * kG, 1e-9);
}

// Oracle: errors ∝ dt^p give slope p.
TEST(Metrics, FitOrderRecoversPower) {
  const std::vector<double> dts = {0.1, 0.05, 0.025, 0.0125};
  std::vector<double> e1, e2;
  for (double dt : dts) e1.push_back(3.0 * dt), e2.push_back(0.5 * dt * dt);
  EXPECT_NEAR(fitOrder(dts, e1), 1.0, 1e-12);
  EXPECT_NEAR(fitOrder(dts, e2), 2.0, 1e-12);
}

SceneFile fallScene(const std::string& tolerance, CheckMode mode) {
  SceneFile f;
  f.scene.name = "fall";
  f.scene.timeStep = 0.01;
  f.scene.stepCount = 100;
  Body b;
  b.name = "p";
  b.shape = Shape::Particle;
  b.position = Vec3(0, 10, 0);
  f.scene.bodies = {b};
  CheckSpec c;
  c.metric = "trajectory";
  c.body = "p";
  c.profiles = {"core"};
  c.reference = "analytic";
  c.tolerance = tolerance;
  c.mode = mode;
  f.checks = {c};
  return f;
}

// Oracle: F4 is off by ½ g dt t = 0.049 m after 1 s at dt 0.01: a 1 mm tolerance must fail, 5 cm pass,
// and a DIFFER check by 1 mm must pass while one by 5 cm must fail.
TEST(Checks, VerdictsFollowTheTolerance) {
  auto verdict = [](const std::string& tol, CheckMode mode) {
    const SceneFile f = fallScene(tol, mode);
    RunCache runs(f.scene);
    return evaluateCheck(f, 0, runs, {"core"}).at(0).verdict;
  };
  EXPECT_EQ(verdict("0.001", CheckMode::Agree), Verdict::Fail);
  EXPECT_EQ(verdict("0.5 * g * dt * duration + 1e-12", CheckMode::Agree), Verdict::Pass);
  EXPECT_EQ(verdict("0.001", CheckMode::Differ), Verdict::Pass);
  EXPECT_EQ(verdict("0.05", CheckMode::Differ), Verdict::Fail);
}

// Oracle: a profile that is not selected gives no row; an engine that cannot express the scene gives n/a.
TEST(Checks, InformationalRowsAreNeverFailures) {
  SceneFile f = fallScene("0.001", CheckMode::Agree);
  f.checks[0].profiles = {};
  f.checks[0].info = {"core"};
  RunCache runs(f.scene);
  const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].verdict, Verdict::Info);
  EXPECT_TRUE(evaluateCheck(f, 0, runs, {"analytic"}).empty());
}
}  // namespace
}  // namespace pba::crosscheck
