// SPDX-License-Identifier: MIT
// The analytic oscillator and orbit (F8, F7, F9) by hand, their refusals, and the oscillation metrics on motions
// whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>

#include "core/engine/core_engine.h"
#include "crosscheck/checks/scene_result.h"
#include "crosscheck/metrics/metrics_oscillator.h"
#include "crosscheck/metrics/metrics_scene.h"
#include "crosscheck/oracle/analytic_engine.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/runner.h"

namespace pba::crosscheck {
namespace {
constexpr double kRoundoff = 1e-12;  // m, m/s: cos and sin of arguments up to ~100 rad

Body particle(const std::string& name, double m, const Vec3& x, const Vec3& v) {
  Body b;
  b.name = name;
  b.shape = Shape::Particle;
  b.mass = m;
  b.position = x;
  b.velocity = v;
  return b;
}

// A particle of 2 kg hanging under an anchor at the origin on a spring k = 50 N/m, rest length 1 m, at rest
// 0.3 m below its equilibrium; optional F7 c.
Scene hanging(double c) {
  Scene s;
  s.gravity = Vec3(0, -10, 0);
  s.timeStep = 0.001;
  s.stepCount = 3000;
  s.bodies = {particle("bob", 2.0, Vec3(0, -1.4 - 0.3, 0), Vec3::Zero())};  // s_eq = 1 + m g / k = 1.4 m
  s.springs = {Spring{"bob", "", Vec3::Zero(), 50.0, 1.0}};
  if (c > 0.0) s.dampings = {LinearDamping{"bob", c}};
  return s;
}

// Two bodies on a circular orbit: m1 = 1, m2 = 3, G = 2, r = 2: |w|² = G M / r = 4, so |w| = 2 (w = v2 - v1).
Scene twoBodies(double speedFactor) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 0.01;
  s.stepCount = 1000;
  const double w = 2.0 * speedFactor;
  s.bodies = {particle("a", 1.0, Vec3(-1.5, 0, 0), Vec3(0, -0.75 * w, 0)),
              particle("b", 3.0, Vec3(0.5, 0, 0), Vec3(0, 0.25 * w, 0))};
  s.attractions = {Attraction{"a", "b", 2.0}};
  return s;
}

std::vector<BodyState> analyticAt(const Scene& s, int steps) {
  AnalyticEngine e;
  e.load(s);
  for (int i = 0; i < steps; ++i) e.step();
  return e.state();
}

// Oracle: x(t) = x_eq + y0 cos(ω t), ω = √(k/m) = 5 rad/s: a quarter period later at the equilibrium, moving up at
// ω |y0|; half a period later at the top, 0.3 m above it.
TEST(AnalyticOscillator, UndampedByHand) {
  Scene s = hanging(0.0);
  const double w = 5.0, quarter = M_PI / (2.0 * w);
  s.timeStep = quarter / 100.0;
  const std::vector<BodyState> q = analyticAt(s, 100), h = analyticAt(s, 200);
  EXPECT_LE((q[0].position - Vec3(0, -1.4, 0)).norm(), kRoundoff);
  EXPECT_LE((q[0].velocity - Vec3(0, 0.3 * w, 0)).norm(), kRoundoff);
  EXPECT_LE((h[0].position - Vec3(0, -1.1, 0)).norm(), kRoundoff);
}

// Oracle: underdamped closed form by hand at t = 0.3 s; and its velocity is the derivative of its position.
TEST(AnalyticOscillator, DampedByHand) {
  const double c = 4.0, w = 5.0, zeta = c / (2.0 * std::sqrt(50.0 * 2.0)), wd = w * std::sqrt(1 - zeta * zeta);
  const Scene s = hanging(c);
  const double t = 0.3, y = -0.3 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
  EXPECT_NEAR(analyticAt(s, 300)[0].position.y(), -1.4 + y, kRoundoff);
  const double dt = s.timeStep;
  const double derivative = (analyticAt(s, 301)[0].position.y() - analyticAt(s, 299)[0].position.y()) / (2 * dt);
  EXPECT_NEAR(analyticAt(s, 300)[0].velocity.y(), derivative, 1e-5);  // central difference: (ω dt)² |v| / 6
}

// Oracle: Kepler's third law, T = 2π √(r³ / (G (m1 + m2))) = 2π √(8/8): after T/4 the separation has turned by 90°
// about the centre of mass, which stays at rest.
TEST(AnalyticOrbit, QuarterTurnAfterAQuarterPeriod) {
  Scene s = twoBodies(1.0);
  const double period = 2.0 * M_PI;
  s.timeStep = period / 400.0;
  const std::vector<BodyState> q = analyticAt(s, 100);
  const Vec3 r = q[1].position - q[0].position, centre = (q[0].position + 3.0 * q[1].position) / 4.0;
  EXPECT_LE((r - Vec3(0, 2, 0)).norm(), kRoundoff);
  EXPECT_LE(centre.norm(), kRoundoff);
}

// Oracle: what has no closed form here is refused, each with its reason.
TEST(AnalyticForces, RefusesWhatHasNoClosedForm) {
  std::string why;
  AnalyticEngine e;
  EXPECT_FALSE(e.supports(twoBodies(1.1), &why));
  EXPECT_NE(why.find("not a circular orbit"), std::string::npos) << why;
  EXPECT_FALSE(e.supports(hanging(40.0), &why));  // ζ = 2
  EXPECT_NE(why.find("over-damped"), std::string::npos) << why;
  Scene swing = hanging(0.0);
  swing.bodies[0].velocity = Vec3(1, 0, 0);  // across a spring with l > 0: a pendulum-like motion
  EXPECT_FALSE(e.supports(swing, &why));
  EXPECT_NE(why.find("along the line through the anchor"), std::string::npos) << why;
  Scene pair = twoBodies(1.0);
  pair.attractions.clear();
  pair.springs = {Spring{"a", "b", Vec3::Zero(), 10.0, 1.0}};
  EXPECT_FALSE(e.supports(pair, &why));
  Scene withPlane = hanging(0.0);
  withPlane.planes = {Plane{"ground", Vec3(0, -5, 0), Vec3::UnitY()}};
  EXPECT_FALSE(e.supports(withPlane, &why));
  swing.springs[0].restLength = 0.0;  // with l = 0 F8 is -k x, linear in 3D: any start has a closed form
  EXPECT_TRUE(e.supports(swing, nullptr));
}

// Synthetic run of body 0 along y: y(t) = x_eq + A r^(t/dt) cos(ω t).
Trajectory cosine(double dt, int steps, double w, double r, double amplitude) {
  Trajectory tr;
  tr.dt = dt;
  tr.bodyCount = 1;
  for (int i = 0; i <= steps; ++i) {
    BodyState s;
    s.position = Vec3(0, -1.4 + amplitude * std::pow(r, i) * std::cos(w * i * dt), 0);
    tr.states.push_back(s);
  }
  return tr;
}

// Oracle: by construction, period 2π/ω and growth r per step; the oscillator of `hanging` has its axis along -y.
TEST(OscillatorMetrics, PeriodAndGrowthOfAKnownMotion) {
  const Scene s = hanging(0.0);
  const std::optional<Oscillator> o = Oscillator::of(s, 0, nullptr);
  ASSERT_TRUE(o);
  EXPECT_NEAR(o->omega, 5.0, 1e-15);
  EXPECT_NEAR(o->equilibrium, 1.4, 1e-15);
  EXPECT_NEAR(o->amplitude, 0.3, 1e-15);
  const double dt = 0.001, w = 5.0;
  const Trajectory steady = cosine(dt, 20000, w, 1.0, 0.3), growing = cosine(dt, 20000, w, 1.0 + 2e-5, 0.3);
  EXPECT_NEAR(period(steady, *o).at(0).value, 2.0 * M_PI / w, w * w * dt * dt * dt / 20.0);  // interpolation bound
  EXPECT_NEAR(amplitudeGrowth(steady, *o).at(0).value, 1.0, 1e-14);
  EXPECT_NEAR(amplitudeGrowth(growing, *o).at(0).value - 1.0, 2e-5, 1e-10);
}

// Oracle: the exact one-step map of semi-implicit Euler on ω = 5 rad/s (written here, not taken from core) has its
// limit at 2/ω, and core-rk4's own step at 2√2/ω (the RK4 stability interval on the imaginary axis).
TEST(OscillatorMetrics, StabilityLimitByBisection) {
  const Scene s = hanging(0.0);
  const Oscillator o = *Oscillator::of(s, 0, nullptr);
  const OneStep symplectic = [&](const Scene& sc) {
    BodyState b;
    const Vec3 a = -50.0 / 2.0 * (sc.bodies[0].position - Vec3(0, -1.4, 0));  // about the equilibrium
    b.velocity = sc.bodies[0].velocity + sc.timeStep * a;
    b.position = sc.bodies[0].position + sc.timeStep * b.velocity;
    return std::optional<BodyState>(b);
  };
  std::string why;
  EXPECT_NEAR(stabilityLimit(s, o, symplectic, &why).at(0).value, 2.0 / 5.0, 1e-12);
  const OneStep rk4 = [](const Scene& sc) {
    const std::unique_ptr<Engine> e = makeEngine("core-rk4");
    e->load(sc);
    e->step();
    return std::optional<BodyState>(e->state()[0]);
  };
  EXPECT_NEAR(stabilityLimit(s, o, rk4, &why).at(0).value, 2.0 * std::sqrt(2.0) / 5.0, 1e-12);
}

// Oracle: F9 in equal and opposite pairs conserves momentum in every integrator; the energy metric includes
// -G m1 m2 / r, which RK4 conserves to far better than (Ω dt)^4 over the run.
TEST(OscillatorMetrics, OrbitConservesMomentumAndEnergy) {
  const Scene s = twoBodies(1.0);
  const Trajectory rk4 = runProfile(s, "core-rk4"), euler = runProfile(s, "core");
  ASSERT_TRUE(rk4.ok());
  EXPECT_LE(totalMomentumChange(rk4, s).at(0).value, 1e-13);
  EXPECT_LE(totalMomentumChange(euler, s).at(0).value, 1e-13);
  EXPECT_LE(std::fabs(totalEnergyChange(rk4, s).at(0).value), 1e-9);  // Ω dt = 0.01: (Ω dt)^4 = 1e-8
  EXPECT_GT(totalEnergyChange(euler, s).at(0).value, 1e-3);           // F4 gains 2 (Ω dt)² of |E| per step
  EXPECT_NEAR(period(rk4, *Oscillator::of(s, 1, nullptr)).at(0).value, 2.0 * M_PI, 1e-6);
}

// Oracle: without gravity the sweep's error is the length of the position error (dt_sweep measures along g):
// core-rk4 on the oscillator is fourth order.
TEST(OscillatorMetrics, ConvergenceWithoutGravityUsesTheErrorNorm) {
  SceneFile f;
  f.scene = hanging(0.0);
  f.scene.gravity = Vec3::Zero();
  f.scene.stepCount = 1000;
  CheckSpec c;
  c.metric = "convergence_order";
  c.body = "bob";
  c.profiles = {"core-rk4"};
  c.reference = "analytic";
  c.expected = "4";
  c.tolerance = "0.15";
  c.dts = {0.004, 0.002, 0.001};
  f.checks = {c};
  RunCache runs(f.scene);
  const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core-rk4"});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].verdict, Verdict::Pass) << rows[0].measured << " " << rows[0].note;
  EXPECT_NE(rows[0].note.find("no gravity"), std::string::npos) << rows[0].note;
}

}  // namespace
}  // namespace pba::crosscheck
