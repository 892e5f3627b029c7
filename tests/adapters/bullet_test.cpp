// SPDX-License-Identifier: MIT
// Bullet adapter, what only Bullet does: the product rule for restitution (F11), the planar path's boxes and
// polygons (F19, the collision margin, multipoint contacts) and what it refuses (docs/findings.md). The facts
// Bullet shares with other engines (free fall, damping, F11 and F14, rest, F18, F21, F23) are in
// engine_facts_test.cpp.
#include <gtest/gtest.h>

#ifdef PBA_HAVE_BULLET
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/bullet/bullet_engine.h"
#include "tests/adapters/adapter_scenes.h"

namespace {

using pba::Body;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeBulletEngine;
using pba::adapters::testing::ball;
using pba::adapters::testing::box2D;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::expectRefused;
using pba::adapters::testing::firstApex;
using pba::adapters::testing::groundLine;
using pba::adapters::testing::regularPolygon;
using pba::adapters::testing::runSteps;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;

constexpr double kG = 9.81;           ///< m/s^2
constexpr double kApexSlack = 0.002;  ///< m, on top of v_imp·dt: measured ≤ 0.003 at e = 0.8 (docs/findings.md)
constexpr double kPi = 3.14159265358979323846;
constexpr double kH = 1.0 / 240.0;  ///< s, the notes' step
/// m: a resting box or polygon sinks at most one step of gravity's travel, g h², before split impulse lifts it
/// (measured 1.2e-4 at e = 0.5 in the textbook, 1.2e-8 in the defaults once asleep).
constexpr double kRestSink = kG * kH * kH;

/// polygon_drop's triangle (0,0), (1,0), (0.4,0.8), shifted so that its centroid is the origin.
std::vector<Vec2> dropTriangle() {
  const std::vector<Vec2> v = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(0.4, 0.8)};
  const Vec2 centroid = (v[0] + v[1] + v[2]) / 3.0;
  return {v[0] - centroid, v[1] - centroid, v[2] - centroid};
}

// Oracle: the product rule's algebra: three spheres meeting with ε = 1 force 1 per sphere, so their grounds
// cannot differ (a ball between two planes, one free scale, can have any two values: engine_facts_test.cpp).
TEST(BulletEngine, SupportsOnlyRestitutionsThatFactor) {
  auto engine = makeBulletEngine(EngineProfile::Textbook, "bullet");
  std::string why;
  Scene s = dropScene(0.8, 1e-3);
  s.bodies.push_back(ball("b", 0.5, Vec3(3.0, 10.5, 0.0)));
  s.bodies.push_back(ball("c", 0.5, Vec3(6.0, 10.5, 0.0)));
  s.materials.push_back({"b", "ground", 0.5, 0.0});
  EXPECT_FALSE(engine->supports(s, &why));
  EXPECT_NE(why.find("product"), std::string::npos) << why;
  EXPECT_THROW(engine->load(s), std::invalid_argument);
}

// Oracle: F11 for a box landing flat: the impulse acts through G, so it bounces like the ball, apex e² h0
// = 2.5 m (h0 = 10 m at ε 0.5), within v_imp·dt + kApexSlack (docs/findings.md). Pins the multipoint contacts.
TEST(BulletEngine, TextbookFlatBoxBouncesLikeTheBall) {
  Scene s = scene2D(kH, 10.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 10.5, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.5, 0.0});
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeBulletEngine(EngineProfile::Textbook, "bullet");
  EXPECT_NEAR(firstApex(*engine, s) - 0.5, 2.5, vImpact * kH + kApexSlack);
}

// Oracle: F19 for a triangle in closed form, I_G = m (a² + b² + c²)/36 over its sides (0.0644 kg m² here; the
// AABB inertia m (1 + 0.64)/12 = 0.137 would give half the spin): ω = τ h / I_G after one step of τ = 0.3 N m.
TEST(BulletEngine, TriangleTurnsWithThePolygonInertia) {
  Scene s = scene2D(kH, 1.0);
  s.gravity = Vec3::Zero();
  Body triangle = box2D("triangle", Vec2::Zero(), 1.0, Vec3::Zero());
  triangle.shape = Shape::Polygon;
  triangle.vertices = dropTriangle();
  s.bodies.push_back(triangle);
  s.pointForces.push_back({"triangle", Vec2(0.0, 1.0), Vec2(0.3, 0.0)});
  const std::vector<Vec2>& v = triangle.vertices;
  const double sides = (v[1] - v[0]).squaredNorm() + (v[2] - v[1]).squaredNorm() + (v[0] - v[2]).squaredNorm();
  const double inertia = 1.0 * sides / 36.0;
  auto engine = makeBulletEngine(EngineProfile::Textbook, "bullet");
  EXPECT_NEAR(runSteps(*engine, s, 1).angularVelocity, 0.3 * kH / inertia, 1e-9 * 0.3 * kH / inertia);
}

// Oracle: F10 for a polygon: a unit square given as a polygon rests with its centre 0.5 above the plane (less
// kRestSink) in both profiles, so the hull, shrunk by the margin that Bullet adds outside, has the outline's size.
TEST(BulletEngine, PolygonPrismRestsAtItsOwnSize) {
  Scene s = scene2D(kH, 3.0);
  Body square = box2D("square", Vec2::Zero(), 1.0, Vec3(0.0, 0.5, 0.0));
  square.shape = Shape::Polygon;
  square.vertices = regularPolygon(4, std::sqrt(0.5));
  for (Vec2& p : square.vertices) p = Vec2(p.x() - p.y(), p.x() + p.y()) * std::sqrt(0.5);  // sides along x, y
  s.bodies.push_back(square);
  s.planes.push_back(groundLine());
  s.materials.push_back({"square", "ground", 0.0, 0.0});
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    auto engine = makeBulletEngine(profile, profile == EngineProfile::Textbook ? "bullet" : "bullet-defaults");
    const double y = runSteps(*engine, s, s.stepCount).position.y();
    EXPECT_GE(y, 0.5 - kRestSink) << engine->name();
    EXPECT_LE(y, 0.5) << engine->name();
  }
}

// Oracle: what the planar path cannot express, each refused with its reason (and load throws): spheres or
// particles among boxes, static triangles (3D surfaces), a first step that turns past Bullet's π/4 cap.
TEST(BulletEngine, SupportsRefusesWhatThePlanarPathCannotExpress) {
  auto engine = makeBulletEngine(EngineProfile::Textbook, "bullet");
  std::string why;
  EXPECT_TRUE(engine->supports(tiltedBoxDropScene(kH), &why)) << why;
  EXPECT_TRUE(why.empty()) << why;
  Scene mixed = tiltedBoxDropScene(kH);
  mixed.bodies.push_back(ball("dot", 0.0, Vec3(3.0, 1.0, 0.0)));
  expectRefused(*engine, mixed, "does not mix");
  Scene ramp = tiltedBoxDropScene(kH);
  ramp.triangles.push_back(pba::Triangle{"ramp"});
  expectRefused(*engine, ramp, "triangle");
  Scene fast = tiltedBoxDropScene(kH);
  fast.bodies[0].angularVelocity = 0.3 * kPi / kH;
  expectRefused(*engine, fast, "pi/4");
}

// Oracle: the profile contract: each settings() line records the planar choices (factors, depth, margin).
TEST(BulletEngine, SettingsRecordThePlanarChoices) {
  const std::string textbook = makeBulletEngine(EngineProfile::Textbook, "bullet")->settings();
  const std::string defaults = makeBulletEngine(EngineProfile::Defaults, "bullet-defaults")->settings();
  for (const char* fact : {"boxes and polygons", "setLinearFactor(1,1,0)", "setAngularFactor(0,0,1)", "d=1 m",
                           "margin 0.001 m", "F19", "setPlaneConvexMultipointIterations"})
    EXPECT_NE(textbook.find(fact), std::string::npos) << fact;
  for (const char* fact : {"boxes and polygons", "margin 0.04 m"})
    EXPECT_NE(defaults.find(fact), std::string::npos) << fact;
}

/// m/s: Bullet's default restitutionVelocityThreshold: an approach slower than this gets no restitution.
constexpr double kRestitutionThreshold = 0.2;
/// m: the sphere-plane contact breaking threshold for r = 0.5: gContactBreakingThreshold 0.02 times the sphere's
/// angular motion disc, the half diagonal of its AABB, sqrt(3) r (measured 17.3 mm with a probe of Bullet).
constexpr double kBreakingThreshold = 0.02 * 1.7320508075688772 * 0.5;

// Oracle: Bullet's speculative contact (btSequentialImpulseConstraintSolver::setupContactConstraint, gap > 0):
// the target normal velocity is ε |v| − gap/dt, with ε |v| from the velocity before this step's gravity and 0 below
// 0.2 m/s. Every step of bounce_e05/e08/e10 in bullet-defaults follows it to round-off, and the ball never
// penetrates. A contact is processed from a gap of up to kBreakingThreshold; the impulse first acts when the gap
// is under (1 + ε)|v| dt, i.e. above ε |v| dt when the contact already existed a step before (|v| < 9.6 m/s at
// ε 0.8, dt 1 ms), so that step leaves an approach of gap/dt − ε |v|: the second impact (about 6 m/s) never
// rebounds, its speed decays under 0.2 m/s in a few steps and the ball lands at rest (docs/findings.md).
TEST(BulletEngine, DefaultsSpeculativeContactAbsorbsTheSecondImpact) {
  const double dt = 1e-3;
  for (double e : {0.5, 0.8, 1.0}) {
    Scene s = dropScene(e, dt);
    s.stepCount = 10000;
    auto engine = makeBulletEngine(EngineProfile::Defaults, "bullet-defaults");
    engine->load(s);
    int rebounds = 0, absorbed = 0;
    pba::BodyState before = engine->state()[0];
    for (int n = 0; n < s.stepCount; ++n) {
      engine->step();
      const pba::BodyState after = engine->state()[0];
      const double gap = before.position.y() - 0.5, speed = -before.velocity.y();
      ASSERT_GE(after.position.y() - 0.5, -1e-12) << "e " << e << " step " << n;
      if (after.velocity.y() > before.velocity.y() - kG * dt + 1e-9) {  // the contact acted in this step
        const double restitution = speed >= kRestitutionThreshold ? e * speed : 0.0;
        ASSERT_NEAR(after.velocity.y(), restitution - gap / dt, 1e-9) << "e " << e << " step " << n;
        if (after.velocity.y() > 0.0 && before.velocity.y() < 0.0) ++rebounds;
        if (speed > 1.0 && after.velocity.y() < 0.0) ++absorbed;
        EXPECT_TRUE(after.velocity.y() <= 0.0 || (1.0 + e) * speed * dt > kBreakingThreshold) << "step " << n;
      }
      before = after;
    }
    EXPECT_EQ(rebounds, 1) << "e " << e;  // the first impact (14 m/s) only
    EXPECT_GE(absorbed, 1) << "e " << e;  // the second: an approach above 1 m/s slowed, not reversed
    EXPECT_NEAR(before.position.y(), 0.5, 1e-12) << "e " << e;
    EXPECT_EQ(before.velocity.y(), 0.0) << "e " << e;
  }
}

}  // namespace
#endif  // PBA_HAVE_BULLET
