// SPDX-License-Identifier: MIT
// DART adapter, what only DART does: its fixed bounce threshold, its penetration push-out (ERP, capped), its LCP
// rule, no sleeping, and its refusal of triangles and of pair frictions a min rule cannot give (docs/findings.md,
// DART). The facts DART shares with other engines (free fall, damping, F10, F11, F14, rest) are in
// engine_facts_test.cpp.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_DART
#include <string>

#include "adapters/dart/dart_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Scene;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeDartEngine;
using pba::adapters::testing::boxScene;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::expectRefused;
using pba::adapters::testing::runSteps;
using pba::adapters::testing::triangleDropScene;

constexpr double kG = 9.81;       ///< m/s^2
constexpr double kMaxErv = 1e-3;  ///< m/s: DART's most penetration-correction velocity (ContactConstraint.cpp)

/// The ball of dropScene at ε `e`, g = 0, starting 0.1 mm above the plane at `speed` towards it; its normal
/// velocity after 100 steps of 1 ms.
double reboundSpeed(double e, double speed) {
  Scene s = dropScene(e, 1e-3);
  s.gravity = Vec3::Zero();
  s.bodies[0].position = Vec3(0.0, 0.5 + 1e-4, 0.0);
  s.bodies[0].velocity = Vec3(0.0, -speed, 0.0);
  auto engine = makeDartEngine(EngineProfile::Textbook, "dart");
  return runSteps(*engine, s, 100).velocity.y();
}

// Oracle: DART bounces only when e v_in > 0.1 m/s (DART_BOUNCING_VELOCITY_THRESHOLD, a constant): at ε 0.5, an
// impact at 0.25 m/s leaves at 0.125 m/s (F11), one at 0.15 m/s (e v_in = 0.075) does not bounce; it leaves only at
// ERP's push-out, under kMaxErv.
TEST(DartEngine, BouncesOnlyAboveTheFixedThreshold) {
  EXPECT_NEAR(reboundSpeed(0.5, 0.25), 0.125, 1e-8);
  EXPECT_NEAR(reboundSpeed(0.5, 1.0), 0.5, 1e-8);
  const double slow = reboundSpeed(0.5, 0.15);
  EXPECT_GE(slow, 0.0);
  EXPECT_LE(slow, kMaxErv);
}

// Oracle: DART's restitution acts on the velocity after this step's gravity: the step that finds the contact
// leaves at e (v_before + g h), v_before the approach speed one step earlier (so each bounce gains g h of speed at
// e = 1: docs/findings.md, DART). The rebound is e times that to CFM's 1e-9.
TEST(DartEngine, ReflectsTheVelocityAfterThisStepsGravity) {
  for (double e : {1.0, 0.5}) {
    Scene s = dropScene(e, 1e-3);
    s.bodies[0].position = Vec3(0.0, 0.5 + 1e-4, 0.0);
    s.bodies[0].velocity = Vec3(0.0, -1.0, 0.0);
    auto engine = makeDartEngine(EngineProfile::Textbook, "dart");
    engine->load(s);
    double before = -1.0;
    for (int n = 0; n < 10 && engine->state()[0].velocity.y() < 0.0; ++n) {
      before = engine->state()[0].velocity.y();
      engine->step();
    }
    EXPECT_NEAR(engine->state()[0].velocity.y(), e * (-before + kG * 1e-3), 1e-8) << e;
  }
}

// Oracle: "at rest" in DART: a sphere started 1 cm into the plane at ε 0, g = 0, is pushed out by ERP's velocity
// bias min(ERP depth/h, 1 mm/s) = 1 mm/s here (0.01 · 0.01/0.001 = 0.1 m/s, capped), a velocity it keeps: after
// 2 s it is 2 mm out, 8 mm still deep. F12 would have moved it out in the first step.
TEST(DartEngine, PenetrationLeavesAtTheCappedErpVelocity) {
  Scene s = dropScene(0.0, 1e-3);
  s.gravity = Vec3::Zero();
  s.bodies[0].position = Vec3(0.0, 0.49, 0.0);
  auto engine = makeDartEngine(EngineProfile::Textbook, "dart");
  const pba::BodyState b = runSteps(*engine, s, 2000);
  EXPECT_NEAR(b.velocity.y(), kMaxErv, 1e-12);
  EXPECT_NEAR(b.position.y(), 0.49 + 2.0 * kMaxErv, 1e-9);
}

// Oracle: DART has no sleeping: a ball gliding at 1 cm/s on a frictionless plane still glides after 20 s.
TEST(DartEngine, DoesNotSleep) {
  Scene s = dropScene(0.0, 1.0 / 240.0);
  s.bodies[0].position = Vec3(0.0, 0.5, 0.0);
  s.bodies[0].velocity = Vec3(0.01, 0.0, 0.0);
  auto engine = makeDartEngine(EngineProfile::Textbook, "dart");
  EXPECT_NEAR(runSteps(*engine, s, 4800).velocity.x(), 0.01, 1e-12);
}

// Oracle: the textbook LCP rule, Dantzig up to 20 dynamic bodies and PGS above, as reported in the settings.
TEST(DartEngine, SettingsReportThisScenesLcpSolver) {
  auto engine = makeDartEngine(EngineProfile::Textbook, "dart");
  engine->load(dropScene(0.8, 1e-3));
  EXPECT_NE(engine->settings().find("this scene (1 dynamic bodies): DantzigBoxedLcpSolver"), std::string::npos)
      << engine->settings();
  Scene gas = boxScene(200, 0.5);  // without gravity: no pile (the textbook refuses piles, below)
  gas.gravity = Vec3::Zero();
  engine->load(gas);
  EXPECT_NE(engine->settings().find("this scene (200 dynamic bodies): PgsBoxedLcpSolver"), std::string::npos)
      << engine->settings();
}

// Oracle: DART has no triangle shape, and takes the min of two frictions: a scene whose pairs ask different μ
// cannot be given one μ per shape.
TEST(DartEngine, RefusesTrianglesAndMixedFrictions) {
  for (EngineProfile p : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    auto engine = makeDartEngine(p, "dart");
    expectRefused(*engine, triangleDropScene(0.0, 0.8, 1e-3), "no triangle shape");
    Scene s = dropScene(0.8, 1e-3);
    s.materials[0].friction = 0.3;  // ball-ground 0.3, every other pair the default 0
    expectRefused(*engine, s, "min of the two shapes");
  }
}

}  // namespace
#endif  // PBA_HAVE_DART
