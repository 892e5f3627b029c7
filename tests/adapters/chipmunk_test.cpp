// SPDX-License-Identifier: MIT
// Chipmunk2D adapter, what only Chipmunk does: the restitution it takes (ε times the approach speed before this
// step's gravity, no threshold), the product rule of the defaults, collision slop and bias, no sleeping, double state,
// and what it refuses (docs/findings.md, Chipmunk2D). The facts it shares with other engines (free fall, damping, F11
// per pair, F18, F23, rest) are in engine_facts_test.cpp.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_CHIPMUNK
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adapters/chipmunk/chipmunk_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Body;
using pba::BodyState;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeChipmunkEngine;
using pba::adapters::testing::box2D;
using pba::adapters::testing::expectRefused;
using pba::adapters::testing::freeBoxScene;
using pba::adapters::testing::groundLine;
using pba::adapters::testing::runSteps;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;         ///< m/s^2
constexpr double kH = 1.0 / 240.0;  ///< s, the notes' step
constexpr double kSlop = 0.1;       ///< m: cpSpaceNew's collisionSlop (0.1f)

std::unique_ptr<pba::Engine> textbook() { return makeChipmunkEngine(EngineProfile::Textbook, "chipmunk"); }
std::unique_ptr<pba::Engine> defaults() { return makeChipmunkEngine(EngineProfile::Defaults, "chipmunk-defaults"); }

Body circle(const std::string& name, const Vec3& position) {
  Body b = box2D(name, Vec2::Zero(), 1.0, position);
  b.shape = Shape::Sphere;
  b.radius = 0.5;
  return b;
}

/// A circle r 0.5 whose bottom is 10 m above the ground, ε = e against it.
Scene circleDrop(double e, double dt) {
  Scene s = scene2D(dt, 3.0);
  s.bodies.push_back(circle("ball", Vec3(0.0, 10.5, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"ball", "ground", e, 0.0});
  return s;
}

/// A 1 × 1 box, g = 0, whose bottom is `depth` into the ground.
Scene sunkenBox(double depth, double dt) {
  Scene s = scene2D(dt, 1.0);
  s.gravity = Vec3::Zero();
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 - depth, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.0, 0.0});
  return s;
}

// Oracle: Chipmunk's arbiter targets -ε times the normal velocity it saw before this step's gravity, and the impulse
// cancels that gravity too: across the impact step v_after = -ε v_before exactly (cpArbiterPreStep's bounce).
TEST(ChipmunkEngine, ReboundIsEpsilonTimesTheSpeedBeforeThisStepsGravity) {
  for (double e : {0.5, 0.8}) {
    const Scene s = circleDrop(e, 1e-3);
    auto engine = textbook();
    engine->load(s);
    double before = 0.0;
    for (int n = 0; n < s.stepCount; ++n) {
      before = engine->state()[0].velocity.y();
      engine->step();
      if (engine->state()[0].velocity.y() > 0.0) break;
    }
    EXPECT_NEAR(engine->state()[0].velocity.y(), -e * before, 1e-12 * std::abs(before)) << e;
  }
}

// Oracle: Chipmunk has no restitution threshold: a circle resting at ε 0.5 is hit at -g h each step it sinks and
// bounces, so in its second second it still moves faster than g h / 2 (a threshold of that size would stop it).
TEST(ChipmunkEngine, RestingCircleKeepsBouncingWithoutAThreshold) {
  Scene s = circleDrop(0.5, kH);
  s.bodies[0].position = Vec3(0.0, 0.5, 0.0);
  auto engine = textbook();
  engine->load(s);
  double fastest = 0.0;
  for (int n = 0; n < 480; ++n) {
    engine->step();
    if (n >= 240) fastest = std::max(fastest, std::abs(engine->state()[0].velocity.y()));
  }
  EXPECT_GT(fastest, 0.5 * kG * kH);
}

// Oracle: the defaults multiply the shapes' elasticities: A (ε 0.8 on the ground) and B (0.5) meet at 0.8 · 0.5 =
// 0.4 although their pair is ε 1; the textbook's preSolve gives them 1. Equal masses: vB' = (1 + ε)/2 v, vA' = (1 -
// ε)/2 v.
TEST(ChipmunkEngine, DefaultsMultiplyTheElasticitiesTextbookTakesThePair) {
  Scene s = scene2D(kH, 1.0);
  s.gravity = Vec3::Zero();
  s.bodies = {circle("a", Vec3(-2.0, 5.0, 0.0)), circle("b", Vec3(0.0, 5.0, 0.0))};
  s.bodies[0].velocity = Vec3(2.0, 0.0, 0.0);
  s.planes.push_back(groundLine());
  s.materials = {{"a", "ground", 0.8, 0.0}, {"b", "ground", 0.5, 0.0}, {"a", "b", 1.0, 0.0}};
  for (const auto& [profile, e] : {std::pair{EngineProfile::Defaults, 0.4}, std::pair{EngineProfile::Textbook, 1.0}}) {
    auto engine = profile == EngineProfile::Defaults ? defaults() : textbook();
    runSteps(*engine, s, s.stepCount);
    const std::vector<BodyState> b = engine->state();
    EXPECT_NEAR(b[1].velocity.x(), (1.0 + e) / 2.0 * 2.0, 1e-9) << engine->name();
    EXPECT_NEAR(b[0].velocity.x(), (1.0 - e) / 2.0 * 2.0, 1e-9) << engine->name();
  }
}

// Oracle: collision slop. The defaults leave an overlap under 0.1 m as it is (no push, no speed); the textbook
// (slop 0, bias 0) removes the whole overlap in the step after it is seen, with a bias velocity that leaves v at 0.
TEST(ChipmunkEngine, DefaultsSlopLeavesAShallowOverlapTextbookRemovesIt) {
  const Scene s = sunkenBox(0.05, kH);
  auto shipped = defaults();
  EXPECT_EQ(runSteps(*shipped, s, s.stepCount).position.y(), 0.45);
  auto course = textbook();
  const BodyState after2 = runSteps(*course, s, 2);
  EXPECT_NEAR(after2.position.y(), 0.5, 1e-12);
  EXPECT_EQ(after2.velocity.y(), 0.0);
}

// Oracle: collision bias. Past the slop the defaults push out 1 - pow(bias, dt) of (depth - slop) per step, bias =
// pow(0.9, 60): at dt = 1/60 s, 10 % of the 0.1 m beyond the slop in the next step's position update.
TEST(ChipmunkEngine, DefaultsBiasPushesOutTenPercentPerSixtiethOfASecond) {
  const Scene s = sunkenBox(0.2, 1.0 / 60.0);
  auto shipped = defaults();
  const double rise = runSteps(*shipped, s, 2).position.y() - 0.3;
  EXPECT_NEAR(rise, 0.1 * (0.2 - kSlop), 1e-6);
}

// Oracle: sequential impulses over a stack of three frictionless boxes (ε 0) converge only with enough iterations:
// at the textbook's 100 the top box keeps its place (positions move with the solved velocity 0), at Chipmunk's
// default 10 it slides sideways by millimetres or more within 5 s (docs/findings.md: 2.9 cm in the defaults).
TEST(ChipmunkEngine, AStackHoldsAtTheTextbooksIterationsAndSlidesAtTheDefaults) {
  Scene s = scene2D(kH, 5.0);
  for (int i = 0; i < 3; ++i)
    s.bodies.push_back(box2D("box" + std::to_string(i), Vec2(1.0, 1.0), 1.0, Vec3(0.0, 0.5 + i, 0.0)));
  s.planes.push_back(groundLine());
  s.defaultMaterial = {"", "", 0.0, 0.0};
  auto course = textbook();
  course->load(s);
  auto shipped = defaults();
  shipped->load(s);
  for (int n = 0; n < s.stepCount; ++n) {
    course->step();
    shipped->step();
  }
  const BodyState held = course->state()[2], slid = shipped->state()[2];
  EXPECT_LE((held.position - Vec3(0.0, 2.5, 0.0)).norm(), 1e-12);
  EXPECT_GT(std::abs(slid.position.x()), 1e-3);
}

// Oracle: sleeping is off in both profiles (Chipmunk's sleepTimeThreshold is INFINITY unless set): a slow free body
// keeps its speed for 5 s.
TEST(ChipmunkEngine, NeitherProfileSleeps) {
  Scene s = freeBoxScene(kH, 5.0);
  s.bodies[0].velocity = Vec3(0.005, 0.0, 0.0);
  EXPECT_EQ(runSteps(*defaults(), s, s.stepCount).velocity.x(), 0.005);
  EXPECT_EQ(runSteps(*textbook(), s, s.stepCount).velocity.x(), 0.005);
}

// Oracle: cpFloat is a double in Debian's build: a position 1e-12 off 1 survives the load to double round-off.
TEST(ChipmunkEngine, StateIsDouble) {
  Scene s = freeBoxScene(kH, 1.0);
  s.bodies[0].position = Vec3(1.0 + 1e-12, 0.0, 0.0);
  auto engine = textbook();
  engine->load(s);
  EXPECT_NEAR(engine->state()[0].position.x() - 1.0, 1e-12, 1e-15);
}

// Oracle: what a 2D engine cannot express, each refused with its reason (and load throws).
TEST(ChipmunkEngine, SupportsRefusesWhatChipmunkCannotExpress) {
  auto engine = textbook();
  std::string why;
  EXPECT_TRUE(engine->supports(tiltedBoxDropScene(kH), &why)) << why;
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
}

}  // namespace
#endif  // PBA_HAVE_CHIPMUNK
