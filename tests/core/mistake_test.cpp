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

}  // namespace
}  // namespace pba
