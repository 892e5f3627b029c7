// SPDX-License-Identifier: MIT
// The harness's own contact mechanics of 2D rigid bodies (F19, F22–F24, F26, F27), written apart from core so that
// a defect in core's collision or response code cannot move `core` and the reference that judges it together.
// Only core's API types (Vec2, Body) are shared; no function of core/rigid2d, core/collision or core/response is
// called (test IndependentOracle.* scans for it). Where core and this file compute the same quantity they take
// different routes:
// - impulses (F23, F27): one row of the contact Jacobian J in the generalised velocities q̇ = (v_x, v_y, ω) of each
//   body, with the mass matrix M = diag(m, m, I_G): λ = −(1 + ε) J q̇ / (J M⁻¹ Jᵀ), q̇ += M⁻¹ Jᵀ λ. core writes
//   the point velocity v_G + ω × GP and the lever arm (GP × n)² of the course's denominator instead.
// - overlap of two convex polygons (F24, F26): for every edge of either polygon, taken as a half-plane, the depth
//   of the other polygon's deepest vertex behind it; the smallest of those is the overlap and its edge gives the
//   normal. core projects both outlines on both senses of every edge normal (the separating-axis intervals).
//   Both give the same minimum: an overlap is least along a normal of an edge of the Minkowski difference.
// - the deepest vertex against a plane (F22) and the vertices inside a polygon (F26): signed distances evaluated
//   directly (unit outward normals); core's inside test uses edge cross products.
#pragma once
#include <vector>

#include "core/api/scene.h"

namespace pba::crosscheck {

/// A 2D rigid body in generalised coordinates q = (x_G, y_G, θ) with velocities q̇ = (v_x, v_y, ω).
struct PlanarBody {
  Vec2 position = Vec2::Zero();  ///< G, m
  Vec2 velocity = Vec2::Zero();  ///< v_G, m/s
  double angle = 0.0;            ///< θ, rad
  double angularVelocity = 0.0;  ///< ω, rad/s
  double mass = 1.0;             ///< m, kg
  double inertia = 1.0;          ///< I_G, kg m²
};

/// F19: I_G of a box, m (l² + h²)/12, or of a uniform polygon from its second moment about G (Green's theorem on
/// the outline, whose centroid is G), kg m². 0 for other shapes.
double rigidInertia(const Body& b);
/// The body-frame outline `local` placed at G = position, turned by angle (world coordinates).
std::vector<Vec2> placeOutline(const Vec2& position, double angle, const std::vector<Vec2>& local);

/// F22 as core reads it: the depth of the deepest vertex behind a plane, and the mean of the vertices behind it.
struct PlaneTouch {
  bool hit = false;           ///< some vertex is strictly behind the plane
  Vec2 point = Vec2::Zero();  ///< mean of the vertices behind
  double depth = 0.0;         ///< m, ≥ 0
  int count = 0;              ///< vertices behind
};
/// `normal` is unit, to the free side; `vertices` in world coordinates.
PlaneTouch planeTouch(const std::vector<Vec2>& vertices, const Vec2& planePoint, const Vec2& normal);

/// F24 + F26 for two convex counter-clockwise outlines A and B (world coordinates).
struct PairTouch {
  bool overlap = false;        ///< the smallest overlap is > 0 (touching: false)
  Vec2 normal = Vec2::Zero();  ///< unit, from B to A: moving A along it by `depth` separates them
  double depth = 0.0;          ///< m, the smallest overlap
  Vec2 point = Vec2::Zero();   ///< mean of the vertices of A inside B and of B inside A (F26); with none, the mean
                               ///< of the points where the edges cross
};
PairTouch pairTouch(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
/// Signed gap of two convex outlines: > 0 when some edge of one has the whole other polygon in front of it,
/// −(smallest overlap) when they overlap, 0 touching. Continuous in the vertices (a root finder locates contact).
double pairGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

/// J q̇ for the body point at world position p along unit n: v_P·n (F17), the contact row (n, (P − G) × n).
double normalSpeed(const PlanarBody& b, const Vec2& p, const Vec2& n);
/// F23 (corrected) at world point p, unit n from the plane to the body, while v_P·n < 0. Returns λ (N s), 0 if
/// the point does not approach.
double planeImpulse(PlanarBody& b, const Vec2& p, const Vec2& n, double restitution);
/// F27 (corrected) between bodies 1 and 2 at p, unit n from 2 to 1, while (v_P1 − v_P2)·n < 0. Returns λ ≥ 0.
double pairImpulse(PlanarBody& b1, PlanarBody& b2, const Vec2& p, const Vec2& n, double restitution);

}  // namespace pba::crosscheck
