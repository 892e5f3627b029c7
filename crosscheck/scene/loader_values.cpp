// SPDX-License-Identifier: MIT
// Ranges of the bodies' values that every engine here can take (docs/scenes.md, "Ranges"). Measured before
// they were set: a mass of 1e300 aborts ODE (dxNormalize4) and Box2D (m_I > 0 in float), a radius of 1e-300 aborts
// ODE (dMassCheck: an inertia that rounds to 0), a box of 1e-300 m trips core's inertia > 0, and the sliver
// [[0,0],[1,0],[0.5,1e-200]] Box2D's degenerate-hull assertion. Inside the ranges every engine ran a drop on a plane.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/rigid2d/polygon.h"
#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck::detail {
namespace {
// With masses in [1e-9, 1e9] kg and lengths in [1e-4, 1e4] m, a body's inertia m L² and density m / L² stay within
// 1e-17 .. 1e17: 21 decades inside float's 1.2e-38 .. 3.4e38 (Box2D computes them in float and aborts outside),
// far from the double underflow that aborts ODE and core. Bullet diverged only beyond 1e15 kg.
constexpr double kMinMass = 1e-9, kMaxMass = 1e9;
constexpr double kMinLength = 1e-4, kMaxLength = 1e4;
const char* kMassWhy =
    "masses outside [1e-9, 1e9] kg give inertias and densities that leave the float range of Box2D "
    "or underflow in ODE and core (a mass of 1e300 aborts ODE and Box2D)";
const char* kLengthWhy =
    "lengths outside [1e-4, 1e4] m give inertias m L^2 and densities m / L^2 that leave the float "
    "range of Box2D or round to 0 in ODE and core (a radius of 1e-300 aborts ODE, a box of "
    "1e-300 m core)";
// Polygons. A corner of angle θ is set by two edges: a round-off ε of either moves its tip by ε / θ, so below 1e-3 rad
// (0.057 degrees) the tip is more than 1000 times as uncertain as its edges (in Box2D's float, 6e-8 of the size d:
// 6e-5 d). The area: Box2D's float round-off of it (6e-8 d²) must stay below 1e-3 of it, else its hull drops or
// welds vertices (b2PolygonShape::Set asserts on a degenerate one) and the centroid and inertia (F19) lose their
// digits. (A convex polygon with a corner θ has area <= θ d² / 2: the area rule refuses the thinnest needles first.)
constexpr double kMinAreaRatio = 1e-4;    // area / d², d the diagonal of the bounding box
constexpr double kMinCornerAngle = 1e-3;  // rad

bool inLengths(double v) { return v >= kMinLength && v <= kMaxLength; }
}  // namespace

bool checkMass(const TableReader& r, double mass) {
  if (mass >= kMinMass && mass <= kMaxMass) return true;
  r.report("mass", "must be in [1e-9, 1e9] kg, found " + formatShortest(mass) + ": " + kMassWhy);
  return false;
}

bool checkLength(const TableReader& r, std::string_view key, double length) {
  if (inLengths(length)) return true;
  r.report(key, "must be in [1e-4, 1e4] m, found " + formatShortest(length) + ": " + kLengthWhy);
  return false;
}

bool checkPolygonValues(const TableReader& r, const std::vector<Vec2>& v) {
  Vec2 lo = v.front(), hi = v.front();
  for (const Vec2& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double d = (hi - lo).norm();
  if (!inLengths(d)) {
    r.report("vertices", "the polygon's size (the diagonal of its bounding box) must be in [1e-4, 1e4] m, found " +
                             formatShortest(d) + ": " + kLengthWhy);
    return false;
  }
  const double area = std::fabs(rigid2d::polygonArea(v));
  if (!(area >= kMinAreaRatio * d * d)) {
    r.report("vertices", "a sliver: its area " + formatShortest(area) + " m^2 is below 1e-4 of its size squared (" +
                             formatShortest(d) +
                             " m); Box2D's float hull would drop or weld its vertices and its "
                             "centroid and inertia (F19) lose their digits");
    return false;
  }
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[(i + n - 1) % n] - v[i], b = v[(i + 1) % n] - v[i];
    const double angle = std::atan2(std::fabs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
    if (angle >= kMinCornerAngle) continue;
    r.report("vertices", "a needle: its corner at [" + formatShortest(v[i].x()) + ", " + formatShortest(v[i].y()) +
                             "] has an interior angle of " + formatShortest(angle) +
                             " rad, below 1e-3 rad (0.057 degrees): a round-off of its edges moves the tip over 1000 "
                             "times as far");
    return false;
  }
  return true;
}

}  // namespace pba::crosscheck::detail
