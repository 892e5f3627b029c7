// SPDX-License-Identifier: MIT
// F8 and F9 against hand values, both forms, and Newton's third law in the force field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/forces/force_field.h"
#include "core/forces/forces.h"

namespace pba {
namespace {
constexpr double kRoundoff = 1e-14;  // N: a few operations on numbers of size ~10

// Oracle: by hand. x2 - x1 = (3, 4, 0): r = 5, u = (0.6, 0.8, 0); k = 2, l = 2: F on 2 = -2 (5 - 2) u.
TEST(SpringForce, CorrectedIsHookeAlongTheSpring) {
  const Vec3 f = springForce(Vec3(1, 1, 1), Vec3(4, 5, 1), 2.0, 2.0, FormulaVariant::Corrected);
  EXPECT_LE((f - Vec3(-3.6, -4.8, 0.0)).norm(), kRoundoff);
  // Compressed (r = 5 < l = 7): the force on 2 points away from 1, magnitude k (l - r) = 4.
  const Vec3 push = springForce(Vec3::Zero(), Vec3(3, 4, 0), 2.0, 7.0, FormulaVariant::Corrected);
  EXPECT_LE((push - Vec3(2.4, 3.2, 0.0)).norm(), kRoundoff);
  // At rest length: no force; both ends at one point: no direction, no force.
  EXPECT_LE(springForce(Vec3::Zero(), Vec3(0, 0, 2), 3.0, 2.0, FormulaVariant::Corrected).norm(), kRoundoff);
  EXPECT_EQ(springForce(Vec3(1, 2, 3), Vec3(1, 2, 3), 3.0, 2.0, FormulaVariant::Corrected), Vec3::Zero());
}

// Oracle: the printed -k (x2 - x1 - l) read as a program computes a vector minus a scalar: l off every component.
TEST(SpringForce, PrintedTakesTheRestLengthFromEveryComponent) {
  const Vec3 f = springForce(Vec3::Zero(), Vec3(3, 4, 0), 2.0, 2.0, FormulaVariant::Printed);
  EXPECT_LE((f - Vec3(-2.0, -4.0, 4.0)).norm(), kRoundoff);  // -2 (1, 2, -2)
  // Along +x it has the right x component but a force k l across; along -x it counts 2 l too much.
  const Vec3 alongX = springForce(Vec3::Zero(), Vec3(3, 0, 0), 2.0, 2.0, FormulaVariant::Printed);
  EXPECT_DOUBLE_EQ(alongX.x(), springForce(Vec3::Zero(), Vec3(3, 0, 0), 2.0, 2.0, FormulaVariant::Corrected).x());
  EXPECT_DOUBLE_EQ(alongX.y(), 4.0);
  const Vec3 minusX = springForce(Vec3::Zero(), Vec3(-3, 0, 0), 2.0, 2.0, FormulaVariant::Printed);
  EXPECT_DOUBLE_EQ(minusX.x(), 10.0);  // corrected: +2 (stretched by 1 m towards -x pulls back towards +x)
}

// Oracle: Newton's law by hand, G m1 m2 / r² towards body 1; doubling r quarters it (1/r²).
TEST(AttractionForce, CorrectedIsInverseSquare) {
  const Vec3 near = attractionForce(Vec3::Zero(), Vec3(2, 0, 0), 3.0, 5.0, 0.5, FormulaVariant::Corrected);
  EXPECT_LE((near - Vec3(-0.5 * 15.0 / 4.0, 0, 0)).norm(), kRoundoff);
  const Vec3 far = attractionForce(Vec3::Zero(), Vec3(4, 0, 0), 3.0, 5.0, 0.5, FormulaVariant::Corrected);
  EXPECT_NEAR(far.norm(), near.norm() / 4.0, kRoundoff);
}

// Oracle: the printed -G m1 m2 (x2 - x1)/‖x2 - x1‖: the factor is 1/r, and x2 - x1 carries r, so the pull keeps
// G m1 m2 at every distance: the ratio printed/corrected is r², and at r = 1 the two agree.
TEST(AttractionForce, PrintedIsTheOneOverRForm) {
  for (double r : {0.5, 1.0, 2.0, 4.0}) {
    const Vec3 p = attractionForce(Vec3::Zero(), Vec3(0, r, 0), 3.0, 5.0, 0.5, FormulaVariant::Printed);
    const Vec3 c = attractionForce(Vec3::Zero(), Vec3(0, r, 0), 3.0, 5.0, 0.5, FormulaVariant::Corrected);
    EXPECT_NEAR(p.norm(), 0.5 * 15.0, kRoundoff) << r;
    EXPECT_NEAR(p.norm() / c.norm(), r * r, 1e-12) << r;
    EXPECT_LT(p.y(), 0.0);  // attractive: towards body 1
  }
}

Scene coupledScene() {
  Scene s;
  s.gravity = Vec3(0, -9.81, 0);
  for (const char* n : {"a", "b", "c"}) {
    Body b;
    b.name = n;
    b.shape = Shape::Particle;
    s.bodies.push_back(b);
  }
  s.bodies[0].mass = 2.0, s.bodies[1].mass = 3.0, s.bodies[2].mass = 1.0;
  s.bodies[1].position = Vec3(1, 2, -1), s.bodies[2].position = Vec3(-2, 0.5, 3);
  s.springs = {Spring{"a", "b", Vec3::Zero(), 40.0, 0.5}, Spring{"c", "", Vec3(0, 5, 0), 10.0, 1.0}};
  s.attractions = {Attraction{"a", "c", 2.0}, Attraction{"b", "c", 1.5}};
  return s;
}

// Oracle: Newton's third law: springs between bodies and attractions add nothing to the total force, which is the
// total weight plus what the anchored spring gives (the anchor takes the reaction).
TEST(ForceField, PairForcesCancelInTheSum) {
  const Scene s = coupledScene();
  ForceField field;
  field.load(s, FormulaVariant::Corrected);
  std::vector<PointMass> y;
  for (const Body& b : s.bodies) y.push_back({b.position, Vec3::Zero(), 1.0 / b.mass});
  std::vector<Vec3> f;
  field.evaluate(y, f);
  const Vec3 anchored = springForce(Vec3(0, 5, 0), s.bodies[2].position, 10.0, 1.0, FormulaVariant::Corrected);
  EXPECT_LE((f[0] + f[1] + f[2] - (6.0 * s.gravity + anchored)).norm(), kRoundoff);
  // Body a alone: its weight, the spring from a to b (minus the force on b) and c's pull.
  const Vec3 spring = springForce(y[0].position, y[1].position, 40.0, 0.5, FormulaVariant::Corrected);
  const Vec3 pull = attractionForce(y[0].position, y[2].position, 2.0, 1.0, 2.0, FormulaVariant::Corrected);
  const Vec3 expectA = 2.0 * s.gravity - spring - pull;
  EXPECT_LE((f[0] - expectA).norm(), kRoundoff);
}

}  // namespace
}  // namespace pba
