// SPDX-License-Identifier: MIT
// The harness's own 2D rigid contact mechanics (see rigid_contact_oracle.h for how each differs from core's).
#include "crosscheck/oracle/rigid_contact_oracle.h"

#include <algorithm>
#include <cmath>

namespace pba::crosscheck {
namespace {

/// Unit outward normal of edge i of a counter-clockwise outline: the edge direction turned a quarter clockwise.
Vec2 outwardUnitNormal(const std::vector<Vec2>& v, std::size_t i) {
  const Vec2 e = v[(i + 1) % v.size()] - v[i];
  return Vec2(e.y(), -e.x()) / std::hypot(e.x(), e.y());
}

/// How far `p` lies outside the half-plane of edge i of `v` (< 0: on the inner side), m.
double outsideEdge(const std::vector<Vec2>& v, std::size_t i, const Vec2& p) {
  return (p - v[i]).dot(outwardUnitNormal(v, i));
}

/// The deepest vertex of `other` behind edge i of `face` (the half-plane's own vertex-against-plane distance), m.
double depthBehindEdge(const std::vector<Vec2>& face, std::size_t i, const std::vector<Vec2>& other) {
  double deepest = -HUGE_VAL;
  for (const Vec2& p : other) deepest = std::max(deepest, -outsideEdge(face, i, p));
  return deepest;
}

/// The edge, over both outlines, with the least depth behind it: A's edges first (on a tie, A's face wins, as in
/// core), then B's. `normal` points from B to A: for A's edge, B must go out along A's outward normal, so A along
/// minus it; for B's edge, A goes out along B's outward normal.
double leastDepth(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2* normal) {
  double least = HUGE_VAL;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = depthBehindEdge(a, i, b);
    if (d < least) least = d, *normal = -outwardUnitNormal(a, i);
  }
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double d = depthBehindEdge(b, i, a);
    if (d < least) least = d, *normal = outwardUnitNormal(b, i);
  }
  return least;
}

/// Whether p lies in the convex outline v or within `tol` m outside one of its edges (a vertex on the boundary).
bool insideOrOn(const std::vector<Vec2>& v, const Vec2& p, double tol) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (outsideEdge(v, i, p) > tol) return false;
  return true;
}

/// Points where an edge PQ of `a` crosses an edge RS of `b`: P and Q on opposite sides of the line RS (or on it)
/// and R and S of the line PQ, at P + dP/(dP − dQ) (Q − P) with dP, dQ their signed distances to RS.
void addEdgeCrossings(const std::vector<Vec2>& a, const std::vector<Vec2>& b, Vec2& sum, int& count) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 &p = a[i], &q = a[(i + 1) % a.size()];
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double dp = outsideEdge(b, k, p), dq = outsideEdge(b, k, q);
      const double dr = outsideEdge(a, i, b[k]), ds = outsideEdge(a, i, b[(k + 1) % b.size()]);
      if (dp == dq || dp * dq > 0.0 || dr * ds > 0.0) continue;  // parallel, or not crossing
      sum += p + (dp / (dp - dq)) * (q - p);
      ++count;
    }
  }
}

/// Largest side of the box around both outlines, m: the length the boundary tolerance is relative to.
double extent(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Vec2 lo = a[0], hi = a[0];
  for (const std::vector<Vec2>* v : {&a, &b})
    for (const Vec2& p : *v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return std::max(hi.x() - lo.x(), hi.y() - lo.y());
}

/// One contact row: the λ that turns J q̇ into −ε J q̇ given the inverse mass matrix (its diagonal `invMass`),
/// applied as q̇ += M⁻¹ Jᵀ λ, only while J q̇ < 0 (the contact approaches).
template <int N>
double rowImpulse(Eigen::Matrix<double, N, 1>& qdot, const Eigen::Matrix<double, N, 1>& row,
                  const Eigen::Matrix<double, N, 1>& invMass, double restitution) {
  const double approach = row.dot(qdot);
  if (approach >= 0.0) return 0.0;
  const double effective = row.dot(invMass.cwiseProduct(row));  // J M⁻¹ Jᵀ, the inverse effective mass
  const double lambda = -(1.0 + restitution) * approach / effective;
  qdot += lambda * invMass.cwiseProduct(row);
  return lambda;
}

/// (P − G) × n: the row's angular entry, the moment arm of n about G.
double armOf(const PlanarBody& b, const Vec2& p, const Vec2& n) {
  const Vec2 r = p - b.position;
  return r.x() * n.y() - r.y() * n.x();
}

Eigen::Vector3d velocities(const PlanarBody& b) {
  return Eigen::Vector3d(b.velocity.x(), b.velocity.y(), b.angularVelocity);
}
Eigen::Vector3d inverseMass(const PlanarBody& b) {
  return Eigen::Vector3d(1.0 / b.mass, 1.0 / b.mass, 1.0 / b.inertia);
}
void setVelocities(PlanarBody& b, const Eigen::Vector3d& qdot) {
  b.velocity = Vec2(qdot[0], qdot[1]);
  b.angularVelocity = qdot[2];
}

}  // namespace

double rigidInertia(const Body& b) {
  if (b.shape == Shape::Box) return b.mass * (b.size.x() * b.size.x() + b.size.y() * b.size.y()) / 12.0;
  if (b.shape != Shape::Polygon) return 0.0;
  // Green's theorem on each edge (x_i, y_i) → (x_j, y_j) with c = x_i y_j − x_j y_i: twice the area Σ c, the
  // first moments Σ c (x_i + x_j) / 6 and the second moments ∬x² = Σ c (x_i² + x_i x_j + x_j²) / 12 (y alike),
  // about the body origin; then the parallel-axis theorem moves them to G (the origin already, up to rounding).
  const std::vector<Vec2>& v = b.vertices;
  double twiceArea = 0.0, firstX = 0.0, firstY = 0.0, xx = 0.0, yy = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 &p = v[i], &q = v[(i + 1) % v.size()];
    const double c = p.x() * q.y() - q.x() * p.y();
    twiceArea += c;
    firstX += c * (p.x() + q.x()) / 6.0;
    firstY += c * (p.y() + q.y()) / 6.0;
    xx += c * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) / 12.0;
    yy += c * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) / 12.0;
  }
  const double area = 0.5 * twiceArea, density = b.mass / std::fabs(area);
  const Vec2 centroid(firstX / area, firstY / area);
  return density * std::fabs(xx + yy) - b.mass * centroid.squaredNorm();
}

std::vector<Vec2> placeOutline(const Vec2& position, double angle, const std::vector<Vec2>& local) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out;
  out.reserve(local.size());
  for (const Vec2& p : local)
    out.emplace_back(position.x() + c * p.x() - s * p.y(), position.y() + s * p.x() + c * p.y());
  return out;
}

PlaneTouch planeTouch(const std::vector<Vec2>& vertices, const Vec2& planePoint, const Vec2& normal) {
  PlaneTouch t;
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : vertices) {
    const double height = (p - planePoint).dot(normal);  // the vertex's own distance to the plane
    if (!(height < 0.0)) continue;
    t.depth = std::max(t.depth, -height);
    sum += p;
    ++t.count;
  }
  t.hit = t.count > 0;
  if (t.hit) t.point = sum / double(t.count);
  return t;
}

PairTouch pairTouch(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  PairTouch t;
  Vec2 normal = Vec2::Zero();
  const double depth = leastDepth(a, b, &normal);
  if (!(depth > 0.0)) return t;
  t.overlap = true;
  t.depth = depth;
  t.normal = normal;
  // A vertex within 1e-12 of the pair's size outside an edge is on it: far above the rounding of a vertex (1e-16
  // relative), far below any feature of a scene, so a vertex resting on a face at a contact instant counts.
  const double tol = 1e-12 * extent(a, b);
  Vec2 sum = Vec2::Zero();
  int count = 0;
  for (const Vec2& p : a)
    if (insideOrOn(b, p, tol)) sum += p, ++count;
  for (const Vec2& p : b)
    if (insideOrOn(a, p, tol)) sum += p, ++count;
  if (count == 0) addEdgeCrossings(a, b, sum, count);  // two bars crossing: no vertex inside either
  t.point = count > 0 ? Vec2(sum / double(count)) : Vec2(0.5 * (a[0] + b[0]));  // rounding only
  return t;
}

double pairGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Vec2 unused;
  return -leastDepth(a, b, &unused);
}

double normalSpeed(const PlanarBody& b, const Vec2& p, const Vec2& n) {
  return n.dot(b.velocity) + armOf(b, p, n) * b.angularVelocity;
}

double planeImpulse(PlanarBody& b, const Vec2& p, const Vec2& n, double restitution) {
  // F23 as a constraint row: J = (n_x, n_y, (P − G) × n) in q̇ = (v_x, v_y, ω); the plane does not move.
  Eigen::Vector3d qdot = velocities(b);
  const Eigen::Vector3d row(n.x(), n.y(), armOf(b, p, n));
  const double lambda = rowImpulse<3>(qdot, row, inverseMass(b), restitution);
  setVelocities(b, qdot);
  return lambda;
}

double pairImpulse(PlanarBody& b1, PlanarBody& b2, const Vec2& p, const Vec2& n, double restitution) {
  // F27 as one row over both bodies, q̇ = (q̇1, q̇2): J = (n, (P − G1) × n, −n, −(P − G2) × n), M = diag(M1, M2).
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Vec6 qdot, row, invMass;
  qdot << velocities(b1), velocities(b2);
  row << n.x(), n.y(), armOf(b1, p, n), -n.x(), -n.y(), -armOf(b2, p, n);
  invMass << inverseMass(b1), inverseMass(b2);
  const double lambda = rowImpulse<6>(qdot, row, invMass, restitution);
  setVelocities(b1, qdot.head<3>());
  setVelocities(b2, qdot.tail<3>());
  return lambda;
}

}  // namespace pba::crosscheck
