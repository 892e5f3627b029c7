// SPDX-License-Identifier: MIT
// F22 (polygon vs plane), F24 (separating axes over the edge normals of both polygons) and F26 (contact).
#include "core/collision/polygon_contact.h"

#include <algorithm>
#include <cmath>

#include "core/rigid2d/polygon.h"

namespace pba::rigid2d {

PlaneContact polygonPlaneContact(const std::vector<Vec2>& vertices, const Vec2& planePoint, const Vec2& normal) {
  // F22: a vertex is behind when its signed distance AP·n is negative; the deepest gives the depth, and the
  // point is the mean of the vertices behind (one vertex: itself; a flat face: its middle).
  PlaneContact c;
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : vertices) {
    const double s = (p - planePoint).dot(normal);
    if (s >= 0.0) continue;
    sum += p;
    ++c.count;
    if (-s > c.depth) c.depth = -s, c.deepest = p;
    if (-s >= c.depth) c.deepestLastOnTie = p;
  }
  if (c.count == 0) return c;
  c.hit = true;
  c.point = sum / double(c.count);
  return c;
}

namespace {

/// The axis of smallest overlap: `depth` is how far A must move along `normal` to separate (< 0: a gap).
struct Axis {
  double depth;
  Vec2 normal;
};

Vec2 outwardNormal(const std::vector<Vec2>& v, size_t i) {
  // Counter-clockwise outline: the outside of edge (vi, vi+1) is on its right.
  const Vec2 e = v[(i + 1) % v.size()] - v[i];
  return Vec2(e.y(), -e.x()).normalized();
}

void project(const std::vector<Vec2>& v, const Vec2& u, double& lo, double& hi) {
  lo = hi = v[0].dot(u);
  for (const Vec2& p : v) {
    lo = std::min(lo, p.dot(u));
    hi = std::max(hi, p.dot(u));
  }
}

/// F24 on the edge normals of `edges`, updating `best`. Along +u, A separates after moving by maxB − minA;
/// along −u, by maxA − minB (the course's λ1max − λ2min). The smaller of the two is the overlap on that axis.
void testAxes(const std::vector<Vec2>& edges, const std::vector<Vec2>& a, const std::vector<Vec2>& b, Axis& best) {
  for (size_t i = 0; i < edges.size(); ++i) {
    const Vec2 u = outwardNormal(edges, i);
    double loA, hiA, loB, hiB;
    project(a, u, loA, hiA);
    project(b, u, loB, hiB);
    const double plus = hiB - loA, minus = hiA - loB;
    if (plus < best.depth) best = {plus, u};
    if (minus < best.depth) best = {minus, Vec2(-u)};
  }
}

Axis smallestOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  PBA_ASSERT(a.size() >= 3 && b.size() >= 3);
  Axis best{HUGE_VAL, Vec2::Zero()};
  testAxes(a, a, b, best);  // edges of A first: on a tie, A's face wins
  testAxes(b, a, b, best);
  return best;
}

/// Whether p is inside the convex CCW outline v or on its boundary, within `tol` metres of each edge line.
bool containsPoint(const std::vector<Vec2>& v, const Vec2& p, double tol) {
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    if (cross(e, Vec2(p - v[i])) < -tol * e.norm()) return false;
  }
  return true;
}

void addContained(const std::vector<Vec2>& from, const std::vector<Vec2>& into, double tol, Vec2& sum, int& count) {
  for (const Vec2& p : from) {
    if (!containsPoint(into, p, tol)) continue;
    sum += p;
    ++count;
  }
}

/// Points where an edge of a crosses an edge of b (parallel edges skipped: without a contained vertex,
/// two overlapping convex outlines can only cross properly).
void addCrossings(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2& sum, int& count) {
  for (size_t i = 0; i < a.size(); ++i) {
    const Vec2 p = a[i], r = a[(i + 1) % a.size()] - p;
    for (size_t k = 0; k < b.size(); ++k) {
      const Vec2 q = b[k], s = b[(k + 1) % b.size()] - q;
      const double denom = cross(r, s);
      if (denom == 0.0) continue;
      const Vec2 qp = q - p;
      const double t = cross(qp, s) / denom, w = cross(qp, r) / denom;
      if (t < 0.0 || t > 1.0 || w < 0.0 || w > 1.0) continue;
      sum += p + t * r;
      ++count;
    }
  }
}

/// Largest bounding-box side of the two outlines (m): the length that the inside tolerance is relative to.
double sizeOf(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Vec2 lo = a[0], hi = a[0];
  for (const Vec2& p : a) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const Vec2& p : b) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).maxCoeff();
}

}  // namespace

PolygonContact polygonContact(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // F24: the outlines overlap when no edge normal separates them; F26: N is the axis of smallest overlap.
  PolygonContact c;
  const Axis best = smallestOverlap(a, b);
  if (!(best.depth > 0.0)) return c;  // separated or touching
  c.overlap = true;
  c.depth = best.depth;
  c.normal = best.normal;
  // F26: mean of the vertices of each polygon inside the other; a vertex on the boundary counts.
  const double tol = 1e-12 * sizeOf(a, b);
  Vec2 sum = Vec2::Zero();
  int count = 0;
  addContained(a, b, tol, sum, count);
  addContained(b, a, tol, sum, count);
  if (count == 0) addCrossings(a, b, sum, count);  // two bars crossing: no vertex inside either
  c.point = count > 0 ? Vec2(sum / double(count)) : Vec2(0.5 * (a[0] + b[0]));  // round-off only
  return c;
}

double polygonSeparation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // F24 signed: the gap on an axis is minus its overlap, so the largest gap is minus the smallest overlap.
  return -smallestOverlap(a, b).depth;
}

}  // namespace pba::rigid2d
