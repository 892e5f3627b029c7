// SPDX-License-Identifier: MIT
// Jolt adapter (npm jolt-physics, WebAssembly, run by node): the facts its tolerances rest on (docs/findings.md,
// "Jolt"): float state, semi-implicit Euler, restitution per pair (textbook) or max(e1, e2) with no bounce under
// 1 m/s (defaults), speculative contacts, sleeping, the plane a 2D box is held to, and what it refuses.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_JOLT
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adapters/jolt/jolt_engine.h"
#include "adapters/jolt/node_process.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::BodyState;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeJoltEngine;
using pba::adapters::testing::ball;
using pba::adapters::testing::box2D;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::expectRefused;
using pba::adapters::testing::headOnScene;
using pba::adapters::testing::regularPolygon;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;          ///< m/s^2
constexpr double kH = 1.0 / 240.0;   ///< s, the notes' step
constexpr double kU = 5.9604645e-8;  ///< 2^-24: float's unit round-off

std::unique_ptr<pba::Engine> textbook() { return makeJoltEngine(EngineProfile::Textbook, "jolt"); }
std::unique_ptr<pba::Engine> defaults() { return makeJoltEngine(EngineProfile::Defaults, "jolt-defaults"); }

/// Every state of body `i` from step 0 to the scene's last.
std::vector<BodyState> run(pba::Engine& engine, const Scene& s, std::size_t i = 0) {
  engine.load(s);
  std::vector<BodyState> out{engine.state()[i]};
  for (int k = 0; k < s.stepCount; ++k) {
    engine.step();
    out.push_back(engine.state()[i]);
  }
  return out;
}

bool isFloat(double x) { return static_cast<double>(static_cast<float>(x)) == x; }

/// A free ball (no plane) dropped from rest at y = 10.5 for 1 s at 1/240.
Scene freeFallScene() {
  Scene s = dropScene(1.0, kH);
  s.planes.clear();
  s.materials.clear();
  s.stepCount = 240;
  return s;
}

// Float: every coordinate Jolt's WebAssembly build returns is a float, and after 1 s the height is off the double
// semi-implicit recurrence by float rounding: above double round-off (1e-12), within n 2^-24 (X + V t) (the
// suite's bound, n = 240, X = 10.5 m, V = 9.81 m/s: 2.9e-4 m).
TEST(JoltEngine, KeepsItsStateInFloat) {
  auto engine = textbook();
  const std::vector<BodyState> states = run(*engine, freeFallScene());
  double y = 10.5, v = 0.0, worst = 0.0;
  for (std::size_t k = 1; k < states.size(); ++k) {
    v -= kG * kH;
    y += v * kH;
    worst = std::max(worst, std::abs(states[k].position.y() - y));
    EXPECT_TRUE(isFloat(states[k].position.y()) && isFloat(states[k].velocity.y())) << "step " << k;
  }
  std::printf("jolt free fall: worst |y - double recurrence| = %.3g m\n", worst);
  EXPECT_GT(worst, 1e-9);
  EXPECT_LT(worst, 240 * kU * (10.5 + 9.81 * 1.0));
}

// Semi-implicit Euler: the first step from rest moves the ball by -g h^2 (x += v_new h), not 0 (F4's x += v_old h).
TEST(JoltEngine, StepsSemiImplicitEuler) {
  auto engine = textbook();
  const std::vector<BodyState> states = run(*engine, freeFallScene());
  std::printf("jolt first step: dy = %.9g m, dv = %.9g m/s\n", states[1].position.y() - 10.5, states[1].velocity.y());
  EXPECT_NEAR(states[1].velocity.y(), -kG * kH, 4 * kU * kG * kH);
  EXPECT_NEAR(states[1].position.y() - 10.5, -kG * kH * kH, 2 * kU * 10.5);  // a float's step at 10.5 m
  EXPECT_NEAR(states[2].position.y() - 10.5, -3.0 * kG * kH * kH, 2 * kU * 10.5);
}

// Textbook: the contact listener sets each contact's restitution to the pair's ε, so a head-on hit of equal
// masses at 2 m/s with ε = 0.5 leaves a at (1 - ε) and b at (1 + ε) m/s (F14), to float rounding.
TEST(JoltEngine, TextbookRestitutionIsThePairs) {
  for (const double e : {0.0, 0.5, 1.0}) {
    auto engine = textbook();
    const Scene s = headOnScene(1.0, e);
    const BodyState a = run(*engine, s, 0).back(), b = run(*engine, s, 1).back();
    std::printf("jolt head-on e = %.1f: va = %.9g, vb = %.9g m/s\n", e, a.velocity.x(), b.velocity.x());
    EXPECT_NEAR(a.velocity.x(), 1.0 - e, 1e-5) << e;
    EXPECT_NEAR(b.velocity.x(), 1.0 + e, 1e-5) << e;
  }
}

/// Two balls closing at 2 `speed` (a at +speed from x = -2.0013, b at -speed from 0: they meet at 0.5013 / speed s,
/// both moving, so neither falls asleep first), a's first material ea and b's eb (with a plane they never reach),
/// the pair's eab; 2 s at 1/240.
Scene mixedHeadOn(double speed, double ea, double eb, double eab) {
  Scene s = headOnScene(1.0, eab);
  s.stepCount = 480;
  s.bodies[0].velocity = Vec3(speed, 0.0, 0.0);
  s.bodies[1].velocity = Vec3(-speed, 0.0, 0.0);
  s.planes.push_back({"far", Vec3(0.0, -100.0, 0.0), Vec3::UnitY()});
  s.materials.insert(s.materials.begin(), {{"a", "far", ea, 0.0}, {"b", "far", eb, 0.0}});
  return s;
}

/// The separation speed after the hit over the approach speed before it (vb - va over va - vb).
double bounceRatio(pba::Engine& engine, const Scene& s) {
  const std::vector<BodyState> a = run(engine, s, 0), b = run(engine, s, 1);
  for (std::size_t k = 1; k < a.size(); ++k)
    if (b[k].velocity.x() - a[k].velocity.x() >= 0.0)
      return (b[k].velocity.x() - a[k].velocity.x()) / (a[k - 1].velocity.x() - b[k - 1].velocity.x());
  return -1.0;
}

// Defaults: a body has one restitution (the adapter gives it its first material's ε) and Jolt combines a pair's
// as max(e1, e2) (PhysicsSystem's default combine function): a (0.9) on b (0.1) bounces with 0.9, not the pair's
// 0.5 nor the product 0.09; the textbook's listener gives the pair's 0.5.
TEST(JoltEngine, DefaultsCombineRestitutionAsTheMax) {
  const Scene s = mixedHeadOn(1.0, 0.9, 0.1, 0.5);
  auto shipped = defaults();
  const double shippedRatio = bounceRatio(*shipped, s);
  auto taught = textbook();
  const double taughtRatio = bounceRatio(*taught, s);
  std::printf("jolt head-on 0.9 on 0.1, pair 0.5: ratio %.7g (defaults), %.7g (textbook)\n", shippedRatio, taughtRatio);
  EXPECT_NEAR(shippedRatio, 0.9, 1e-3);  // the damping of 0.05/s takes 2e-4 per step
  EXPECT_NEAR(taughtRatio, 0.5, 1e-6);
}

// Defaults: no restitution under mMinVelocityForRestitution = 1 m/s: closing at 0.8 m/s with ε = 1 the balls
// stop each other (ratio 0); the textbook (threshold 0) bounces them back with ε = 1.
TEST(JoltEngine, DefaultsGiveNoBounceUnderOneMetrePerSecond) {
  const Scene s = mixedHeadOn(0.4, 1.0, 1.0, 1.0);
  auto shipped = defaults();
  const double shippedRatio = bounceRatio(*shipped, s);
  auto taught = textbook();
  const double taughtRatio = bounceRatio(*taught, s);
  std::printf("jolt head-on at 0.8 m/s, e = 1: ratio %.7g (defaults), %.7g (textbook)\n", shippedRatio, taughtRatio);
  EXPECT_NEAR(shippedRatio, 0.0, 1e-6);
  EXPECT_NEAR(taughtRatio, 1.0, 1e-6);
}

/// A ball (r 0.5) resting on the ground, `seconds` long at 1/240, ε = e.
Scene restingBall(double seconds, double e) {
  Scene s = dropScene(e, kH);
  s.bodies[0].position = Vec3(0.0, 0.5, 0.0);
  s.stepCount = static_cast<int>(std::lround(seconds / kH));
  return s;
}

// At rest. Defaults: the body falls asleep (below 0.03 m/s for mTimeBeforeSleep = 0.5 s) and its velocity is then
// exactly 0. Textbook: no sleeping, but a contact 1e-5 m ahead holds a touching ball still: it stays at r to float
// rounding (with the distance 0 and Jolt's body-pair cache it sank g h^2 and more, found only every few steps).
TEST(JoltEngine, WhatAtRestMeans) {
  auto shipped = defaults();
  const std::vector<BodyState> slept = run(*shipped, restingBall(2.0, 0.0));
  std::printf("jolt-defaults resting: y = %.9g, vy = %.9g\n", slept.back().position.y(), slept.back().velocity.y());
  EXPECT_EQ(slept.back().velocity.y(), 0.0);
  EXPECT_NEAR(slept.back().position.y(), 0.5, 0.02);  // within the slop
  auto taught = textbook();
  double farthest = 0.0, fastest = 0.0;
  for (const BodyState& b : run(*taught, restingBall(2.0, 0.0))) {
    farthest = std::max(farthest, std::abs(b.position.y() - 0.5));
    fastest = std::max(fastest, std::abs(b.velocity.y()));
  }
  std::printf("jolt resting: farthest |y - r| = %.3g m, fastest |vy| = %.3g m/s\n", farthest, fastest);
  EXPECT_LE(farthest, 2 * kU * 0.5);
  EXPECT_LE(fastest, 4 * kU * kG * kH);
}

// Defaults: speculative contacts (0.02 m) solve the impact before the ball reaches the ground, so its bottom never
// goes below 0 at the first impact (14 m/s); the textbook (distance 0) finds it after the step that crossed.
TEST(JoltEngine, DefaultsSolveContactsAheadOfTouching) {
  Scene s = dropScene(0.8, kH);
  s.stepCount = static_cast<int>(std::lround(2.0 / kH));
  auto lowestBottom = [&](pba::Engine& engine) {
    double lowest = 1.0;
    for (const BodyState& b : run(engine, s)) lowest = std::min(lowest, b.position.y() - 0.5);
    return lowest;
  };
  auto shipped = defaults();
  auto taught = textbook();
  const double ahead = lowestBottom(*shipped), after = lowestBottom(*taught);
  std::printf("jolt first impact: lowest bottom %.6g m (defaults), %.6g m (textbook)\n", ahead, after);
  EXPECT_GE(ahead, -1e-6);
  EXPECT_LT(after, -1e-3);
  EXPECT_GT(after, -14.0 * kH);  // at most one step of travel deep
}

// A 2D box is held to the x-y plane (EAllowedDOFs Plane2D): its tilted drop never leaves z = 0.
TEST(JoltEngine, HoldsABoxToThePlane) {
  Scene s = tiltedBoxDropScene(kH);
  s.stepCount = 480;
  auto engine = textbook();
  for (const BodyState& b : run(*engine, s)) EXPECT_EQ(b.position.z(), 0.0);
}

// The adapter computes the scene's step_count steps in load(); stepping on runs the scene again twice as long, and
// Jolt being deterministic, the states already seen are the same to the bit.
TEST(JoltEngine, SteppingPastTheSceneRunsItLonger) {
  Scene s = freeFallScene();
  s.stepCount = 10;
  auto engine = textbook();
  engine->load(s);
  std::vector<BodyState> states;
  for (int k = 0; k < 25; ++k) {
    engine->step();
    states.push_back(engine->state()[0]);
  }
  auto longer = textbook();
  s.stepCount = 25;
  longer->load(s);
  for (int k = 0; k < 25; ++k) {
    longer->step();
    EXPECT_EQ(longer->state()[0].position.y(), states[k].position.y()) << k;
  }
}

TEST(JoltEngine, RefusesPolygonsAndParticlesMixedWithSpheresOnStatics) {
  Scene polygon = scene2D(kH, 1.0);
  polygon.bodies.push_back(box2D("hexagon", Vec2(1.0, 1.0), 1.0, Vec3::Zero()));
  polygon.bodies[0].shape = Shape::Polygon;
  polygon.bodies[0].vertices = regularPolygon(6, 0.5);
  auto engine = textbook();
  expectRefused(*engine, polygon, "polygon");
  Scene mixed = dropScene(0.5, kH);
  mixed.bodies.push_back(ball("dot", 0.0, Vec3(3.0, 5.0, 0.0)));
  expectRefused(*engine, mixed, "particles and spheres");
}

/// Every state of every body of a run of `s`.
std::vector<BodyState> allStates(pba::Engine& engine, const Scene& s) {
  engine.load(s);
  std::vector<BodyState> out = engine.state();
  for (int k = 0; k < s.stepCount; ++k) {
    engine.step();
    for (const BodyState& b : engine.state()) out.push_back(b);
  }
  return out;
}

void expectSameStates(const std::vector<BodyState>& a, const std::vector<BodyState>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].position, b[k].position) << what << ", state " << k;
    ASSERT_EQ(a[k].velocity, b[k].velocity) << what << ", state " << k;
    ASSERT_EQ(a[k].angle, b[k].angle) << what << ", state " << k;
  }
}

// One server runs scene after scene in one WebAssembly instance: a scene run in a fresh server, in the same server
// after other scenes (both profiles), and in another server after that one was stopped (a parent stops a slot's
// server when its worker died) gives the same states bit for bit.
TEST(JoltServer, AServerUsedBeforeGivesTheStatesOfAFreshOne) {
  constexpr std::size_t kSlot = 7;
  pba::adapters::startJoltServer(kSlot);
  pba::adapters::useJoltServer(kSlot);
  const Scene scene = headOnScene(2.0, 0.8);
  const std::vector<BodyState> fresh = allStates(*textbook(), scene);
  allStates(*defaults(), dropScene(0.5, kH));
  allStates(*textbook(), tiltedBoxDropScene(kH));
  expectSameStates(fresh, allStates(*textbook(), scene), "after other scenes in the same server");
  pba::adapters::stopJoltServer(kSlot);  // the next run goes to this process's own server
  expectSameStates(fresh, allStates(*textbook(), scene), "in a new server after the slot's was stopped");
  pba::adapters::useJoltServer(kSlot + 1);  // no such slot: this process's own server from here on
}

// The answers a ServerProcess takes, and those it refuses (a server that is not one fails its run, with its message).
TEST(JoltServer, ReadsAnAnswerAndRefusesWhatIsNotOne) {
  using pba::adapters::ServerProcess;
  const auto shell = [](const std::string& script) { return std::vector<std::string>{"/bin/sh", "-c", script}; };
  ServerProcess server;
  server.start(shell("read line; printf 'ok 3\\nabcunsupported 2 retiring\\nno'; exec sleep 5"));
  pba::adapters::ServerAnswer a = server.ask("textbook 0", "");
  EXPECT_EQ(a.status, "ok");
  EXPECT_EQ(a.bytes, "abc");
  EXPECT_FALSE(a.retiring);
  a = server.ask("textbook 0", "");
  EXPECT_EQ(a.status, "unsupported");
  EXPECT_EQ(a.bytes, "no");
  EXPECT_TRUE(a.retiring);
  EXPECT_FALSE(server.usable());  // it said it exits: stopped here
  const auto failure = [&](const std::string& script) {
    server.start(shell("read line; " + script));  // it answers the request (it has not exited before it)
    try {
      server.ask("textbook 0", "");
    } catch (const std::runtime_error& e) {
      EXPECT_FALSE(server.usable());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(failure("echo nonsense"), "the server answered 'nonsense', not '<status> <n>'");
  EXPECT_EQ(failure("echo 'ok 2 later'"), "the server answered 'ok 2 later', not '<status> <n>'");
  EXPECT_EQ(failure("echo oops >&2; exit 3"), "the server exited before it answered: oops\n");
  EXPECT_EQ(failure("printf 'ok 10\\nabc'"), "the server exited before it answered");
  server.start(shell("echo gone >&2"));
  while (server.usable()) {}  // until it has exited
  try {
    server.ask("textbook 0", "");
    ADD_FAILURE() << "a server that exited answered";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "the server is not running: gone\n");
  }
}

}  // namespace
#endif  // PBA_HAVE_JOLT
