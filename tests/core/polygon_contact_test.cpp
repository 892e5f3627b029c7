// SPDX-License-Identifier: MIT
// F22, F24 and F26 on fixed pairs whose normal, depth and contact point are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/collision/polygon_contact.h"

namespace pba::rigid2d {
namespace {
constexpr double kRoundoff = 1e-12;  // m: a few double operations on coordinates of size ~1

/// Counter-clockwise axis-aligned box [x0, x1] × [y0, y1].
std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}
/// Counter-clockwise diamond of half-diagonal r centred at c.
std::vector<Vec2> diamond(const Vec2& c, double r) {
  return {c + Vec2(0, -r), c + Vec2(r, 0), c + Vec2(0, r), c + Vec2(-r, 0)};
}

void expectContact(const std::vector<Vec2>& a, const std::vector<Vec2>& b, const Vec2& normal, double depth,
                   const Vec2& point) {
  const PolygonContact c = polygonContact(a, b);
  ASSERT_TRUE(c.overlap);
  EXPECT_LE((c.normal - normal).norm(), kRoundoff) << c.normal.transpose();
  EXPECT_NEAR(c.depth, depth, kRoundoff);
  EXPECT_LE((c.point - point).norm(), kRoundoff) << c.point.transpose();
}

// Oracle: F24 by hand: a gap of 0.5 along x; the signed separation is that gap.
TEST(PolygonSAT, SeparatedPairDoesNotOverlap) {
  const auto a = box(0, 0, 1, 1), b = box(1.5, 0.2, 2.5, 1.2);
  EXPECT_FALSE(polygonContact(a, b).overlap);
  EXPECT_NEAR(polygonSeparation(a, b), 0.5, kRoundoff);
}

// Oracle: F24: an overlap of exactly 0 is touching, not overlapping (header contract).
TEST(PolygonSAT, TouchingIsNotOverlap) {
  const auto a = box(0, 0, 1, 1), b = box(1, 0.3, 2, 1.3);
  EXPECT_FALSE(polygonContact(a, b).overlap);
  EXPECT_NEAR(polygonSeparation(a, b), 0.0, kRoundoff);
}

// Oracle: by hand: B = A + (0.5, 0.25). Moving A by 0.5 along −x separates it (0.75 along −y would too);
// (1, 1) of A is inside B and (0.5, 0.25) of B inside A, so the point is their mean.
TEST(PolygonSAT, OffsetUnitSquares) {
  const auto a = box(0, 0, 1, 1), b = box(0.5, 0.25, 1.5, 1.25);
  expectContact(a, b, Vec2(-1, 0), 0.5, Vec2(0.75, 0.625));
  EXPECT_NEAR(polygonSeparation(a, b), -0.5, kRoundoff);
}

// Oracle: by hand: the diamond's lowest corner (0.3, 0.4) is 0.1 below the top face y = 0.5 of the slab,
// the only vertex inside; the diamond's own normals need at least (2.5 − 0.7)/√2 > 0.1.
TEST(PolygonSAT, DiamondCornerIntoFace) {
  const auto a = diamond(Vec2(0.3, 1.4), 1.0), b = box(-2, -1, 2, 0.5);
  expectContact(a, b, Vec2(0, 1), 0.1, Vec2(0.3, 0.4));
}

// Oracle: by hand: a 0.2 square at (0.5, 0.3) inside the unit square leaves by 0.4 along −y (0.6 along x);
// all its vertices are inside, none of the big one's.
TEST(PolygonSAT, NestedSmallInsideBig) {
  const auto a = box(0.4, 0.2, 0.6, 0.4), b = box(0, 0, 1, 1);
  expectContact(a, b, Vec2(0, -1), 0.4, Vec2(0.5, 0.3));
}

// Oracle: by hand: a box resting 0.1 deep on a wider slab: face on face, the two bottom vertices inside.
TEST(PolygonSAT, ParallelFacesRestingBox) {
  const auto a = box(0.2, 0.9, 0.8, 1.5), b = box(0, 0, 2, 1);
  expectContact(a, b, Vec2(0, 1), 0.1, Vec2(0.5, 0.9));
}

// Oracle: by hand: collinear bottom sides: (0.8, 0) of B and (1, 0) of A lie on the other's boundary and count
// as inside, with (0.8, 0.6) of B strictly inside; without the boundary ones the point would be (0.8, 0.6).
TEST(PolygonSAT, CollinearSidesCountBoundaryVertices) {
  const auto a = box(0, 0, 1, 1), b = box(0.8, 0, 1.8, 0.6);
  expectContact(a, b, Vec2(-1, 0), 0.2, Vec2(2.6 / 3.0, 0.2));
}

// Oracle: by hand: two bars crossing like a plus sign have no vertex inside each other; the edges cross at
// x ∈ {0.5, 1.5}, y = ±0.5, whose mean is (1, 0). A leaves by 1.5 along −x.
TEST(PolygonSAT, CrossingBarsUseEdgeCrossings) {
  const auto a = box(-2, -0.5, 2, 0.5), b = box(0.5, -2, 1.5, 2.3);
  expectContact(a, b, Vec2(-1, 0), 1.5, Vec2(1.0, 0.0));
}

// Oracle: symmetry: swapping A and B flips the normal and keeps the depth and the point.
TEST(PolygonSAT, SwappingFlipsNormal) {
  const std::vector<std::vector<Vec2>> as = {box(0, 0, 1, 1), diamond(Vec2(0.3, 1.4), 1.0), box(0.4, 0.2, 0.6, 0.4),
                                             box(0.2, 0.9, 0.8, 1.5), box(-2, -0.5, 2, 0.5)};
  const std::vector<std::vector<Vec2>> bs = {box(0.5, 0.25, 1.5, 1.25), box(-2, -1, 2, 0.5), box(0, 0, 1, 1),
                                             box(0, 0, 2, 1), box(0.5, -2, 1.5, 2.3)};
  for (size_t i = 0; i < as.size(); ++i) {
    const PolygonContact ab = polygonContact(as[i], bs[i]), ba = polygonContact(bs[i], as[i]);
    ASSERT_TRUE(ab.overlap && ba.overlap) << i;
    EXPECT_LE((ab.normal + ba.normal).norm(), kRoundoff) << i;
    EXPECT_NEAR(ab.depth, ba.depth, kRoundoff) << i;
    EXPECT_LE((ab.point - ba.point).norm(), kRoundoff) << i;
    EXPECT_NEAR(polygonSeparation(as[i], bs[i]), polygonSeparation(bs[i], as[i]), kRoundoff) << i;
  }
}

// Oracle: by hand, on a slanted axis: the square's corner (1, 1) is 3/√2 from the diamond's edge x + y = 5,
// the diamond's normal wins (the x and y gaps are only 1).
TEST(PolygonSeparation, SlantedAxisGap) {
  const auto a = box(-1, -1, 1, 1), b = diamond(Vec2(3, 3), 1.0);
  EXPECT_NEAR(polygonSeparation(a, b), 3.0 / std::sqrt(2.0), kRoundoff);
  EXPECT_FALSE(polygonContact(a, b).overlap);
}

// Oracle: continuity: moving B towards A by δ along x changes the separation by −δ on both sides of contact.
TEST(PolygonSeparation, LinearThroughContact) {
  const auto a = box(0, 0, 1, 1);
  for (double x : {1.3, 1.0, 0.8}) {
    EXPECT_NEAR(polygonSeparation(a, box(x, 0.2, x + 1, 1.2)), x - 1.0, kRoundoff) << x;
  }
}

// Oracle: F22 by hand on a slanted plane: one vertex 0.1 behind, the two others in front.
TEST(PolygonPlane, OneVertexBehind) {
  const Vec2 a(1, 2), n(0.6, 0.8), t(-0.8, 0.6);
  const Vec2 deep = a - 0.1 * n + 0.5 * t;
  const std::vector<Vec2> tri = {deep, deep + Vec2(1, 1), deep + Vec2(-0.5, 1)};
  const PlaneContact c = polygonPlaneContact(tri, a, n);
  EXPECT_TRUE(c.hit);
  EXPECT_EQ(c.count, 1);
  EXPECT_NEAR(c.depth, 0.1, kRoundoff);
  EXPECT_LE((c.point - deep).norm(), kRoundoff);
}

// Oracle: F22 + F26 by hand: a flat box bottom 0.05 below y = 0: both bottom vertices, their mean point.
TEST(PolygonPlane, TwoVerticesEquallyBehindGiveTheirMean) {
  const PlaneContact c = polygonPlaneContact(box(0.2, -0.05, 1.0, 0.5), Vec2(3, 0), Vec2(0, 1));
  EXPECT_TRUE(c.hit);
  EXPECT_EQ(c.count, 2);
  EXPECT_NEAR(c.depth, 0.05, kRoundoff);
  EXPECT_LE((c.point - Vec2(0.6, -0.05)).norm(), kRoundoff);
}

// Oracle: F22: a box above the plane, and one resting on it (s = 0 is not behind), give no contact.
TEST(PolygonPlane, NoneBehind) {
  for (double y0 : {0.3, 0.0}) {
    const PlaneContact c = polygonPlaneContact(box(0, y0, 1, y0 + 1), Vec2::Zero(), Vec2(0, 1));
    EXPECT_FALSE(c.hit);
    EXPECT_EQ(c.count, 0);
    EXPECT_EQ(c.depth, 0.0);
  }
}

}  // namespace
}  // namespace pba::rigid2d
