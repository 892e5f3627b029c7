// SPDX-License-Identifier: MIT
// ODE adapter: free fall (F6), damping (F7) and the bouncing ball (F11) against notes/engines.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/adapters/adapter_scenes.h"
#include "adapters/ode/ode_engine.h"

namespace {

using pba::Body;
using pba::Engine;
using pba::Scene;
using pba::Shape;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeOdeEngine;

constexpr double kG = 9.81;            ///< m/s^2
constexpr double kRoundoff = 1e-12;    ///< m or m/s: ODE free flight matches the double recurrence (notes §7.1)
constexpr double kDampingRel = 1e-9;   ///< relative: F = -k v matches (1 - k h/m)^N (notes §5, §7.10)
constexpr double kApexSlack = 0.002;   ///< m, on top of v_imp·dt: ODE was 0.0022 low at e = 0.8 (notes §2)
constexpr double kImpulse = 1e-6;     ///< m/s: two-body impulses (notes §7.8)
constexpr double kMomentum = 1e-12;   ///< kg·m/s: momentum (notes §7.8)
constexpr double kSpringRel = 1e-6;   ///< relative: QuickStep rest depth (measured 4e-11 here)
constexpr double kRestHeight = 1e-9;   ///< m: ODE rest height with CFM 1e-10 (notes §7.7)
constexpr double kSettleTime = 5.0;    ///< s: box_settle duration
constexpr double kTilt = 0.5235987755982988;  ///< rad: 30°, the tilted triangle

using pba::adapters::testing::ball;
using pba::adapters::testing::boxScene;
using pba::adapters::testing::countOutside;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::firstApex;
using pba::adapters::testing::firstRebound;
using pba::adapters::testing::headOnScene;
using pba::adapters::testing::particleOnStaticSphereScene;
using pba::adapters::testing::reflectionAngleError;
using pba::adapters::testing::triangleDropScene;

/// Velocity after 480 steps of 1/240 s from 10 m/s with k = 0.5, m = 1 and no gravity, in m/s.
double dampedVelocity(EngineProfile profile) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 1.0 / 240.0;
  s.bodies.push_back(ball("ball", 0.5, Vec3::Zero()));
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"ball", 0.5});
  auto engine = makeOdeEngine(profile);
  engine->load(s);
  for (int n = 0; n < 480; ++n) engine->step();
  return engine->state()[0].velocity.x();
}

// Oracle: the double semi-implicit recurrence v += g h; y += v h, summed over 240 steps.
TEST(OdeEngine, FreeFallMatchesSemiImplicitRecurrence) {
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    Scene s;
    s.timeStep = 1.0 / 240.0;
    s.bodies.push_back(ball("ball", 0.5, Vec3(0.0, 10.5, 0.0)));
    auto engine = makeOdeEngine(profile);
    engine->load(s);
    double y = 10.5, v = 0.0;
    for (int n = 0; n < 240; ++n) {
      engine->step();
      v -= kG * s.timeStep;
      y += v * s.timeStep;
    }
    const pba::BodyState b = engine->state()[0];
    EXPECT_NEAR(b.position.y(), y, kRoundoff) << engine->name();
    EXPECT_NEAR(b.velocity.y(), v, kRoundoff) << engine->name();
    EXPECT_EQ(b.position.x(), 0.0) << engine->name();
  }
}

// Oracle: the discrete product v0 (1 - k h/m)^N of F7 applied as a force each step (notes §5: 3.674959).
TEST(OdeEngine, DampingForceMatchesDiscreteProduct) {
  const double v = 10.0 * std::pow(1.0 - 0.5 / 240.0, 480);
  EXPECT_NEAR(dampedVelocity(EngineProfile::Textbook), v, kDampingRel * v);
  EXPECT_NEAR(v, 3.674959, 5e-7);  // the notes' printed value, to its last digit
}

// Oracle: ODE's damping v *= (1 - scale) per step with scale = k h/m is the same product (notes §5).
TEST(OdeEngine, DefaultsDampingIsPerStepProduct) {
  const double v = 10.0 * std::pow(1.0 - 0.5 / 240.0, 480);
  EXPECT_NEAR(dampedVelocity(EngineProfile::Defaults), v, kDampingRel * v);
}

// Oracle: F11, apex e^2 h0 = 6.4 m, within v_imp·dt + kApexSlack (notes §7.2).
TEST(OdeEngine, TextbookFirstApexMatchesRestitution) {
  const double dt = 1e-3;
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, dropScene(0.8, dt)), 6.4, vImpact * dt + kApexSlack);
}

// Oracle: F11, vA' = (1 - e mB)/(1 + mB) v and vB' = (1 + e)/(1 + mB) v for v = 2 (notes §3); momentum conserved.
TEST(OdeEngine, SphereSphereHeadOnMatchesRestitution) {
  for (double massB : {1.0, 3.0}) {
    for (double e : {1.0, 0.5}) {
      auto engine = makeOdeEngine(EngineProfile::Textbook);
      engine->load(headOnScene(massB, e));
      for (int n = 0; n < 240; ++n) engine->step();
      const std::vector<pba::BodyState> b = engine->state();
      EXPECT_NEAR(b[0].velocity.x(), (1.0 - e * massB) / (1.0 + massB) * 2.0, kImpulse) << massB << " " << e;
      EXPECT_NEAR(b[1].velocity.x(), (1.0 + e) / (1.0 + massB) * 2.0, kImpulse) << massB << " " << e;
      EXPECT_NEAR(b[0].velocity.x() + massB * b[1].velocity.x(), 2.0, kMomentum) << massB << " " << e;
    }
  }
}

// Oracle: F10/F11 at ε = 1 against a fixed sphere, head-on: the particle's velocity is reversed.
TEST(OdeEngine, ParticleBouncesBackFromStaticSphere) {
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  const Scene s = particleOnStaticSphereScene();
  engine->load(s);
  for (int n = 0; n < s.stepCount; ++n) engine->step();
  EXPECT_LE((engine->state()[0].velocity - Vec3(-2.0, 0.0, 0.0)).norm(), kImpulse);
}

// Oracle: a triangle lying flat is the plane y = 0 for a ball inside it: apex e^2 h0 = 6.4 m (notes §7.2).
TEST(OdeEngine, FlatTriangleBouncesLikeThePlane) {
  const double dt = 1e-3;
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, triangleDropScene(0.0, 0.8, dt)), 6.4, vImpact * dt + kApexSlack);
}

// Oracle: F11 at ε = 1, μ = 0 mirrors the velocity about the normal. The bounce targets the velocity of the step
// before (notes §5), and the bounce step adds g dt of gravity after it: at most asin(g dt / v) of angle.
TEST(OdeEngine, TiltedTriangleReflectsAboutItsNormal) {
  const Scene s = triangleDropScene(kTilt, 1.0, 1.0 / 240.0);
  const Vec3 n = s.triangles[0].normal();
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  const pba::adapters::testing::Rebound r = firstRebound(*engine, s, n);
  ASSERT_GT(r.after.dot(n), 0.0);
  EXPECT_LE(reflectionAngleError(r, n), std::asin(kG * s.timeStep / r.before.norm()));
}

// Oracle: a box of planes holds what falls into it (200 bodies: the textbook profile steps with QuickStep).
TEST(OdeEngine, BoxSettleKeepsEveryBodyInside) {
  const Scene s = boxScene(200, 0.5);
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n * s.timeStep < kSettleTime; ++n) engine->step();
  EXPECT_EQ(countOutside(s, engine->state()), 0);
}

// Oracle: measured here (apex 1.33 m at e = 0.8, dt 1/1000): demo_boxstack's soft_cfm = 0.01 turns the contact
// into a soft spring, like the world CFM of 1e-3 that took the bounce from 2.49 m to 0.40 m in notes §2.
TEST(OdeEngine, DefaultsFirstApexFallsFarShort) {
  auto engine = makeOdeEngine(EngineProfile::Defaults);
  EXPECT_LT(firstApex(*engine, dropScene(0.8, 1e-3)), 6.4 - 1.0);
}

// Oracle: ODE's spring reading of ERP and CFM, k_p = ERP/(h CFM), so a resting body sinks m g h CFM / ERP
// (4.905e-4 m here with soft_cfm 0.01, ERP 0.2, h 1/1000).
TEST(OdeEngine, DefaultsRestDepthIsSoftCfmSpring) {
  Scene s = dropScene(0.0, 1e-3);
  s.bodies[0].position = Vec3(0.0, 1.0, 0.0);
  auto engine = makeOdeEngine(EngineProfile::Defaults);
  engine->load(s);
  for (int n = 0; n < 2000; ++n) engine->step();
  const double depth = 1.0 * kG * s.timeStep * 0.01 / 0.2;
  EXPECT_NEAR(0.5 - engine->state()[0].position.y(), depth, kSpringRel * depth);
}

// Oracle: F10 for a particle is its centre on the plane; a sphere rests at its radius (notes §7.7).
TEST(OdeEngine, ParticleAndSphereRestOnThePlane) {
  Scene s = dropScene(0.0, 1.0 / 240.0);
  s.bodies[0].position = Vec3(-2.0, 1.0, 0.0);
  s.bodies.push_back(ball("dot", 0.0, Vec3(2.0, 1.0, 0.0)));
  s.materials.push_back({"dot", "ground", 0.0, 0.0});
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n < 480; ++n) engine->step();
  EXPECT_NEAR(engine->state()[0].position.y(), 0.5, kRestHeight);
  EXPECT_NEAR(engine->state()[1].position.y(), 0.0, kRestHeight);
}

// Oracle: ODE takes ε per pair in the near callback, so two planes with different ε are expressible.
TEST(OdeEngine, SupportsRestitutionPerPair) {
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  std::string why;
  EXPECT_TRUE(engine->supports(dropScene(0.8, 1e-3), &why)) << why;
  Scene s = dropScene(0.8, 1e-3);
  s.planes.push_back({"wall", Vec3(5.0, 0.0, 0.0), -Vec3::UnitX()});
  s.materials.push_back({"ball", "wall", 0.5, 0.0});
  EXPECT_TRUE(engine->supports(s, &why)) << why;
  EXPECT_TRUE(why.empty());
}

// Oracle: the profile contract (one line naming the stepping) and the profile names.
TEST(OdeEngine, SettingsNameTheStepping) {
  auto textbook = makeOdeEngine(EngineProfile::Textbook);
  auto defaults = makeOdeEngine(EngineProfile::Defaults);
  EXPECT_EQ(textbook->name(), "ode");
  EXPECT_EQ(defaults->name(), "ode-defaults");
  EXPECT_NE(textbook->settings().find("dWorldStep(w,dt)"), std::string::npos) << textbook->settings();
  EXPECT_NE(defaults->settings().find("dWorldQuickStep(w,dt)"), std::string::npos) << defaults->settings();
  for (const Engine* e : {textbook.get(), defaults.get()}) EXPECT_EQ(e->settings().find('\n'), std::string::npos);
}

// Oracle: the textbook stepper rule, dWorldStep up to 20 dynamic bodies and dWorldQuickStep above, as reported.
TEST(OdeEngine, SettingsReportThisScenesStepper) {
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  engine->load(dropScene(0.8, 1e-3));
  EXPECT_NE(engine->settings().find("this scene (1 dynamic bodies): dWorldStep(w,dt)"), std::string::npos)
      << engine->settings();
  engine->load(boxScene(200, 0.5));
  EXPECT_NE(engine->settings().find("this scene (200 dynamic bodies): dWorldQuickStep(w,dt)"), std::string::npos)
      << engine->settings();
  EXPECT_EQ(engine->settings().find('\n'), std::string::npos);
}

}  // namespace

namespace {
// The states of a box of 200 spheres after 150 steps, once they touch (QuickStep, which shuffles its constraints).
std::vector<pba::BodyState> settleStates() {
  const Scene s = boxScene(200, 0.5);
  auto engine = makeOdeEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n < 150; ++n) engine->step();
  return engine->state();
}
}  // namespace

// Oracle: a run does not depend on the ODE runs before it in the process. QuickStep reorders its constraints with
// ODE's one global random generator; the adapter seeds it on load. Before that seeding, the second run differed
// (measured: this test failed without it, and the ODE rows of box_settle changed with the scenes run before it).
TEST(OdeEngine, RunDoesNotDependOnEarlierRuns) {
  const std::vector<pba::BodyState> first = settleStates();
  const std::vector<pba::BodyState> second = settleStates();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].position, second[i].position) << "body " << i;
    EXPECT_EQ(first[i].velocity, second[i].velocity) << "body " << i;
  }
}
