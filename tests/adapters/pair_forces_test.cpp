// SPDX-License-Identifier: MIT
// Springs (F8) and attraction (F9) in the engines: applied as external forces from the positions at the start of
// each step, in both profiles, they give the semi-implicit recurrence (docs/findings.md, §7.10); Box2D refuses.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/api/engine.h"
#include "tests/adapters/adapter_scenes.h"
#include "tests/adapters/engines_under_test.h"

namespace {

using pba::Scene;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::testing::ball;

constexpr int kSteps = 200;

/// Three particles (they never collide with each other) under gravity: a and b joined by a spring and pulled
/// together by F9, c on a spring to an anchor.
Scene coupledScene() {
  Scene s;
  s.gravity = Vec3(0.0, -9.81, 0.0);
  s.timeStep = 1.0 / 240.0;
  s.bodies = {ball("a", 0.0, Vec3(0, 0, 0)), ball("b", 0.0, Vec3(1.2, 0.3, 0)), ball("c", 0.0, Vec3(-2, 1, 0.5))};
  s.bodies[1].mass = 2.0;
  s.bodies[0].velocity = Vec3(0.5, 0.0, 0.2);
  s.springs = {pba::Spring{"a", "b", Vec3::Zero(), 30.0, 1.0}, pba::Spring{"c", "", Vec3(-2, 2, 0), 20.0, 0.8}};
  s.attractions = {pba::Attraction{"a", "b", 3.0}};
  return s;
}

/// Oracle: the semi-implicit recurrence v += (F8 + F9 + m g)/m h, x += v h, written here from docs/formulas.md.
std::vector<Vec3> expectedPositions(const Scene& s) {
  std::vector<Vec3> x, v;
  for (const pba::Body& b : s.bodies) x.push_back(b.position), v.push_back(b.velocity);
  auto pull = [](const Vec3& d, double k, double l) { return Vec3((-k * (d.norm() - l) / d.norm()) * d); };
  for (int n = 0; n < kSteps; ++n) {
    std::vector<Vec3> f(3);
    for (std::size_t i = 0; i < 3; ++i) f[i] = s.bodies[i].mass * s.gravity;
    const Vec3 d = x[1] - x[0];
    const Vec3 ab = pull(d, 30.0, 1.0) + Vec3((-3.0 * 1.0 * 2.0 / std::pow(d.norm(), 3)) * d);  // F8 + F9 on b
    f[1] += ab, f[0] -= ab;
    f[2] += pull(x[2] - Vec3(-2, 2, 0), 20.0, 0.8);
    for (std::size_t i = 0; i < 3; ++i) {
      v[i] += f[i] * (s.timeStep / s.bodies[i].mass);
      x[i] += v[i] * s.timeStep;
    }
  }
  return x;
}

class PairForceEngine : public ::testing::TestWithParam<pba::adapters::testing::EngineUnderTest> {};

// Oracle: expectedPositions, in both profiles (the Defaults do not sleep in 0.8 s).
TEST_P(PairForceEngine, BothProfilesRunTheSemiImplicitRecurrence) {
  const Scene s = coupledScene();
  const std::vector<Vec3> want = expectedPositions(s);
  const pba::adapters::testing::EngineUnderTest& e = GetParam();
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    if (profile == EngineProfile::Defaults && !e.defaultsFlyFreely) continue;  // it damps every body (Jolt)
    const std::unique_ptr<pba::Engine> engine = e.make(profile);
    ASSERT_TRUE(engine->supports(s, nullptr)) << engine->name();
    engine->load(s);
    for (int n = 0; n < kSteps; ++n) engine->step();
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LE((engine->state()[i].position - want[i]).norm(), e.pairForces.value)
          << engine->name() << " body " << i << ": " << e.pairForces.reason;
  }
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PairForceEngine);
INSTANTIATE_TEST_SUITE_P(
    Adapters, PairForceEngine,
    ::testing::ValuesIn(pba::adapters::testing::builtEngines(&pba::adapters::testing::EngineUnderTest::spheres3D)),
    pba::adapters::testing::EngineName());

#ifdef PBA_HAVE_BOX2D
// Oracle: the brief: Box2D has no F8 (b2DistanceJoint is a soft constraint) and no F9; it says so.
TEST(PairForces, Box2dRefusesWithTheReason) {
  Scene s = coupledScene();
  s.dimension = 2;
  std::string why;
  EXPECT_FALSE(pba::adapters::makeBox2dEngine(EngineProfile::Textbook, "box2d")->supports(s, &why));
  EXPECT_NE(why.find("Box2D"), std::string::npos) << why;
}
#endif

}  // namespace
