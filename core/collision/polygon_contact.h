// SPDX-License-Identifier: MIT
// Narrow phase of 2D rigid bodies: polygon against an infinite plane (F22), polygon against polygon by the
// separating-axis test (F24) with the course's contact (F26).
#pragma once
#include <vector>

#include "core/api/math.h"

namespace pba::rigid2d {

/// F22 contact of a polygon with a plane (a line in 2D).
struct PlaneContact {
  bool hit = false;             ///< some vertex is strictly behind the plane
  Vec2 point = Vec2::Zero();    ///< the deepest vertex; if several vertices are behind, their mean (F26's rule)
  double depth = 0.0;           ///< m, ≥ 0: how far the deepest vertex is behind
  int count = 0;                ///< vertices behind the plane
  Vec2 deepest = Vec2::Zero();  ///< F22 to the letter: the deepest vertex alone (the first of the outline on a tie)
  Vec2 deepestLastOnTie = Vec2::Zero();  ///< the same, the last of the outline on a tie
};
/// `normal` is unit and points to the free side; `vertices` are in world coordinates.
PlaneContact polygonPlaneContact(const std::vector<Vec2>& vertices, const Vec2& planePoint, const Vec2& normal);

/// F24 + F26 contact of two convex polygons A and B.
struct PolygonContact {
  bool overlap = false;  ///< the projections overlap on every edge normal by more than 0 (touching: false)
  Vec2 normal =
      Vec2::Zero();    ///< unit; the axis of smallest overlap, pointing from B to A (moving A along it separates)
  double depth = 0.0;  ///< m, the smallest overlap, ≥ 0
  Vec2 point = Vec2::Zero();  ///< mean of the vertices of A inside B and of B inside A; if there is none (two
                              ///< bars crossing), the mean of the points where the edges cross
};
/// Both outlines convex, counter-clockwise, in world coordinates.
PolygonContact polygonContact(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
/// Signed separation of F24: the largest, over the edge normals of both, of the gap between the projections
/// (> 0 separated by that much along the best axis, < 0 minus the smallest overlap). Continuous in the
/// vertices, so a root finder can locate the instant of first contact (the analytic oracle does).
double polygonSeparation(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace pba::rigid2d
