// SPDX-License-Identifier: MIT
// F10–F12 on crafted cases, and the CoreEngine loop on a bounce.
#include <gtest/gtest.h>

#include "core/collision/point_plane.h"
#include "core/engine/core_engine.h"
#include "core/response/point_plane.h"

namespace pba {
namespace {
constexpr double kExact = 1e-15;  // these cases are exact in binary floating point up to one rounding

// Oracle: hand values of s = AP·n - r (F10).
TEST(PointPlane, SignedDistanceByHand) {
  const Vec3 n = Vec3(0.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(signedDistance(Vec3(3.0, 2.0, -1.0), Vec3(0.0, 0.5, 0.0), n, 0.0), 1.5);
  EXPECT_DOUBLE_EQ(signedDistance(Vec3(3.0, 2.0, -1.0), Vec3(0.0, 0.5, 0.0), n, 0.5), 1.0);
  EXPECT_TRUE(crossedPlane(0.1, -0.1));
  EXPECT_TRUE(crossedPlane(0.0, -1e-12));
  EXPECT_FALSE(crossedPlane(-0.1, -0.2));  // starting inside is not a crossing
  EXPECT_FALSE(crossedPlane(0.2, 0.0));    // touching is not crossing
}

// Oracle: F11 by hand on a tilted plane; the tangential part is unchanged, the normal part reversed × ε.
TEST(PointPlane, ReflectionKeepsTangentialScalesNormal) {
  const Vec3 n = Vec3(1.0, 1.0, 0.0).normalized();
  const Vec3 v(-3.0, -1.0, 2.0);
  const Vec3 out = reflectVelocity(v, n, 0.5);
  const Vec3 vN = v.dot(n) * n;
  EXPECT_LE(((out - out.dot(n) * n) - (v - vN)).norm(), 1e-14);
  EXPECT_NEAR(out.dot(n), -0.5 * v.dot(n), 1e-14);
  EXPECT_LE((reflectVelocity(Vec3(0, -4, 0), Vec3::UnitY(), 1.0) - Vec3(0, 4, 0)).norm(), kExact);
  EXPECT_LE((reflectVelocity(Vec3(1, -4, 0), Vec3::UnitY(), 0.0) - Vec3(1, 0, 0)).norm(), kExact);
}

// Oracle: F12 x_new = x + (1+ε)(H - x): a point 0.2 below the plane ends 0.2 ε above it.
TEST(PointPlane, PositionCorrectionMirrorsScaledDepth) {
  const Vec3 n = Vec3::UnitY();
  const Vec3 x(1.0, -0.2, 3.0);
  EXPECT_LE((correctPosition(x, n, -0.2, 0.5) - Vec3(1.0, 0.1, 3.0)).norm(), 1e-15);
  EXPECT_LE((correctPosition(x, n, -0.2, 0.0) - Vec3(1.0, 0.0, 3.0)).norm(), 1e-15);
  EXPECT_LE((correctPosition(x, n, -0.2, 1.0) - Vec3(1.0, 0.2, 3.0)).norm(), 1e-15);
}

Scene dropScene(double e) {
  Scene s;
  s.timeStep = 0.001;
  s.stepCount = 3000;
  Body b;
  b.name = "ball";
  b.radius = 0.5;
  b.position = Vec3(0.0, 10.5, 0.0);
  s.bodies = {b};
  s.planes = {Plane{"ground", Vec3::Zero(), Vec3::UnitY()}};
  s.materials = {Material{"ball", "ground", e, 0.0}};
  return s;
}

// Oracle: conservation at ε = 1 under semi-implicit Euler: the F12 mirror keeps the ball above the
// plane and the F11 reflection keeps |v|, so the first bounce speed matches the impact speed within g dt.
TEST(CoreEngine, BounceReflectsAtTheStepThatCrosses) {
  CoreEngine core("core-symplectic", {Integrator::SymplecticEuler, FormulaVariant::Corrected});
  core.load(dropScene(1.0));
  double minBottom = 1e9, vBefore = 0.0, vAfter = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double vy = core.state()[0].velocity.y();
    core.step();
    const BodyState s = core.state()[0];
    minBottom = std::min(minBottom, s.position.y() - 0.5);
    if (vy < 0.0 && s.velocity.y() > 0.0) vBefore = vy, vAfter = s.velocity.y();
  }
  EXPECT_GE(minBottom, 0.0);                            // F12 never leaves the ball below the plane
  EXPECT_NEAR(vAfter, -vBefore, 9.81 * 0.001 + 1e-12);  // one step of gravity at most (F11 on v after gravity)
  EXPECT_GT(vAfter, 13.9);                              // sqrt(2 g 10) = 14.007 m/s
}

// Oracle: ε = 0 with F12: the ball ends exactly on the plane, velocity's normal part removed.
TEST(CoreEngine, ZeroRestitutionLandsOnThePlane) {
  CoreEngine core("core", {Integrator::ExplicitEuler, FormulaVariant::Corrected});
  core.load(dropScene(0.0));
  for (int i = 0; i < 1500; ++i) core.step();                           // impact near 1.428 s
  EXPECT_NEAR(core.state()[0].position.y(), 0.5, 9.81 * 1e-6 + 1e-12);  // at most one step of g dt² below
}

// Oracle: F11 with each body's own ε against the plane. Three balls fall side by side (never touching); a and c share
// ε = 0.5 (one row of restitutions), b has 0.8: each rebounds at ε times its impact speed within one step of gravity,
// and a and c move alike bit for bit.
TEST(CoreEngine, EachBodyBouncesWithItsOwnPlaneRestitution) {
  Scene s = dropScene(0.5);
  s.bodies[0].name = "a";
  s.bodies.push_back(s.bodies[0]);
  s.bodies.push_back(s.bodies[0]);
  s.bodies[1].name = "b";
  s.bodies[2].name = "c";
  s.bodies[1].position.x() = 3.0;
  s.bodies[2].position.x() = 6.0;
  s.materials = {Material{"a", "ground", 0.5, 0.0}, Material{"ground", "b", 0.8, 0.0},
                 Material{"c", "ground", 0.5, 0.0}};
  CoreEngine core("core-symplectic", {Integrator::SymplecticEuler, FormulaVariant::Corrected});
  core.load(s);
  const double e[3] = {0.5, 0.8, 0.5};
  double vBefore[3] = {0.0, 0.0, 0.0}, vAfter[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 1600; ++i) {  // impact near 1.35 s, the first rebound only
    const std::vector<BodyState> before = core.state();
    core.step();
    const std::vector<BodyState> after = core.state();
    for (int k = 0; k < 3; ++k) {
      const double vy = before[k].velocity.y();
      if (vy < 0.0 && after[k].velocity.y() > 0.0 && vAfter[k] == 0.0)
        vBefore[k] = vy, vAfter[k] = after[k].velocity.y();
    }
    EXPECT_EQ(after[0].position.y(), after[2].position.y());
    EXPECT_EQ(after[0].velocity.y(), after[2].velocity.y());
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(vAfter[k], 0.0) << k;
    EXPECT_NEAR(vAfter[k], -e[k] * vBefore[k], 9.81 * 0.001 + 1e-12) << k;
  }
}

}  // namespace
}  // namespace pba
