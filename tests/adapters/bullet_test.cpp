// SPDX-License-Identifier: MIT
// Bullet adapter: free fall (F6), damping (F7), the bouncing ball (F11) and the planar boxes and polygons (F17–F23)
// against notes/engines.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/adapters/adapter_scenes.h"
#include "adapters/bullet/bullet_engine.h"
#if defined(PBA_HAVE_ODE)
#include "adapters/ode/ode_engine.h"
#endif

namespace {

using pba::Body;
using pba::BodyState;
using pba::Engine;
using pba::Scene;
using pba::Shape;
using pba::Vec2;
using pba::Vec3;
using pba::adapters::EngineProfile;
using pba::adapters::makeBulletEngine;

constexpr double kG = 9.81;            ///< m/s^2
constexpr double kRoundoff = 1e-12;    ///< m or m/s: Bullet free flight matches the double recurrence (notes §7.1)
constexpr double kDampingRel = 1e-9;   ///< relative: F = -k v matches (1 - k h/m)^N (notes §5, §7.10)
constexpr double kApexSlack = 0.002;   ///< m, on top of v_imp·dt: measured ≤ 0.003 at e = 0.8 (notes §7.2)
constexpr double kImpulse = 1e-6;     ///< m/s: two-body impulses (notes §7.8)
constexpr double kMomentum = 1e-12;   ///< kg·m/s: momentum (notes §7.8)
constexpr double kRestHeight = 1e-9;   ///< m: Bullet-fixed rest height (notes §7.7)
constexpr double kSettleTime = 5.0;    ///< s: box_settle duration
constexpr double kTilt = 0.5235987755982988;  ///< rad: 30°, the tilted triangle
constexpr double kPi = 3.14159265358979323846;
constexpr double kH = 1.0 / 240.0;     ///< s, the notes' step
constexpr double kAngleRoundoff = 1e-10;  ///< rad: Bullet's exponential map over 10 s (notes §4, §7.9: 2.5e-13)
constexpr double kForceRel = 1e-12;    ///< relative: one step of F/m and τ/I in double
constexpr double kImpactRel = 0.01;    ///< relative: ω after the corner impact; measured 0.43 % (Bullet's impulse
                                       ///< also cancels this step's gravity, g h over 1.5 v_in)
constexpr double kRestTilt = 5e-3;     ///< rad: a side lying on the plane (the scenes' rest_tilt; measured 1.7e-4)
/// m: a resting box or polygon sinks at most one step of gravity's travel, g h², before split impulse lifts it
/// (measured 1.2e-4 at e = 0.5 in the textbook, 1.2e-8 in the defaults once asleep).
constexpr double kRestSink = kG * kH * kH;

using pba::adapters::testing::ball;
using pba::adapters::testing::box2D;
using pba::adapters::testing::boxScene;
using pba::adapters::testing::countOutside;
using pba::adapters::testing::dropScene;
using pba::adapters::testing::firstApex;
using pba::adapters::testing::firstRebound;
using pba::adapters::testing::groundLine;
using pba::adapters::testing::headOnScene;
using pba::adapters::testing::particleOnStaticSphereScene;
using pba::adapters::testing::reflectionAngleError;
using pba::adapters::testing::regularPolygon;
using pba::adapters::testing::scene2D;
using pba::adapters::testing::tiltedBoxDropScene;
using pba::adapters::testing::triangleDropScene;

/// Runs `engine` on `s` for `steps` steps and returns the state of body 0.
BodyState run(Engine& engine, const Scene& s, int steps) {
  engine.load(s);
  for (int n = 0; n < steps; ++n) engine.step();
  return engine.state()[0];
}

/// A 1 × 1 box of mass 1 at the origin, g = 0 (I = m (l² + h²)/12 = 1/6), dt kH.
Scene freeBoxScene(double seconds) {
  Scene s = scene2D(kH, seconds);
  s.gravity = Vec3::Zero();
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3::Zero()));
  return s;
}

/// polygon_drop's triangle (0,0), (1,0), (0.4,0.8), shifted so that its centroid is the origin.
std::vector<Vec2> dropTriangle() {
  const std::vector<Vec2> v = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(0.4, 0.8)};
  const Vec2 centroid = (v[0] + v[1] + v[2]) / 3.0;
  return {v[0] - centroid, v[1] - centroid, v[2] - centroid};
}

// Oracle: the double semi-implicit recurrence v += g h; y += v h, summed over 240 steps.
TEST(BulletEngine, FreeFallMatchesSemiImplicitRecurrence) {
  for (EngineProfile profile : {EngineProfile::Textbook, EngineProfile::Defaults}) {
    Scene s;
    s.timeStep = 1.0 / 240.0;
    s.bodies.push_back(ball("ball", 0.5, Vec3(0.0, 10.5, 0.0)));
    auto engine = makeBulletEngine(profile);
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
TEST(BulletEngine, DampingForceMatchesDiscreteProduct) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 1.0 / 240.0;
  s.bodies.push_back(ball("ball", 0.5, Vec3::Zero()));
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"ball", 0.5});
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  engine->load(s);
  double v = 10.0;
  for (int n = 0; n < 480; ++n) {
    engine->step();
    v *= 1.0 - 0.5 * s.timeStep / 1.0;
  }
  EXPECT_NEAR(engine->state()[0].velocity.x(), v, kDampingRel * v);
  EXPECT_NEAR(v, 3.674959, 5e-7);  // the notes' printed value, to its last digit
}

// Oracle: Bullet's damping v *= (1-d)^h with d = 1 - exp(-k/m) is the continuous 10 e^-1 (notes §5: 3.678794).
TEST(BulletEngine, DefaultsDampingIsContinuousExponential) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 1.0 / 240.0;
  s.bodies.push_back(ball("ball", 0.5, Vec3::Zero()));
  s.bodies[0].velocity = Vec3(10.0, 0.0, 0.0);
  s.dampings.push_back({"ball", 0.5});
  auto engine = makeBulletEngine(EngineProfile::Defaults);
  engine->load(s);
  for (int n = 0; n < 480; ++n) engine->step();
  const double expected = 10.0 * std::exp(-1.0);
  EXPECT_NEAR(engine->state()[0].velocity.x(), expected, kDampingRel * expected);
}

// Oracle: F11, apex e^2 h0 = 6.4 m, within v_imp·dt + kApexSlack (notes §7.2).
TEST(BulletEngine, TextbookFirstApexMatchesRestitution) {
  const double dt = 1e-3;
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, dropScene(0.8, dt)), 6.4, vImpact * dt + kApexSlack);
}

// Oracle: the pinned engine fact of notes §2, Bullet's shipped contacts give apex 1 = 2.09 m instead of 6.4 m.
TEST(BulletEngine, DefaultsFirstApexFallsFarShort) {
  auto engine = makeBulletEngine(EngineProfile::Defaults);
  EXPECT_LT(firstApex(*engine, dropScene(0.8, 1e-3)), 6.4 - 1.0);
}

// Oracle: F11, vA' = (1 - e mB)/(1 + mB) v and vB' = (1 + e)/(1 + mB) v for v = 2 (notes §3); momentum conserved.
TEST(BulletEngine, SphereSphereHeadOnMatchesRestitution) {
  for (double massB : {1.0, 3.0}) {
    for (double e : {1.0, 0.5}) {
      auto engine = makeBulletEngine(EngineProfile::Textbook);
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
TEST(BulletEngine, ParticleBouncesBackFromStaticSphere) {
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  const Scene s = particleOnStaticSphereScene();
  engine->load(s);
  for (int n = 0; n < s.stepCount; ++n) engine->step();
  EXPECT_LE((engine->state()[0].velocity - Vec3(-2.0, 0.0, 0.0)).norm(), kImpulse);
}

// Oracle: a triangle lying flat is the plane y = 0 for a ball inside it: apex e^2 h0 = 6.4 m (notes §7.2).
TEST(BulletEngine, FlatTriangleBouncesLikeThePlane) {
  const double dt = 1e-3;
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, triangleDropScene(0.0, 0.8, dt)), 6.4, vImpact * dt + kApexSlack);
}

// Oracle: F11 at ε = 1, μ = 0 mirrors the velocity about the normal. The impulse uses the velocity of the step
// before (notes §5), and the bounce step adds g dt of gravity after it: at most asin(g dt / v) of angle.
TEST(BulletEngine, TiltedTriangleReflectsAboutItsNormal) {
  const Scene s = triangleDropScene(kTilt, 1.0, 1.0 / 240.0);
  const Vec3 n = s.triangles[0].normal();
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  const pba::adapters::testing::Rebound r = firstRebound(*engine, s, n);
  ASSERT_GT(r.after.dot(n), 0.0);
  EXPECT_LE(reflectionAngleError(r, n), std::asin(kG * s.timeStep / r.before.norm()));
}

// Oracle: a box of planes holds what falls into it; ε = 0.5 on every pair needs sqrt(0.5) per object here.
TEST(BulletEngine, BoxSettleKeepsEveryBodyInside) {
  const Scene s = boxScene(200, 0.5);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n * s.timeStep < kSettleTime; ++n) engine->step();
  EXPECT_EQ(countOutside(s, engine->state()), 0);
}

// Oracle: F10 for a particle is its centre on the plane; a sphere rests at its radius (notes §7.7).
TEST(BulletEngine, ParticleAndSphereRestOnThePlane) {
  Scene s = dropScene(0.0, 1.0 / 240.0);
  s.bodies[0].position = Vec3(-2.0, 1.0, 0.0);
  s.bodies.push_back(ball("dot", 0.0, Vec3(2.0, 1.0, 0.0)));
  s.materials.push_back({"dot", "ground", 0.0, 0.0});
  s.materials.push_back({"ball", "dot", 0.0, 0.0});  // the product rule needs ε = 0 · 0 here
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 0; n < 480; ++n) engine->step();
  EXPECT_NEAR(engine->state()[0].position.y(), 0.5, kRestHeight);
  EXPECT_NEAR(engine->state()[1].position.y(), 0.0, kRestHeight);
}

// Oracle: F11 per pair through the product rule: two balls side by side with ε 0.8 and 0.5 on one ground (and
// the default 1 between them) factor as sqrt(1.6), 1/sqrt(1.6) and 0.8/sqrt(1.6); each apex is e^2 h0.
TEST(BulletEngine, ProductRuleGivesEachPairItsRestitution) {
  const double dt = 1e-3;
  Scene s = dropScene(0.8, dt);
  s.bodies.push_back(ball("other", 0.5, Vec3(3.0, 10.5, 0.0)));
  s.materials.push_back({"other", "ground", 0.5, 0.0});
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, s, 0), 6.4, vImpact * dt + kApexSlack);
  EXPECT_NEAR(firstApex(*engine, s, 1), 2.5, vImpact * dt + kApexSlack);
}

// Oracle: the product rule's algebra: three spheres meeting with ε = 1 force 1 per sphere, so their grounds
// cannot differ; a ball between two planes (one free scale) can have any two values.
TEST(BulletEngine, SupportsOnlyRestitutionsThatFactor) {
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  std::string why;
  Scene s = dropScene(0.8, 1e-3);
  s.planes.push_back({"wall", Vec3(5.0, 0.0, 0.0), -Vec3::UnitX()});
  s.materials.push_back({"ball", "wall", 0.5, 0.0});
  EXPECT_TRUE(engine->supports(s, &why)) << why;
  EXPECT_TRUE(engine->supports(boxScene(200, 0.5), &why)) << why;
  EXPECT_TRUE(why.empty()) << why;
  s = dropScene(0.8, 1e-3);
  s.bodies.push_back(ball("b", 0.5, Vec3(3.0, 10.5, 0.0)));
  s.bodies.push_back(ball("c", 0.5, Vec3(6.0, 10.5, 0.0)));
  s.materials.push_back({"b", "ground", 0.5, 0.0});
  EXPECT_FALSE(engine->supports(s, &why));
  EXPECT_NE(why.find("product"), std::string::npos) << why;
  EXPECT_THROW(engine->load(s), std::invalid_argument);
}

// Oracle: the profile contract (one line naming the stepping) and the profile names.
TEST(BulletEngine, SettingsNameTheStepping) {
  auto textbook = makeBulletEngine(EngineProfile::Textbook);
  auto defaults = makeBulletEngine(EngineProfile::Defaults);
  EXPECT_EQ(textbook->name(), "bullet");
  EXPECT_EQ(defaults->name(), "bullet-defaults");
  for (const Engine* e : {textbook.get(), defaults.get()}) {
    EXPECT_NE(e->settings().find("stepSimulation(dt,1,dt)"), std::string::npos) << e->settings();
    EXPECT_EQ(e->settings().find('\n'), std::string::npos);
  }
}

// Oracle: torque-free rotation, θ0 + ω t (F21 with constant ω): the exponential map turns by exactly ω h per step,
// and the running angle carries θ past ±π (it reaches 20.3 rad); with no gyroscopic term ω is never touched.
TEST(BulletEngine, FreeSpinKeepsOmegaAndTheExactAngle) {
  Scene s = freeBoxScene(10.0);
  s.bodies[0].angle = 0.3;
  s.bodies[0].angularVelocity = 2.0;
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  engine->load(s);
  for (int n = 1; n <= s.stepCount; ++n) {
    engine->step();
    const BodyState b = engine->state()[0];
    ASSERT_EQ(b.angularVelocity, 2.0) << "step " << n;
    ASSERT_NEAR(b.angle, 0.3 + 2.0 * n * kH, kAngleRoundoff) << "step " << n;
  }
}

// Oracle: F23 for the lowest corner hitting y = 0 at ε 0.5: ω = -9.2471 rad/s just after the impact (notes §4).
TEST(BulletEngine, TiltedDropSpinsAsTheRigidImpactSays) {
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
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

// Oracle: at rest a box lies on a side (θ a multiple of π/2) with its centre at half its side above the plane,
// less at most one step of gravity's travel (kRestSink); the micro-bounces at ε 0.5 start from at most g h.
TEST(BulletEngine, TiltedDropComesToRestFlatOnThePlane) {
  const Scene s = tiltedBoxDropScene(kH);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, s.stepCount);
  const double quarter = b.angle / (0.5 * kPi);
  EXPECT_NEAR(quarter, std::round(quarter), kRestTilt / (0.5 * kPi)) << b.angle;
  EXPECT_GE(b.position.y(), 0.5 - kRestSink);
  EXPECT_LE(b.position.y(), 0.5);
  EXPECT_LE(b.velocity.norm(), kG * kH);
}

// Oracle: F11 for a box landing flat: the impulse acts through G, so it bounces like the ball, apex e² h0
// = 2.5 m (h0 = 10 m at ε 0.5), within v_imp·dt + kApexSlack (notes §7.2). Pins the multipoint contacts.
TEST(BulletEngine, TextbookFlatBoxBouncesLikeTheBall) {
  Scene s = scene2D(kH, 10.0);
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 10.5, 0.0)));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.5, 0.0});
  const double vImpact = std::sqrt(2.0 * kG * 10.0);
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  EXPECT_NEAR(firstApex(*engine, s) - 0.5, 2.5, vImpact * kH + kApexSlack);
}

// Oracle: F18 and F20, ω = τ h / I = (0.5 · 1) h / (1/6) and v = F h / m after one step of (0, 1) N at (0.5, 0).
TEST(BulletEngine, PointForceGivesTorqueOverInertia) {
  Scene s = freeBoxScene(1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0)});
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, 1);
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, kForceRel * 0.5 * kH * 6.0);
  EXPECT_NEAR(b.velocity.y(), kH, kForceRel * kH);
}

// Oracle: a body-frame force turns with the body: at θ = π/2, (0, 1) at (0.5, 0) is (-1, 0) at (0, 0.5), so
// v = (-h, 0) and the moment (0, 0.5) × (-1, 0) = +0.5 gives the same ω as unturned.
TEST(BulletEngine, BodyFrameForceTurnsWithTheBody) {
  Scene s = freeBoxScene(1.0);
  s.bodies[0].angle = 0.5 * kPi;
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), pba::ForceFrame::Body});
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  const BodyState b = run(*engine, s, 1);
  EXPECT_NEAR(b.velocity.x(), -kH, kForceRel * kH);
  EXPECT_NEAR(b.velocity.y(), 0.0, kForceRel * kH);
  EXPECT_NEAR(b.angularVelocity, 0.5 * kH * 6.0, kForceRel * 0.5 * kH * 6.0);
}

// Oracle: `until` = h/2 ends the force after the first step (it starts at 0 < h/2, the second at h), and Bullet
// clears the forces after each step, so the second step adds no spin.
TEST(BulletEngine, PointForceStopsAtItsEndTime) {
  Scene s = freeBoxScene(1.0);
  s.pointForces.push_back({"box", Vec2(0.0, 1.0), Vec2(0.5, 0.0), pba::ForceFrame::World, 0.5 * kH});
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  engine->load(s);
  engine->step();
  const double once = engine->state()[0].angularVelocity;
  engine->step();
  EXPECT_GT(once, 0.0);
  EXPECT_EQ(engine->state()[0].angularVelocity, once);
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
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  EXPECT_NEAR(run(*engine, s, 1).angularVelocity, 0.3 * kH / inertia, 1e-9 * 0.3 * kH / inertia);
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
    auto engine = makeBulletEngine(profile);
    const double y = run(*engine, s, s.stepCount).position.y();
    EXPECT_GE(y, 0.5 - kRestSink) << engine->name();
    EXPECT_LE(y, 0.5) << engine->name();
  }
}

// Oracle: what the planar path cannot express, each refused with its reason (and load throws): spheres or
// particles among boxes, static triangles (3D surfaces), a first step that turns past Bullet's π/4 cap.
TEST(BulletEngine, SupportsRefusesWhatThePlanarPathCannotExpress) {
  auto engine = makeBulletEngine(EngineProfile::Textbook);
  std::string why;
  EXPECT_TRUE(engine->supports(tiltedBoxDropScene(kH), &why)) << why;
  EXPECT_TRUE(why.empty()) << why;
  auto refused = [&](const Scene& s, const std::string& reason) {
    std::string because;
    EXPECT_FALSE(engine->supports(s, &because)) << reason;
    EXPECT_NE(because.find(reason), std::string::npos) << because;
    EXPECT_THROW(engine->load(s), std::invalid_argument) << reason;
  };
  Scene mixed = tiltedBoxDropScene(kH);
  mixed.bodies.push_back(ball("dot", 0.0, Vec3(3.0, 1.0, 0.0)));
  refused(mixed, "does not mix");
  Scene ramp = tiltedBoxDropScene(kH);
  ramp.triangles.push_back(pba::Triangle{"ramp"});
  refused(ramp, "triangle");
  Scene fast = tiltedBoxDropScene(kH);
  fast.bodies[0].angularVelocity = 0.3 * kPi / kH;
  refused(fast, "pi/4");
}

// Oracle: the shared shape check accepts boxes only when asked (Bullet); ODE, which calls it without, refuses them.
TEST(BulletEngine, OdeKeepsRefusingBoxes) {
#if defined(PBA_HAVE_ODE)
  std::string why;
  EXPECT_FALSE(pba::adapters::makeOdeEngine(EngineProfile::Textbook)->supports(tiltedBoxDropScene(kH), &why));
#else
  GTEST_SKIP() << "ODE adapter not built";
#endif
}

// Oracle: the profile contract: each settings() line records the planar choices (factors, depth, margin).
TEST(BulletEngine, SettingsRecordThePlanarChoices) {
  const std::string textbook = makeBulletEngine(EngineProfile::Textbook)->settings();
  const std::string defaults = makeBulletEngine(EngineProfile::Defaults)->settings();
  for (const char* fact : {"boxes and polygons", "setLinearFactor(1,1,0)", "setAngularFactor(0,0,1)", "d=1 m",
                           "margin 0.001 m", "F19", "setPlaneConvexMultipointIterations"})
    EXPECT_NE(textbook.find(fact), std::string::npos) << fact;
  for (const char* fact : {"boxes and polygons", "margin 0.04 m"})
    EXPECT_NE(defaults.find(fact), std::string::npos) << fact;
}

}  // namespace
