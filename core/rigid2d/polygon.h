// SPDX-License-Identifier: MIT
// Geometry of 2D rigid bodies: the 2D cross products of docs/formulas.md, polygon area, centroid and inertia (F19).
#pragma once
#include <string>
#include <vector>

#include "core/api/math.h"

namespace pba::rigid2d {

/// a × b in 2D: the z of the 3D cross product, a.x b.y - a.y b.x (docs/formulas.md conventions).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// ω × r for a scalar ω about z: (-ω r.y, ω r.x).
inline Vec2 cross(double w, const Vec2& r) { return Vec2(-w * r.y(), w * r.x()); }

/// Signed area of a closed outline (m²): > 0 when the vertices run counter-clockwise.
double polygonArea(const std::vector<Vec2>& v);
/// Area centroid of a simple polygon (m); its vertices may run either way.
Vec2 polygonCentroid(const std::vector<Vec2>& v);
/// F19 for a polygon of uniform density: I about its area centroid (kg m²), from the triangle fan
/// I = ρ Σ |cross(a, b)| (a·a + a·b + b·b) / 12 taken about the centroid.
double polygonInertia(const std::vector<Vec2>& v, double mass);
/// F19 for a rectangle l × h of mass m: I_G = m (l² + h²) / 12.
double boxInertia(double mass, double l, double h);
/// Whether `v` is a strictly convex, counter-clockwise outline of at least 3 vertices, with no edge shorter
/// than `minEdge` (m). On failure `why` names the first defect (e.g. "vertex 3 makes a clockwise turn").
bool isConvexCounterClockwise(const std::vector<Vec2>& v, double minEdge, std::string* why);

}  // namespace pba::rigid2d
