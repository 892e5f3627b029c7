// SPDX-License-Identifier: MIT
// Facts several engines share, each written once over the built engines (engines_under_test.h): free fall (F6),
// damping (F7), the bouncing ball and pairs of restitution (F11), impulses between spheres (F14), static spheres
// and triangles (F10), rest (F10, F12), point forces (F18, F20), free spin (F21), the corner impact (F23), and the
// profile contract. Per-engine bounds are data, with their reasons; facts of one engine are in its own file.
// GCC 12 at -O1 (the asan preset) warns "may be used uninitialized" inside <regex>'s own std::function moves, a false
// positive that -Werror would make fatal; the warning is off for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "tests/adapters/adapter_scenes.h"
#include "tests/adapters/engines_under_test.h"

namespace pba::adapters::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTilt = 0.5235987755982988;  ///< rad: 30°, the tilted triangle
constexpr double kSettleTime = 5.0;           ///< s: box_settle duration
constexpr double kImpulse = 1e-6;             ///< m/s: two-body impulses (docs/findings.md)
constexpr double kMomentum = 1e-12;           ///< kg·m/s: momentum (docs/findings.md)

/// One body of mass 1 at `position`, g = 0 unless set: a ball r 0.5 in 3D for the engines that run spheres, a 1 × 1
/// box in the xy plane for Box2D (I = 1/6), stepped at 1/240 for `seconds`.
Scene oneBodyScene(const EngineUnderTest& e, const Vec3& position, double seconds) {
  Scene s = scene2D(kH, seconds);
  s.gravity = Vec3::Zero();
  if (e.spheres3D) {
    s.dimension = 3;
    s.bodies.push_back(ball("body", 0.5, position));
  } else {
    s.bodies.push_back(box2D("body", Vec2(1.0, 1.0), 1.0, position));
  }
  return s;
}

/// `s` in the engine's dimension: 3, or the xy plane for an engine without 3D spheres (Box2D's circles).
Scene inDimension(const EngineUnderTest& e, Scene s) {
  s.dimension = e.spheres3D ? 3 : 2;
  return s;
}

class EveryEngine : public ::testing::TestWithParam<EngineUnderTest> {};
class SphereEngine : public ::testing::TestWithParam<EngineUnderTest> {};
class PlanarEngine : public ::testing::TestWithParam<EngineUnderTest> {};

// Oracle: the double semi-implicit recurrence v -= g h; y += v h (explicit y += v h; v -= g h for an engine that
// moves positions first), at every step of 1 s (docs/findings.md), in both profiles; nothing moves sideways.
TEST_P(EveryEngine, FreeFallMatchesSemiImplicitRecurrence) {
  const EngineUnderTest& e = GetParam();
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    if (profile == EngineProfile::Defaults && !e.defaultsFlyFreely) continue;  // it damps every body (Jolt)
    Scene s = oneBodyScene(e, Vec3(0.0, 10.5, 0.0), 1.0);
    s.gravity = Vec3(0.0, -kG, 0.0);
    auto engine = e.make(profile);
    engine->load(s);
    double y = 10.5, v = 0.0;
    for (int n = 0; n < s.stepCount; ++n) {
      engine->step();
      if (e.positionsFirst) y += v * kH;  // explicit Euler: the position moves with the old velocity
      v -= kG * kH;
      if (!e.positionsFirst) y += v * kH;
      ASSERT_NEAR(engine->state()[0].position.y(), y, e.freeFall.value)
          << engine->name() << " step " << n << ": " << e.freeFall.reason;
    }
    const BodyState b = engine->state()[0];
    EXPECT_NEAR(b.velocity.y(), v, e.freeFallSpeed.value) << engine->name() << ": " << e.freeFallSpeed.reason;
    EXPECT_EQ(b.position.x(), 0.0) << engine->name();
  }
}

// The notes' printed value of the damping oracle below, to its last digit (docs/findings.md: 3.674959 in all engines).
TEST(DampingOracle, IsTheNotesValue) { EXPECT_NEAR(10.0 * std::pow(1.0 - 0.5 * kH, 480), 3.674959, 5e-7); }

/// Velocity after 2 s at 1/240 from 10 m/s with k = 0.5, m = 1, g = 0 in `profile`, in m/s.
double dampedVelocity(const EngineUnderTest& e, EngineProfile profile) {
  Scene s = oneBodyScene(e, Vec3::Zero(), 2.0);
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"body", 0.5});
  auto engine = e.make(profile);
  return runSteps(*engine, s, s.stepCount).velocity.x();
}

// Oracle: F7 applied as a force each step gives the discrete product v0 (1 - k h/m)^N.
TEST_P(EveryEngine, TextbookDampingForceMatchesDiscreteProduct) {
  const EngineUnderTest& e = GetParam();
  const double expected = 10.0 * std::pow(1.0 - 0.5 * kH, 480);
  EXPECT_NEAR(dampedVelocity(e, EngineProfile::Textbook), expected, e.dampingRel.value * expected)
      << e.dampingRel.reason;
}

// Oracle: each engine's own damping law, which is not F7 in every engine (the law is the data).
TEST_P(EveryEngine, DefaultsDampingIsTheEnginesOwnLaw) {
  const EngineUnderTest& e = GetParam();
  const double expected = e.defaultsDamped();
  EXPECT_NEAR(dampedVelocity(e, EngineProfile::Defaults), expected, e.defaultsDampingRel.value * expected)
      << e.defaultsDampingLaw;
}

// Oracle: F11, a ball dropped from 10 m bounces to e² h0 (6.4 m at ε 0.8), and two balls side by side on one
// ground with ε 0.8 and 0.5 to 6.4 m and 2.5 m (Bullet factors them through its product rule, Box2D sets them in
// its PreSolve listener, ODE in its near callback), within v_imp·dt (restitution after gravity, docs/findings.md) and
// the engine's slack.
TEST_P(EveryEngine, TextbookGivesEachPairItsRestitution) {
  const EngineUnderTest& e = GetParam();
  const double dt = 1e-3;
  const double slack = std::sqrt(2.0 * kG * 10.0) * dt + e.apexSlack.value;
  auto engine = e.make(EngineProfile::Textbook);
  Scene s = inDimension(e, dropScene(0.8, dt));
  EXPECT_NEAR(firstApex(*engine, s), 6.4, slack) << e.apexSlack.reason;
  s.bodies.push_back(ball("other", 0.5, Vec3(3.0, 10.5, 0.0)));
  s.materials.push_back({"other", "ground", 0.5, 0.0});
  EXPECT_NEAR(firstApex(*engine, s, 0), 6.4, slack) << e.apexSlack.reason;
  EXPECT_NEAR(firstApex(*engine, s, 1), 2.5, slack) << e.apexSlack.reason;
}

// Oracle: the profile contract: the names, and one line naming the stepping (and what else each engine records).
TEST_P(EveryEngine, SettingsNameTheStepping) {
  const EngineUnderTest& e = GetParam();
  auto textbook = e.make(EngineProfile::Textbook);
  auto defaults = e.make(EngineProfile::Defaults);
  EXPECT_EQ(textbook->name(), e.profile);
  EXPECT_EQ(defaults->name(), std::string(e.profile) + "-defaults");
  for (const std::string& fact : e.textbookSettings)
    EXPECT_NE(textbook->settings().find(fact), std::string::npos) << fact << " in " << textbook->settings();
  for (const std::string& fact : e.defaultsSettings)
    EXPECT_NE(defaults->settings().find(fact), std::string::npos) << fact << " in " << defaults->settings();
  for (const Engine* engine : {textbook.get(), defaults.get()})
    EXPECT_EQ(engine->settings().find('\n'), std::string::npos) << engine->name();
}

// Oracle: F14 head-on, vA' = (1 - e mB)/(1 + mB) v and vB' = (1 + e)/(1 + mB) v for v = 2 (docs/findings.md); momentum.
TEST_P(SphereEngine, SphereSphereHeadOnMatchesRestitution) {
  for (double massB : {1.0, 3.0}) {
    for (double e : {1.0, 0.5}) {
      auto engine = GetParam().make(EngineProfile::Textbook);
      engine->load(headOnScene(massB, e));
      for (int n = 0; n < 240; ++n) engine->step();
      const std::vector<BodyState> b = engine->state();
      EXPECT_NEAR(b[0].velocity.x(), (1.0 - e * massB) / (1.0 + massB) * 2.0, kImpulse) << massB << " " << e;
      EXPECT_NEAR(b[1].velocity.x(), (1.0 + e) / (1.0 + massB) * 2.0, kImpulse) << massB << " " << e;
      EXPECT_NEAR(b[0].velocity.x() + massB * b[1].velocity.x(), 2.0, kMomentum) << massB << " " << e;
    }
  }
}

// Oracle: F10/F11 at ε = 1 against a fixed sphere, head-on: the particle's velocity is reversed.
TEST_P(SphereEngine, ParticleBouncesBackFromStaticSphere) {
  auto engine = GetParam().make(EngineProfile::Textbook);
  const Scene s = particleOnStaticSphereScene();
  EXPECT_LE((runSteps(*engine, s, s.stepCount).velocity - Vec3(-2.0, 0.0, 0.0)).norm(), kImpulse);
}

// Oracle: a triangle lying flat is the plane y = 0 for a ball inside it: apex e² h0 = 6.4 m (docs/findings.md).
// An engine without triangles (noTriangles) must refuse the scene with its reason instead.
TEST_P(SphereEngine, FlatTriangleBouncesLikeThePlane) {
  const EngineUnderTest& e = GetParam();
  const double dt = 1e-3;
  auto engine = e.make(EngineProfile::Textbook);
  if (e.noTriangles) return expectRefused(*engine, triangleDropScene(0.0, 0.8, dt), e.noTriangles);
  EXPECT_NEAR(firstApex(*engine, triangleDropScene(0.0, 0.8, dt)), 6.4,
              std::sqrt(2.0 * kG * 10.0) * dt + e.apexSlack.value)
      << e.apexSlack.reason;
}

// Oracle: F11 at ε = 1, μ = 0 mirrors the velocity about the normal. The impulse uses the velocity of the step
// before (docs/findings.md), and the bounce step adds g dt of gravity after it: at most asin(g dt / v) of angle.
TEST_P(SphereEngine, TiltedTriangleReflectsAboutItsNormal) {
  const Scene s = triangleDropScene(kTilt, 1.0, kH);
  const Vec3 n = s.triangles[0].normal();
  auto engine = GetParam().make(EngineProfile::Textbook);
  if (GetParam().noTriangles) return expectRefused(*engine, s, GetParam().noTriangles);
  const Rebound r = firstRebound(*engine, s, n);
  ASSERT_GT(r.after.dot(n), 0.0);
  EXPECT_LE(reflectionAngleError(r, n), std::asin(kG * s.timeStep / r.before.norm()));
}

// Oracle: a box of planes holds what falls into it (200 spheres at ε 0.5: ODE's textbook steps with QuickStep).
TEST_P(SphereEngine, BoxSettleKeepsEveryBodyInside) {
  const Scene s = boxScene(200, 0.5);
  auto engine = GetParam().make(EngineProfile::Textbook);
  if (GetParam().noPiles) return expectRefused(*engine, s, GetParam().noPiles);
  engine->load(s);
  for (int n = 0; n * s.timeStep < kSettleTime; ++n) engine->step();
  EXPECT_EQ(countOutside(s, engine->state()), 0);
}

// Oracle: F10 for a particle is its centre on the plane; a sphere rests at its radius (docs/findings.md).
TEST_P(SphereEngine, ParticleAndSphereRestOnThePlane) {
  const EngineUnderTest& e = GetParam();
  Scene s = dropScene(0.0, kH);
  s.bodies[0].position = Vec3(-2.0, 1.0, 0.0);
  s.bodies.push_back(ball("dot", 0.0, Vec3(2.0, 1.0, 0.0)));
  s.materials.push_back({"dot", "ground", 0.0, 0.0});
  s.materials.push_back({"ball", "dot", 0.0, 0.0});  // Bullet's product rule needs ε = 0 · 0 here
  std::vector<Scene> scenes = {s};
  if (!e.mixesParticlesAndSpheres) {  // one scene each, the dot alone in the second
    scenes = {s, s};
    scenes[0].bodies.pop_back();
    scenes[1].bodies.erase(scenes[1].bodies.begin());
  }
  std::vector<double> heights;
  for (const Scene& one : scenes) {
    auto engine = e.make(EngineProfile::Textbook);
    engine->load(one);
    for (int n = 0; n < 480; ++n) engine->step();
    for (const BodyState& b : engine->state()) heights.push_back(b.position.y());
  }
  ASSERT_EQ(heights.size(), 2u);
  EXPECT_NEAR(heights[0], 0.5, e.restHeight.value) << e.restHeight.reason;
  EXPECT_NEAR(heights[1], 0.0, e.restHeight.value) << e.restHeight.reason;
}

// Oracle: an engine as shipped does not give the course's bounce: its first apex is short of 6.4 m by more than the
// engine's defaultsApexShort (1 m for Bullet and ODE).
TEST_P(SphereEngine, DefaultsFirstApexFallsFarShort) {
  const EngineUnderTest& e = GetParam();
  auto engine = e.make(EngineProfile::Defaults);
  EXPECT_LT(firstApex(*engine, dropScene(0.8, 1e-3)), 6.4 - e.defaultsApexShort.value)
      << e.defaultsApexReason << "; " << e.defaultsApexShort.reason;
}

// Oracle: ε per pair: a ball between two planes of different ε, and a box of 200 spheres at one ε, are expressible.
TEST_P(SphereEngine, SupportsRestitutionPerPlane) {
  auto engine = GetParam().make(EngineProfile::Textbook);
  std::string why;
  EXPECT_TRUE(engine->supports(dropScene(0.8, 1e-3), &why)) << why;
  Scene s = dropScene(0.8, 1e-3);
  s.planes.push_back({"wall", Vec3(5.0, 0.0, 0.0), -Vec3::UnitX()});
  s.materials.push_back({"ball", "wall", 0.5, 0.0});
  EXPECT_TRUE(engine->supports(s, &why)) << why;
  EXPECT_EQ(engine->supports(boxScene(200, 0.5), &why), GetParam().noPiles == nullptr) << why;
  if (GetParam().noPiles) why.clear();
  EXPECT_TRUE(why.empty()) << why;
}

// Oracle: torque-free rotation (F21 with constant ω): ω is never touched, and the angle advances by ω h per step,
// carried past ±π (it reaches 20.3 rad): in double against θ0 + ω t, in float against the float recurrence.
TEST_P(PlanarEngine, FreeSpinKeepsOmegaAndTurnsByOmegaH) {
  const EngineUnderTest& e = GetParam();
  Scene s = freeBoxScene(kH, 10.0);
  s.bodies[0].angle = 0.3;
  s.bodies[0].angularVelocity = 2.0;
  auto engine = e.make(EngineProfile::Textbook);
  engine->load(s);
  float floatAngle = 0.3f;
  for (int n = 1; n <= s.stepCount; ++n) {
    engine->step();
    floatAngle += static_cast<float>(kH) * 2.0f;
    const double expected = e.floatState ? static_cast<double>(floatAngle) : 0.3 + 2.0 * n * kH;
    const BodyState b = engine->state()[0];
    ASSERT_EQ(b.angularVelocity, 2.0) << "step " << n;
    ASSERT_NEAR(b.angle, expected, e.spinAngle.value) << "step " << n << ": " << e.spinAngle.reason;
  }
}

// Oracle: F23 for the lowest corner of the tilted box hitting y = 0 at ε 0.5: ω = -9.2471 rad/s just after the
// impact (docs/findings.md).
TEST_P(PlanarEngine, TiltedDropSpinsAsTheCornerImpactSays) {
  const EngineUnderTest& e = GetParam();
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = e.make(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n < s.stepCount; ++n) {
    engine->step();
    const BodyState b = engine->state()[0];
    if (b.velocity.y() <= 0.0) continue;  // the first step that moves up is the impact's
    EXPECT_NEAR(b.angularVelocity, -9.2471, e.impactRel.value * 9.2471) << e.impactRel.reason;
    return;
  }
  FAIL() << "the box never bounced";
}

// Oracle: at rest the tilted box lies on a side (θ a multiple of π/2), its centre half its side above the ground
// within the engine's band (skin, sinking), nearly still.
TEST_P(PlanarEngine, TiltedDropComesToLieFlat) {
  const EngineUnderTest& e = GetParam();
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = e.make(EngineProfile::Textbook);
  const BodyState b = runSteps(*engine, s, s.stepCount);
  const double quarter = b.angle / (0.5 * kPi);
  EXPECT_NEAR(quarter, std::round(quarter), e.restTilt.value / (0.5 * kPi)) << b.angle << ": " << e.restTilt.reason;
  EXPECT_GE(b.position.y(), e.restLow.value) << e.restLow.reason;
  EXPECT_LE(b.position.y(), e.restHigh.value) << e.restHigh.reason;
  EXPECT_LE(b.velocity.norm(), e.restSpeed.value) << e.restSpeed.reason;
  EXPECT_LE(std::abs(b.angularVelocity), e.restSpin.value) << e.restSpin.reason;
}

// Oracle: F18 and F20, ω = τ h / I = (0.5 · 1) h / (1/6) and v = F h / m after one step of (0, 1) N at (0.5, 0).
TEST_P(PlanarEngine, PointForceGivesTorqueOverInertia) {
  const EngineUnderTest& e = GetParam();
  Scene s = freeBoxScene(kH, 1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0)});
  auto engine = e.make(EngineProfile::Textbook);
  const BodyState b = runSteps(*engine, s, 1);
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, e.forceRel.value * 0.5 * kH * 6.0) << e.forceRel.reason;
  EXPECT_NEAR(b.velocity.y(), kH, e.forceRel.value * kH) << e.forceRel.reason;
}

// Oracle: a body-frame force turns with the body: at θ = π/2, (0, 1) at (0.5, 0) is (-1, 0) at (0, 0.5), so
// v = (-h, 0) and the moment (0, 0.5) × (-1, 0) = +0.5 gives the same ω as unturned.
TEST_P(PlanarEngine, BodyFrameForceTurnsWithTheBody) {
  const EngineUnderTest& e = GetParam();
  Scene s = freeBoxScene(kH, 1.0);
  s.bodies[0].angle = 0.5 * kPi;
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), ForceFrame::Body});
  auto engine = e.make(EngineProfile::Textbook);
  const BodyState b = runSteps(*engine, s, 1);
  EXPECT_NEAR(b.velocity.x(), -kH, e.forceRel.value * kH) << e.forceRel.reason;
  EXPECT_NEAR(b.velocity.y(), 0.0, e.forceRel.value * kH) << e.forceRel.reason;
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, e.forceRel.value * 0.5 * kH * 6.0) << e.forceRel.reason;
}

// Oracle: `until` = h/2 ends the force after the first step (it starts at 0 < h/2, the second at h), and the
// engine clears its forces after each step, so the second step adds no spin.
TEST_P(PlanarEngine, PointForceStopsAtItsEndTime) {
  Scene s = freeBoxScene(kH, 1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), ForceFrame::World, 0.5 * kH});
  auto engine = GetParam().make(EngineProfile::Textbook);
  engine->load(s);
  engine->step();
  const double once = engine->state()[0].angularVelocity;
  engine->step();
  EXPECT_GT(once, 0.0);
  EXPECT_EQ(engine->state()[0].angularVelocity, once);
}

// The engines' own files hold what only that engine does: a test name in two of them is one fact written twice,
// which drifts (as the corner impact did, F27 in one file and F23 in the other); it belongs here, once.
TEST(EngineFacts, NoTestNameInTwoEngineFiles) {
  std::map<std::string, std::string> fileOf;  // test name -> the first engine file that has it
  const std::regex test(R"(TEST\(\w+, (\w+)\))");
  for (const char* file : {"box2d_test.cpp", "bullet_test.cpp", "ode_test.cpp", "chipmunk_test.cpp"}) {
    std::ifstream in(std::string(PBA_ADAPTER_TESTS_DIR) + "/" + file);
    ASSERT_TRUE(in) << file;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto m = std::sregex_iterator(text.begin(), text.end(), test); m != std::sregex_iterator(); ++m) {
      const auto [at, fresh] = fileOf.emplace((*m)[1].str(), file);
      EXPECT_TRUE(fresh) << (*m)[1] << " is in " << at->second << " and " << file;
    }
  }
  EXPECT_GT(fileOf.size(), 10u);  // the files were read
}

// An adapter that is not built leaves its lists short; a list may then be empty, which is not an error.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EveryEngine);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SphereEngine);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PlanarEngine);
INSTANTIATE_TEST_SUITE_P(Adapters, EveryEngine, ::testing::ValuesIn(builtEngines()), EngineName());
INSTANTIATE_TEST_SUITE_P(Adapters, SphereEngine, ::testing::ValuesIn(builtEngines(&EngineUnderTest::spheres3D)),
                         EngineName());
INSTANTIATE_TEST_SUITE_P(Adapters, PlanarEngine, ::testing::ValuesIn(builtEngines(&EngineUnderTest::planar)),
                         EngineName());

}  // namespace
}  // namespace pba::adapters::testing
