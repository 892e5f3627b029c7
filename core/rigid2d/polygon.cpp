// SPDX-License-Identifier: MIT
// Polygon area, centroid and inertia (F19), and the convex counter-clockwise check of scene polygons.
#include "core/rigid2d/polygon.h"

#include <cmath>

namespace pba::rigid2d {

double polygonArea(const std::vector<Vec2>& v) {
  // Shoelace formula, relative to the first vertex so that far-off outlines keep their digits.
  const size_t n = v.size();
  double twice = 0.0;
  for (size_t i = 1; i + 1 < n; ++i) twice += cross(Vec2(v[i] - v[0]), Vec2(v[i + 1] - v[0]));
  return 0.5 * twice;
}

Vec2 polygonCentroid(const std::vector<Vec2>& v) {
  // Fan of triangles (v0, vi, vi+1): each weighs its signed area at its centroid, so the orientation cancels.
  const size_t n = v.size();
  PBA_ASSERT(n >= 3);
  double twiceArea = 0.0;
  Vec2 sum = Vec2::Zero();
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec2 a = v[i] - v[0], b = v[i + 1] - v[0];
    const double d = cross(a, b);
    twiceArea += d;
    sum += d * (a + b);
  }
  PBA_ASSERT(twiceArea != 0.0);
  return v[0] + sum / (3.0 * twiceArea);
}

double polygonInertia(const std::vector<Vec2>& v, double mass) {
  // F19 over the fan about the centroid: triangle (c, a, b) gives ρ cross(a,b)(a·a + a·b + b·b)/12.
  // The signed sum, made positive at the end, equals the Σ|cross| of the header for convex outlines
  // (every cross has the same sign) and stays right for any simple outline.
  const size_t n = v.size();
  PBA_ASSERT(n >= 3 && mass > 0.0);
  const Vec2 c = polygonCentroid(v);
  double twiceArea = 0.0, sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i] - c, b = v[(i + 1) % n] - c;
    const double d = cross(a, b);
    twiceArea += d;
    sum += d * (a.dot(a) + a.dot(b) + b.dot(b));
  }
  const double density = mass / (0.5 * std::abs(twiceArea));
  return density * std::abs(sum) / 12.0;
}

double boxInertia(double mass, double l, double h) {
  return mass * (l * l + h * h) / 12.0;  // F19
}

namespace {
constexpr double kPi = 3.14159265358979323846;

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}
}  // namespace

bool isConvexCounterClockwise(const std::vector<Vec2>& v, double minEdge, std::string* why) {
  const size_t n = v.size();
  if (n < 3) return fail(why, "fewer than 3 vertices");
  for (size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite()) return fail(why, "vertex " + std::to_string(i) + " is not finite");
  }
  for (size_t i = 0; i < n; ++i) {
    const double len = (v[(i + 1) % n] - v[i]).norm();
    if (len == 0.0 || len < minEdge) {
      return fail(why, "edge " + std::to_string(i) + " is shorter than " + std::to_string(minEdge) + " m");
    }
  }
  // Strictly convex and counter-clockwise: every vertex turns left, and the turns add up to one full turn
  // (a star such as a pentagram turns left everywhere but winds twice).
  double turning = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 in = v[i] - v[(i + n - 1) % n], out = v[(i + 1) % n] - v[i];
    const double turn = cross(in, out);
    if (turn < 0.0) return fail(why, "vertex " + std::to_string(i) + " makes a clockwise turn");
    if (turn == 0.0) return fail(why, "vertex " + std::to_string(i) + " is collinear with its neighbours");
    turning += std::atan2(turn, in.dot(out));
  }
  if (turning > 3.0 * kPi) return fail(why, "the outline winds around more than once");
  return true;
}

}  // namespace pba::rigid2d
