// SPDX-License-Identifier: MIT
// Box2D adapter, what only Box2D does: float rounding of the free spin (F21), the restitution after gravity of a
// resting box, friction and sleeping, load in float, and what it refuses (docs/findings.md, §4, §5, §7). The
// facts Box2D shares with other engines (free fall, damping, F11 per pair, F18, F23, rest) are in
// engine_facts_test.cpp.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_BOX2D
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adapters/box2d/box2d_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Body;
using pba::BodyState;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeBox2dEngine;
using pba::adapters::testing::box2D;
using pba::adapters::testing::expectRefused;
using pba::adapters::testing::freeBoxScene;
using pba::adapters::testing::groundLine;
using pba::adapters::testing::regularPolygon;
using pba::adapters::testing::runSteps;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;           ///< m/s^2
constexpr double kH = 1.0 / 240.0;    ///< s, the notes' step
constexpr double kFloatSpeed = 1e-5;  ///< m/s: a float speed of order 1 over 240 steps, as free fall's heights
constexpr double kFloatRel = 1e-6;    ///< relative: one float step of a quantity of order 1 (ulp 6e-8, a few)
constexpr double kSkinBox = 0.02;     ///< m: b2_polygonRadius on the box plus on the edge (docs/findings.md)
constexpr double kSleepTime = 0.5;    ///< s: b2_timeToSleep (b2_common.h:113)

/// A 1 × 1 box resting on the skin of the ground (centre 0.5 + kSkinBox) and sliding at 2 m/s, ε = 0, μ = 0.
Scene slidingBoxScene() {
  Scene s = scene2D(kH, 1.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 + kSkinBox, 0.0)));
  s.bodies[0].velocity = Vec3(2.0, 0.0, 0.0);
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.0, 0.0});
  return s;
}

// Oracle: torque-free rotation θ0 + ω t; the float angle is off by rounding that grows with |θ| (docs/findings.md:
// -2.2e-4 rad after 10 s at 1/240), far above double rounding and below the suite's 5e-3 rad (docs/findings.md).
TEST(Box2dEngine, FreeSpinDriftsFromExactAngleByFloatRounding) {
  Scene s = freeBoxScene(kH, 10.0);
  s.bodies[0].angle = 0.3;
  s.bodies[0].angularVelocity = 2.0;
  auto engine = makeBox2dEngine(EngineProfile::Textbook, "box2d");
  const double drift = runSteps(*engine, s, s.stepCount).angle - (0.3 + 2.0 * s.duration());
  EXPECT_GT(std::abs(drift), 1e-4) << drift;
  EXPECT_LT(std::abs(drift), 1e-3) << drift;
}

// Oracle: Box2D restitutes the velocity after this step's gravity (docs/findings.md): with threshold 0 a box resting at
// ε 0.5 is hit at -g h every few steps and bounces, so its speed reaches g h and never stays 0.
TEST(Box2dEngine, TextbookRestingBoxKeepsBouncingByGravityStep) {
  Scene s = scene2D(kH, 2.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 + kSkinBox, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.5, 0.0});
  auto engine = makeBox2dEngine(EngineProfile::Textbook, "box2d");
  engine->load(s);
  double fastest = 0.0;
  for (int n = 0; n < s.stepCount; ++n) {
    engine->step();
    if (n * kH > 1.0) fastest = std::max(fastest, engine->state()[0].velocity.norm());
  }
  EXPECT_NEAR(fastest, kG * kH, kFloatRel * kG * kH);
}

// Oracle: with μ = 0 nothing acts along the ground, so the speed stays 2 m/s (to float rounding).
TEST(Box2dEngine, TextbookSlidingBoxKeepsItsSpeed) {
  const Scene s = slidingBoxScene();
  auto engine = makeBox2dEngine(EngineProfile::Textbook, "box2d");
  EXPECT_NEAR(runSteps(*engine, s, s.stepCount).velocity.x(), 2.0, kFloatSpeed);
}

// Oracle: Coulomb friction at Box2D's default μ = sqrt(0.2 · 0.2): v = 2 - μ g t until it stops.
TEST(Box2dEngine, DefaultsFrictionDeceleratesAtMuG) {
  const Scene s = slidingBoxScene();
  auto engine = makeBox2dEngine(EngineProfile::Defaults, "box2d-defaults");
  const int half = s.stepCount / 2;
  EXPECT_NEAR(runSteps(*engine, s, half).velocity.x(), 2.0 - 0.2 * kG * half * kH, 1e-4);
}

// Oracle: a free body below b2_linearSleepTolerance (0.01 m/s) sleeps after b2_timeToSleep and is then
// zeroed; the textbook (sleeping off) keeps its speed.
TEST(Box2dEngine, OnlyDefaultsPutASlowBodyToSleep) {
  Scene s = freeBoxScene(kH, 1.0);
  s.bodies[0].velocity = Vec3(0.005, 0.0, 0.0);
  const int beforeSleep = static_cast<int>(0.9 * kSleepTime / kH);
  auto defaults = makeBox2dEngine(EngineProfile::Defaults, "box2d-defaults");
  EXPECT_NEAR(runSteps(*defaults, s, beforeSleep).velocity.x(), 0.005, kFloatRel * 0.005);
  EXPECT_EQ(runSteps(*defaults, s, s.stepCount).velocity.x(), 0.0);
  auto textbook = makeBox2dEngine(EngineProfile::Textbook, "box2d");
  EXPECT_NEAR(runSteps(*textbook, s, s.stepCount).velocity.x(), 0.005, kFloatRel * 0.005);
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
  auto engine = makeBox2dEngine(EngineProfile::Textbook, "box2d");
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
  auto engine = makeBox2dEngine(EngineProfile::Textbook, "box2d");
  std::string why;
  EXPECT_TRUE(engine->supports(tiltedBoxDropScene(kH), &why)) << why;
  Scene octagon = tiltedBoxDropScene(kH);
  octagon.bodies[0].shape = Shape::Polygon;
  octagon.bodies[0].vertices = regularPolygon(8, 0.5);
  EXPECT_TRUE(engine->supports(octagon, &why)) << why;
  EXPECT_TRUE(why.empty()) << why;
  Scene threeD = tiltedBoxDropScene(kH);
  threeD.dimension = 3;
  expectRefused(*engine, threeD, "dimension 3");
  Scene particle = tiltedBoxDropScene(kH);
  particle.bodies[0].shape = Shape::Particle;
  expectRefused(*engine, particle, "particle");
  Scene triangle = tiltedBoxDropScene(kH);
  triangle.triangles.push_back(pba::Triangle{"ramp"});
  expectRefused(*engine, triangle, "triangle");
  Scene nonagon = octagon;
  nonagon.bodies[0].vertices = regularPolygon(9, 0.5);
  expectRefused(*engine, nonagon, "9 vertices");
}

}  // namespace
#endif  // PBA_HAVE_BOX2D
