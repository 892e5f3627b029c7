// SPDX-License-Identifier: MIT
// Box2D adapter: free fall (F6), free spin (F21), impacts (F23–F28), point forces (F18), damping (F7), friction and
// sleeping, against notes/engines.md §1, §4, §5, §7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/box2d/box2d_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Body;
using pba::BodyState;
using pba::Engine;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeBox2dEngine;
using pba::adapters::testing::box2D;
using pba::adapters::testing::firstApex;
using pba::adapters::testing::groundLine;
using pba::adapters::testing::regularPolygon;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;               ///< m/s^2
constexpr double kPi = 3.14159265358979323846;
constexpr double kH = 1.0 / 240.0;        ///< s, the notes' step
constexpr double kFloatFreeFall = 1e-5;   ///< m: float positions against the double recurrence over 1 s (notes §7.9)
constexpr double kFloatRel = 1e-6;        ///< relative: one float step of a quantity of order 1 (ulp 6e-8, a few)
constexpr double kFloatDampingRel = 1e-4;  ///< relative: 480 float multiplications (measured 2.5e-5, notes §5)
constexpr double kSkinBox = 0.02;         ///< m: b2_polygonRadius on the box plus on the edge (notes §7.4)
constexpr double kSlop = 0.005;           ///< m: b2_linearSlop, the overlap Box2D's position pass leaves (notes §5)
constexpr double kRestAngle = 1e-3;       ///< rad: a box lying flat (notes §4: within 8e-4)
constexpr double kImpactRel = 0.01;       ///< relative: the skin makes contact 2 cm early (notes §4: 0.35 %)
constexpr double kSleepTime = 0.5;        ///< s: b2_timeToSleep (b2_common.h:113)

/// Runs `engine` on `s` for `steps` steps and returns the state of body 0.
BodyState run(Engine& engine, const Scene& s, int steps) {
  engine.load(s);
  for (int n = 0; n < steps; ++n) engine.step();
  return engine.state()[0];
}

/// A 1 × 1 box of mass 1 at the origin, g = 0 (I = m (l² + h²)/12 = 1/6).
Scene freeBoxScene(double dt, double seconds) {
  Scene s = scene2D(dt, seconds);
  s.gravity = Vec3::Zero();
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3::Zero()));
  return s;
}

/// A 1 × 1 box resting on the skin of the ground (centre 0.5 + kSkinBox) and sliding at 2 m/s, ε = 0, μ = 0.
Scene slidingBoxScene() {
  Scene s = scene2D(kH, 1.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 + kSkinBox, 0.0)));
  s.bodies[0].velocity = Vec3(2.0, 0.0, 0.0);
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.0, 0.0});
  return s;
}

// Oracle: the double semi-implicit recurrence v -= g h; y += v h over 240 steps (notes §1.1: Box2D ≤ 1.8e-6 m).
TEST(Box2dEngine, FreeFallMatchesSemiImplicitRecurrence) {
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    Scene s = scene2D(kH, 1.0);
    s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 10.0, 0.0)));
    auto engine = makeBox2dEngine(profile);
    engine->load(s);
    double y = 10.0, v = 0.0;
    for (int n = 0; n < s.stepCount; ++n) {
      engine->step();
      v -= kG * kH;
      y += v * kH;
      ASSERT_NEAR(engine->state()[0].position.y(), y, kFloatFreeFall) << engine->name() << " step " << n;
    }
    EXPECT_EQ(engine->state()[0].position.x(), 0.0) << engine->name();
  }
}

// Oracle: Box2D's own float recurrence a += h w (b2_island.cpp:304), bit for bit; ω is untouched (no torque).
TEST(Box2dEngine, FreeSpinFollowsFloatRecurrence) {
  Scene s = freeBoxScene(kH, 10.0);
  s.bodies[0].angle = 0.3;
  s.bodies[0].angularVelocity = 2.0;
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  engine->load(s);
  float a = 0.3f;
  const float h = static_cast<float>(kH), w = 2.0f;
  for (int n = 0; n < s.stepCount; ++n) {
    engine->step();
    a += h * w;
    const BodyState b = engine->state()[0];
    ASSERT_EQ(b.angle, static_cast<double>(a)) << "step " << n;
    ASSERT_EQ(b.angularVelocity, 2.0) << "step " << n;
  }
}

// Oracle: torque-free rotation θ0 + ω t; the float angle is off by rounding that grows with |θ| (notes §4:
// -2.2e-4 rad after 10 s at 1/240), far above double rounding and below the suite's 5e-3 rad (notes §7.9).
TEST(Box2dEngine, FreeSpinDriftsFromExactAngleByFloatRounding) {
  Scene s = freeBoxScene(kH, 10.0);
  s.bodies[0].angle = 0.3;
  s.bodies[0].angularVelocity = 2.0;
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  const double drift = run(*engine, s, s.stepCount).angle - (0.3 + 2.0 * s.duration());
  EXPECT_GT(std::abs(drift), 1e-4) << drift;
  EXPECT_LT(std::abs(drift), 1e-3) << drift;
}

// Oracle: the rigid impact (F27) of the lowest corner on y = 0 at ε 0.5: ω = -9.2471 rad/s (notes §4).
TEST(Box2dEngine, TiltedDropSpinsAsTheRigidImpactSays) {
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n < s.stepCount; ++n) {
    engine->step();
    const BodyState b = engine->state()[0];
    if (b.velocity.y() <= 0.0) continue;  // the first step that moves up is the impact's
    EXPECT_NEAR(b.angularVelocity, -9.2471, kImpactRel * 9.2471);
    return;
  }
  FAIL() << "the box never bounced";
}

// Oracle: a box at rest lies on a face, its centre at 0.5 + skin minus at most the slop (notes §7.7). With the
// textbook's threshold 0 it keeps bouncing by g h per step (next test): up to g h² above the skin.
TEST(Box2dEngine, TiltedDropComesToLieFlatOnTheSkin) {
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, s.stepCount);
  const double quarter = b.angle / (0.5 * kPi);
  EXPECT_NEAR(quarter, std::round(quarter), kRestAngle / (0.5 * kPi)) << b.angle;
  EXPECT_GE(b.position.y(), 0.5 + kSkinBox - kSlop);
  EXPECT_LE(b.position.y(), 0.5 + kSkinBox + kG * kH * kH);
  EXPECT_LE(b.velocity.norm(), kG * kH * (1.0 + kFloatRel));
  EXPECT_LE(std::abs(b.angularVelocity), kFloatRel);
}

// Oracle: Box2D restitutes the velocity after this step's gravity (notes §1.4): with threshold 0 a box resting at
// ε 0.5 is hit at -g h every few steps and bounces, so its speed reaches g h and never stays 0.
TEST(Box2dEngine, TextbookRestingBoxKeepsBouncingByGravityStep) {
  Scene s = scene2D(kH, 2.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 + kSkinBox, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.5, 0.0});
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  engine->load(s);
  double fastest = 0.0;
  for (int n = 0; n < s.stepCount; ++n) {
    engine->step();
    if (n * kH > 1.0) fastest = std::max(fastest, engine->state()[0].velocity.norm());
  }
  EXPECT_NEAR(fastest, kG * kH, kFloatRel * kG * kH);
}

// Oracle: F18, ω = τ h / I = (0.5 · 1) h / (1/6) after one step of a force (0, 1) N at body point (0.5, 0).
TEST(Box2dEngine, PointForceGivesTorqueOverInertia) {
  Scene s = freeBoxScene(kH, 1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0)});
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, 1);
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, kFloatRel * 0.5 * kH * 6.0);
  EXPECT_NEAR(b.velocity.y(), kH, kFloatRel * kH);  // F = m a for the centre
}

// Oracle: `until` ends the force and Step clears it, so a second step adds no spin (notes §4).
TEST(Box2dEngine, PointForceStopsAtItsEndTime) {
  Scene s = freeBoxScene(kH, 1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), pba::ForceFrame::World, 0.5 * kH});
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  engine->load(s);
  engine->step();
  const double once = engine->state()[0].angularVelocity;
  engine->step();
  EXPECT_GT(once, 0.0);
  EXPECT_EQ(engine->state()[0].angularVelocity, once);
}

// Oracle: a body-frame force turns with the body: at θ = π/2, (0, 1) at (0.5, 0) is (-1, 0) at (0, 0.5), so
// v = (-h, 0) and the moment (0, 0.5) × (-1, 0) = +0.5 gives the same ω as unturned.
TEST(Box2dEngine, BodyFrameForceTurnsWithTheBody) {
  Scene s = freeBoxScene(kH, 1.0);
  s.bodies[0].angle = 0.5 * kPi;
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), pba::ForceFrame::Body});
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, 1);
  EXPECT_NEAR(b.velocity.x(), -kH, kFloatRel * kH);
  EXPECT_NEAR(b.velocity.y(), 0.0, kFloatRel * kH);
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, kFloatRel * 0.5 * kH * 6.0);
}

// Oracle: F7 applied as a force each step gives v0 (1 - k h/m)^N (notes §5: 3.674959 in all three engines).
TEST(Box2dEngine, TextbookDampingForceMatchesDiscreteProduct) {
  Scene s = freeBoxScene(kH, 2.0);
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"box", 0.5});
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  const double expected = 10.0 * std::pow(1.0 - 0.5 * kH, s.stepCount);
  EXPECT_NEAR(run(*engine, s, s.stepCount).velocity.x(), expected, kFloatDampingRel * expected);
}

// Oracle: Box2D's own damping v *= 1/(1 + h c) with c = k/m (notes §5: 3.682623), a different law, 0.2 % above F7.
TEST(Box2dEngine, DefaultsDampingIsBox2dsImplicitLaw) {
  Scene s = freeBoxScene(kH, 2.0);
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"box", 0.5});
  auto engine = makeBox2dEngine(EngineProfile::Defaults);
  const double expected = 10.0 * std::pow(1.0 + 0.5 * kH, -s.stepCount);
  EXPECT_NEAR(run(*engine, s, s.stepCount).velocity.x(), expected, kFloatDampingRel * expected);
}

// Oracle: with μ = 0 nothing acts along the ground, so the speed stays 2 m/s (to float rounding).
TEST(Box2dEngine, TextbookSlidingBoxKeepsItsSpeed) {
  const Scene s = slidingBoxScene();
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  EXPECT_NEAR(run(*engine, s, s.stepCount).velocity.x(), 2.0, kFloatFreeFall);
}

// Oracle: Coulomb friction at Box2D's default μ = sqrt(0.2 · 0.2): v = 2 - μ g t until it stops.
TEST(Box2dEngine, DefaultsFrictionDeceleratesAtMuG) {
  const Scene s = slidingBoxScene();
  auto engine = makeBox2dEngine(EngineProfile::Defaults);
  const int half = s.stepCount / 2;
  EXPECT_NEAR(run(*engine, s, half).velocity.x(), 2.0 - 0.2 * kG * half * kH, 1e-4);
}

// Oracle: a free body below b2_linearSleepTolerance (0.01 m/s) sleeps after b2_timeToSleep and is then
// zeroed; the textbook (sleeping off) keeps its speed.
TEST(Box2dEngine, OnlyDefaultsPutASlowBodyToSleep) {
  Scene s = freeBoxScene(kH, 1.0);
  s.bodies[0].velocity = Vec3(0.005, 0.0, 0.0);
  const int beforeSleep = static_cast<int>(0.9 * kSleepTime / kH);
  auto defaults = makeBox2dEngine(EngineProfile::Defaults);
  EXPECT_NEAR(run(*defaults, s, beforeSleep).velocity.x(), 0.005, kFloatRel * 0.005);
  EXPECT_EQ(run(*defaults, s, s.stepCount).velocity.x(), 0.0);
  auto textbook = makeBox2dEngine(EngineProfile::Textbook);
  EXPECT_NEAR(run(*textbook, s, s.stepCount).velocity.x(), 0.005, kFloatRel * 0.005);
}

// Oracle: F11 per pair through the PreSolve listener: two circles on one ground with ε 0.8 and 0.5 bounce to
// e² h0, within v_imp·dt (restitution after gravity, notes §7.5) plus the 0.01 m skin.
TEST(Box2dEngine, TextbookGivesEachPairItsRestitution) {
  const double dt = 1e-3;
  Scene s = scene2D(dt, 10.0);
  for (const char* name : {"a", "b"}) {
    Body c;
    c.name = name;
    c.shape = Shape::Sphere;
    c.radius = 0.5;
    c.position = Vec3(s.bodies.empty() ? 0.0 : 3.0, 10.5, 0.0);
    s.bodies.push_back(c);
  }
  s.planes.push_back(groundLine());
  s.materials.push_back({"a", "ground", 0.8, 0.0});
  s.materials.push_back({"b", "ground", 0.5, 0.0});
  const double slack = std::sqrt(2.0 * kG * 10.0) * dt + 0.01;
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, s, 0), 6.4, slack);
  EXPECT_NEAR(firstApex(*engine, s, 1), 2.5, slack);
}

// Oracle: the scene's own numbers: Box2D's centre of mass, angle and velocity after load are the scene's (float).
TEST(Box2dEngine, LoadKeepsCentreAngleAndVelocity) {
  Scene s = scene2D(kH, 1.0);
  Body hexagon = box2D("hexagon", Vec2::Zero(), 2.5, Vec3(1.25, 2.0, 0.0), 0.7);
  hexagon.shape = Shape::Polygon;
  hexagon.vertices = regularPolygon(6, 0.4);
  hexagon.velocity = Vec3(0.3, -1.0, 0.0);
  Body circle = box2D("circle", Vec2::Zero(), 0.5, Vec3(-3.0, 1.0, 0.0));
  circle.shape = Shape::Sphere;
  circle.radius = 0.25;
  s.bodies = {hexagon, circle, box2D("box", Vec2(2.0, 0.5), 3.0, Vec3(0.0, 5.0, 0.0), -0.2)};
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  engine->load(s);  // throws if Box2D's mass (from density) or centre differs from the scene's
  const std::vector<BodyState> states = engine->state();
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    EXPECT_LE((states[i].position - s.bodies[i].position).norm(), kFloatRel * 10.0) << s.bodies[i].name;
    EXPECT_LE((states[i].velocity - s.bodies[i].velocity).norm(), kFloatRel) << s.bodies[i].name;
    EXPECT_NEAR(states[i].angle, s.bodies[i].angle, kFloatRel) << s.bodies[i].name;
  }
}

// Oracle: what a 2D float engine cannot express, each refused with its reason (and load throws).
TEST(Box2dEngine, SupportsRefusesWhatBox2dCannotExpress) {
  auto engine = makeBox2dEngine(EngineProfile::Textbook);
  std::string why;
  EXPECT_TRUE(engine->supports(tiltedBoxDropScene(kH), &why)) << why;
  Scene octagon = tiltedBoxDropScene(kH);
  octagon.bodies[0].shape = Shape::Polygon;
  octagon.bodies[0].vertices = regularPolygon(8, 0.5);
  EXPECT_TRUE(engine->supports(octagon, &why)) << why;
  EXPECT_TRUE(why.empty()) << why;

  auto refused = [&](const Scene& s, const std::string& reason) {
    std::string because;
    EXPECT_FALSE(engine->supports(s, &because)) << reason;
    EXPECT_NE(because.find(reason), std::string::npos) << because;
    EXPECT_THROW(engine->load(s), std::invalid_argument) << reason;
  };
  Scene threeD = tiltedBoxDropScene(kH);
  threeD.dimension = 3;
  refused(threeD, "dimension 3");
  Scene particle = tiltedBoxDropScene(kH);
  particle.bodies[0].shape = Shape::Particle;
  refused(particle, "particle");
  Scene triangle = tiltedBoxDropScene(kH);
  triangle.triangles.push_back(pba::Triangle{"ramp"});
  refused(triangle, "triangle");
  Scene nonagon = octagon;
  nonagon.bodies[0].vertices = regularPolygon(9, 0.5);
  refused(nonagon, "9 vertices");
}

// Oracle: the profile contract: the names, and one line naming the stepping and the float build.
TEST(Box2dEngine, SettingsNameTheSteppingAndPrecision) {
  auto textbook = makeBox2dEngine(EngineProfile::Textbook);
  auto defaults = makeBox2dEngine(EngineProfile::Defaults);
  EXPECT_EQ(textbook->name(), "box2d");
  EXPECT_EQ(defaults->name(), "box2d-defaults");
  for (const Engine* e : {textbook.get(), defaults.get()}) {
    EXPECT_NE(e->settings().find("Step(dt,8,3)"), std::string::npos) << e->settings();
    EXPECT_NE(e->settings().find("float"), std::string::npos) << e->settings();
    EXPECT_EQ(e->settings().find('\n'), std::string::npos);
  }
}

}  // namespace
