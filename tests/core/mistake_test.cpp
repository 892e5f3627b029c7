// SPDX-License-Identifier: MIT
// The mistake models of CoreVariant::mistake do what they say (they let `crosscheck verify` name a bug).
#include <gtest/gtest.h>

#include "core/engine/core_engine.h"

namespace pba {
namespace {

// A particle 1 mm above the ground moving down at 2 m/s and along x at 1 m/s: the first step crosses the plane.
Scene crossingScene(double e) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 0.001;
  Body b;
  b.name = "p";
  b.shape = Shape::Particle;
  b.position = Vec3(0, 0.001, 0);
  b.velocity = Vec3(1, -2, 0);
  s.bodies = {b};
  s.planes = {Plane{"ground", Vec3::Zero(), Vec3::UnitY()}};
  s.materials = {Material{"p", "ground", e, 0.0}};
  return s;
}

// Oracle: by hand. After the step y = 0.001 - 0.002 = -0.001 (1 mm behind). F12 mirrors it to +ε mm; the mistake
// leaves it behind. The velocity is reflected by F11 in both.
TEST(Mistake, NoPositionCorrectionLeavesTheBodyBehindThePlane) {
  const double e = 0.5;
  const auto right = std::make_unique<CoreEngine>("right", CoreVariant{});
  const auto wrong = std::make_unique<CoreEngine>(
      "no correction",
      CoreVariant{Integrator::ExplicitEuler, FormulaVariant::Corrected, Mistake::NoPositionCorrection});
  right->load(crossingScene(e));
  wrong->load(crossingScene(e));
  right->step();
  wrong->step();
  EXPECT_NEAR(right->state()[0].position.y(), e * 0.001, 1e-15);
  EXPECT_NEAR(wrong->state()[0].position.y(), -0.001, 1e-15);
  EXPECT_EQ(wrong->state()[0].velocity, right->state()[0].velocity);
  EXPECT_EQ(right->state()[0].velocity, Vec3(1.0, 1.0, 0.0));  // F11: vT kept, vN = -e (-2)
}

// Oracle: F11 keeps the tangential velocity (1, 0, 0); the mistake -ε v reverses it too.
TEST(Mistake, WholeVelocityRestitutionReversesTheSlide) {
  const double e = 0.5;
  const auto wrong = std::make_unique<CoreEngine>(
      "whole restitution",
      CoreVariant{Integrator::SymplecticEuler, FormulaVariant::Corrected, Mistake::WholeVelocityRestitution});
  wrong->load(crossingScene(e));
  wrong->step();
  EXPECT_EQ(wrong->state()[0].velocity, Vec3(-0.5, 1.0, 0.0));
  EXPECT_NEAR(wrong->state()[0].position.y(), e * 0.001, 1e-15);  // F12 still applied
}

// One step of `crossingScene` under a mistake: the state after it.
BodyState afterOneStep(const Scene& s, Mistake m) {
  const auto engine =
      std::make_unique<CoreEngine>("mistake", CoreVariant{Integrator::ExplicitEuler, FormulaVariant::Corrected, m});
  engine->load(s);
  engine->step();
  return engine->state()[0];
}

// Oracle: by hand, as above: after the step the point is 1 mm behind. F12 moves it by (1 + e) 1 mm to +e mm; the
// depth-only mistake by 1 mm (onto the plane); e instead of 1 + e by e mm (still (1 - e) mm behind).
TEST(Mistake, TheCorrectionFactorMistakes) {
  const double e = 0.5;
  EXPECT_NEAR(afterOneStep(crossingScene(e), Mistake::DepthOnlyCorrection).position.y(), 0.0, 1e-15);
  EXPECT_NEAR(afterOneStep(crossingScene(e), Mistake::EInsteadOfOnePlusE).position.y(), -0.0005, 1e-15);
}

// Oracle: by hand. A sphere of radius 0.1 m with its bottom 1 mm above the plane steps 2 mm down: its bottom is
// 1 mm behind, and F12 puts the centre at 0.1 + e 1 mm. Ignoring the radius, the centre (99 mm up) is not behind.
TEST(Mistake, IgnoringTheRadiusTestsTheCentre) {
  Scene s = crossingScene(0.5);
  s.bodies[0].shape = Shape::Sphere;
  s.bodies[0].radius = 0.1;
  s.bodies[0].position.y() = 0.101;  // bottom 1 mm above the plane
  EXPECT_NEAR(afterOneStep(s, Mistake::None).position.y(), 0.1 + 0.5 * 0.001, 1e-15);
  EXPECT_NEAR(afterOneStep(s, Mistake::IgnoreRadius).position.y(), 0.099, 1e-15);  // centre still in front
}

// Oracle: a point 10 mm behind the plane moving out at 1 m/s keeps its velocity (F11 only while approaching); the
// mistake reflects it anyway, to -e 1 m/s.
TEST(Mistake, TheImpulseWhileSeparating) {
  Scene s = crossingScene(0.5);
  s.bodies[0].position = Vec3(0, -0.01, 0);
  s.bodies[0].velocity = Vec3(0, 1, 0);
  EXPECT_EQ(afterOneStep(s, Mistake::None).velocity, Vec3(0, 1, 0));
  EXPECT_EQ(afterOneStep(s, Mistake::ImpulseWhileSeparating).velocity, Vec3(0, -0.5, 0));
}

// Oracle: one F4 step of a free 2 kg body under g = -9.81: v = g dt; reversed gravity +9.81 dt; the force not
// divided by the mass m g dt.
TEST(Mistake, GravityAndMassMistakes) {
  Scene s = crossingScene(0.5);
  s.planes.clear();
  s.gravity = Vec3(0, -9.81, 0);
  s.bodies[0].mass = 2.0;
  s.bodies[0].velocity = Vec3::Zero();
  EXPECT_NEAR(afterOneStep(s, Mistake::None).velocity.y(), -9.81e-3, 1e-15);
  EXPECT_NEAR(afterOneStep(s, Mistake::GravitySign).velocity.y(), 9.81e-3, 1e-15);
  EXPECT_NEAR(afterOneStep(s, Mistake::ForceNotDividedByMass).velocity.y(), -2 * 9.81e-3, 1e-15);
}

// A 1 m x 1 m box of 1 kg with a couple of 0.5 N m (F18), no gravity: one F4 step.
BodyState boxAfterOneStep(Mistake m) {
  Scene s;
  s.dimension = 2;
  s.gravity = Vec3::Zero();
  s.timeStep = 0.01;
  Body b;
  b.name = "box";
  b.shape = Shape::Box;
  b.size = Vec2(1, 1);
  s.bodies = {b};
  s.pointForces = {PointForce{"box", Vec2(0, 1), Vec2(0.5, 0)}, PointForce{"box", Vec2(0, -1), Vec2(0, 0)}};
  return afterOneStep(s, m);
}

// Oracle: by hand. F20: omega = M / I dt with M = 0.5 N m and I_G = m (l^2 + h^2) / 12 = 1/6: 3 dt. Without 1/I:
// M dt = 0.5 dt. About a corner: I = 1/6 + m (0.5^2 + 0.5^2) = 2/3, so 0.75 dt.
TEST(Mistake, TheInertiaMistakesOfABox) {
  const double dt = 0.01;
  EXPECT_NEAR(boxAfterOneStep(Mistake::None).angularVelocity, 3.0 * dt, 1e-15);
  EXPECT_NEAR(boxAfterOneStep(Mistake::MissingInverseInertia).angularVelocity, 0.5 * dt, 1e-15);
  EXPECT_NEAR(boxAfterOneStep(Mistake::WrongInertia).angularVelocity, 0.75 * dt, 1e-15);
}

}  // namespace
}  // namespace pba
