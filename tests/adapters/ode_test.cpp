// SPDX-License-Identifier: MIT
// ODE adapter, what only ODE does: the soft contact of its shipped CFM, its choice of stepper, its global random
// generator, and its refusal of boxes (docs/findings.md). The facts ODE shares with other engines (free fall,
// damping, F10, F11, F14, rest) are in engine_facts_test.cpp.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_ODE
#include <string>
#include <vector>

#include "adapters/ode/ode_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Scene;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeOdeEngine;
using pba::adapters::testing::boxScene;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;          ///< m/s^2
constexpr double kSpringRel = 1e-6;  ///< relative: QuickStep rest depth (measured 4e-11 here)

// Oracle: ODE's spring reading of ERP and CFM, k_p = ERP/(h CFM), so a resting body sinks m g h CFM / ERP
// (4.905e-4 m here with soft_cfm 0.01, ERP 0.2, h 1/1000).
TEST(OdeEngine, DefaultsRestDepthIsSoftCfmSpring) {
  Scene s = dropScene(0.0, 1e-3);
  s.bodies[0].position = Vec3(0.0, 1.0, 0.0);
  auto engine = makeOdeEngine(EngineProfile::Defaults, "ode-defaults");
  engine->load(s);
  for (int n = 0; n < 2000; ++n) engine->step();
  const double depth = 1.0 * kG * s.timeStep * 0.01 / 0.2;
  EXPECT_NEAR(0.5 - engine->state()[0].position.y(), depth, kSpringRel * depth);
}

// Oracle: the textbook stepper rule, dWorldStep up to 20 dynamic bodies and dWorldQuickStep above, as reported.
TEST(OdeEngine, SettingsReportThisScenesStepper) {
  auto engine = makeOdeEngine(EngineProfile::Textbook, "ode");
  engine->load(dropScene(0.8, 1e-3));
  EXPECT_NE(engine->settings().find("this scene (1 dynamic bodies): dWorldStep(w,dt)"), std::string::npos)
      << engine->settings();
  engine->load(boxScene(200, 0.5));
  EXPECT_NE(engine->settings().find("this scene (200 dynamic bodies): dWorldQuickStep(w,dt)"), std::string::npos)
      << engine->settings();
  EXPECT_EQ(engine->settings().find('\n'), std::string::npos);
}

// Oracle: the shared shape check accepts boxes only when asked (Bullet); ODE, which calls it without, refuses them.
TEST(OdeEngine, KeepsRefusingBoxes) {
  std::string why;
  EXPECT_FALSE(makeOdeEngine(EngineProfile::Textbook, "ode")->supports(tiltedBoxDropScene(1.0 / 240.0), &why));
}

// The states of a box of 200 spheres after 150 steps, once they touch (QuickStep, which shuffles its constraints).
std::vector<pba::BodyState> settleStates() {
  const Scene s = boxScene(200, 0.5);
  auto engine = makeOdeEngine(EngineProfile::Textbook, "ode");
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
#endif  // PBA_HAVE_ODE
