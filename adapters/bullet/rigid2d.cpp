// SPDX-License-Identifier: MIT
// Bullet's 2D rigid bodies: prisms of boxes and polygons (F17), their planar inertia (F19), the planar checks.
#include "adapters/bullet/rigid2d.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

namespace pba::adapters {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Bullet caps a step's rotation at π/4 (ANGULAR_MOTION_THRESHOLD, btTransformUtil.h:19), rad.
constexpr double kMaxStepRotation = 0.25 * kPi;
/// Relative (per m of extent): how far the outline's area centroid may sit from the origin (the scene's G).
constexpr double kCentroidRel = 1e-9;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Area, centroid and second moments ∫x² dA, ∫y² dA about the centroid of a counter-clockwise outline.
struct OutlineMoments {
  double area = 0.0;  ///< m²
  Vec2 centroid = Vec2::Zero();
  double xx = 0.0, yy = 0.0;  ///< m⁴
};

OutlineMoments moments(const std::vector<Vec2>& v) {
  // F19 over the fan (O, a, b): its signed area cross(a, b)/2 and ∫x² dA = cross(a, b)(ax² + ax bx + bx²)/12.
  OutlineMoments m;
  Vec2 first = Vec2::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const double d = cross2(a, b);
    m.area += 0.5 * d;
    first += d * (a + b) / 6.0;
    m.xx += d * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12.0;
    m.yy += d * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12.0;
  }
  m.centroid = first / m.area;
  m.xx -= m.area * m.centroid.x() * m.centroid.x();  // parallel axes: about the centroid
  m.yy -= m.area * m.centroid.y() * m.centroid.y();
  return m;
}

/// The outline with every side moved inward by `margin` (each vertex where its two moved sides meet).
std::vector<Vec2> shrink(const std::vector<Vec2>& v, double margin) {
  const std::size_t n = v.size();
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = (v[i] - v[(i + n - 1) % n]).normalized(), next = (v[(i + 1) % n] - v[i]).normalized();
    const Vec2 n0(in.y(), -in.x()), n1(next.y(), -next.x());  // outward unit normals of a CCW outline
    out[i] = v[i] - margin * (n0 + n1) / (1.0 + n0.dot(n1));
  }
  return out;
}

std::string polygonProblem(const Body& b, double margin) {
  const std::vector<Vec2>& v = b.vertices;
  const std::size_t n = v.size();
  const std::string what = "polygon '" + b.name + "'";
  if (n < 3) return what + " needs at least 3 vertices";
  double turning = 0.0, extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite()) return what + " has a non-finite vertex";
    const Vec2 edge = v[(i + 1) % n] - v[i], next = v[(i + 2) % n] - v[(i + 1) % n];
    if (!(cross2(edge, next) > 0.0)) return what + " is not strictly convex and counter-clockwise";
    turning += std::atan2(cross2(edge, next), edge.dot(next));
    extent = std::max(extent, v[i].norm());
  }
  if (!(std::abs(turning - 2.0 * kPi) < 1e-9)) return what + " winds more than once (not convex)";
  if (!(moments(v).centroid.norm() <= kCentroidRel * (1.0 + extent)))
    return what + " has its vertices' area centroid away from the origin";
  const std::vector<Vec2> inner = shrink(v, margin);
  for (std::size_t i = 0; i < n; ++i)
    if (!((inner[(i + 1) % n] - inner[i]).dot(v[(i + 1) % n] - v[i]) > 0.0))
      return what + " is too thin for Bullet's collision margin of " + std::to_string(margin) + " m";
  return {};
}

std::string bodyProblem(const Body& b, double dt, double margin) {
  const std::string what = "body '" + b.name + "'";
  if (!isRigid2D(b))
    return what + " is a sphere or particle in a scene of boxes and polygons; this adapter does not mix them";
  if (!b.position.allFinite() || !b.velocity.allFinite() || !std::isfinite(b.angle) ||
      !std::isfinite(b.angularVelocity))
    return what + " has a non-finite position, velocity, angle or angular velocity";
  if (!(b.position.z() == 0.0) || !(b.velocity.z() == 0.0))
    return what + " must lie and move in the xy plane (position z and velocity z = 0)";
  if (!(std::abs(b.angularVelocity) * dt <= kMaxStepRotation))
    return what + " turns more than pi/4 in one step; Bullet would clamp its rotation (btTransformUtil.h:53)";
  if (b.shape == Shape::Polygon) return polygonProblem(b, margin);
  if (!(b.size.x() > 2.0 * margin && b.size.y() > 2.0 * margin))
    return "box '" + b.name + "' needs both sides > twice Bullet's collision margin of " + std::to_string(margin) +
           " m";
  return {};
}

std::string staticsProblem(const Scene& s) {
  if (!s.triangles.empty())
    return "triangle '" + s.triangles[0].name +
           "': static triangles are 3D surfaces; the planar adapter has none "
           "(use a plane)";
  for (const Plane& p : s.planes)
    if (!(p.normal.z() == 0.0) || !(p.normal.head<2>().norm() > 0.0) || !p.point.allFinite())
      return "plane '" + p.name + "' needs a finite point and a non-zero normal in the xy plane (z = 0)";
  for (const StaticSphere& q : s.staticSpheres)
    if (!(q.center.z() == 0.0)) return "static sphere '" + q.name + "' must have its centre at z = 0";
  return {};
}

}  // namespace

std::string rigid2DProblem(const Scene& s, double margin) {
  if (s.dimension != 2)
    return "boxes and polygons need a 2D scene, and the scene has dimension " + std::to_string(s.dimension);
  if (!(s.gravity.z() == 0.0) || !s.gravity.allFinite()) return "gravity must be finite and in the xy plane (z = 0)";
  std::unordered_set<std::string> names;
  for (const Body& b : s.bodies) {
    names.insert(b.name);
    const std::string reason = bodyProblem(b, s.timeStep, margin);
    if (!reason.empty()) return reason;
  }
  for (const PointForce& f : s.pointForces) {
    if (names.count(f.body) == 0) return "point force on '" + f.body + "': no body has that name";
    if (!f.force.allFinite() || !f.point.allFinite()) return "point force on '" + f.body + "' is not finite";
  }
  return staticsProblem(s);
}

std::unique_ptr<btConvexInternalShape> makePrism(const Body& b, double margin) {
  const double halfDepth = 0.5 * kPrismDepth;
  if (b.shape == Shape::Box) {
    // btBoxShape keeps its outer extents at the half sizes whatever the margin (btBoxShape.h:82-91).
    auto box = std::make_unique<btBoxShape>(btVector3(0.5 * b.size.x(), 0.5 * b.size.y(), halfDepth));
    box->setMargin(margin);
    return box;
  }
  // The hull adds the margin outside its points (a swept sphere): shrink the outline and the depth by it.
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec2& p : shrink(b.vertices, margin))
    for (double z : {-halfDepth + margin, halfDepth - margin}) hull->addPoint(btVector3(p.x(), p.y(), z), false);
  hull->setMargin(margin);
  hull->recalcLocalAabb();
  return hull;
}

btVector3 prismInertia(const Body& b) {
  // Uniform density ρ = m / A: I_z = ρ (∫x² + ∫y²) dA about G (F19), I_x = ρ ∫y² dA + m d²/12, I_y likewise.
  const double depth = b.mass * kPrismDepth * kPrismDepth / 12.0;
  if (b.shape == Shape::Box) {  // F19 as printed: ρ ∫x² dA = m l²/12
    const double xx = b.mass * b.size.x() * b.size.x() / 12.0, yy = b.mass * b.size.y() * b.size.y() / 12.0;
    return btVector3(yy + depth, xx + depth, xx + yy);
  }
  const OutlineMoments m = moments(b.vertices);
  const double density = b.mass / m.area;
  return btVector3(density * m.yy + depth, density * m.xx + depth, density * (m.xx + m.yy));
}

void applyPointForce(btRigidBody& body, const PointForce& f) {
  // F18: F at the body point p has the moment (R p) × F about G; applyForce adds both (and the factors apply).
  const btMatrix3x3& turn = body.getWorldTransform().getBasis();
  btVector3 force(f.force.x(), f.force.y(), 0.0);
  if (f.frame == ForceFrame::Body) force = turn * force;
  body.applyForce(force, turn * btVector3(f.point.x(), f.point.y(), 0.0));
}

double planarAngle(const btTransform& t) {
  const btMatrix3x3& r = t.getBasis();
  return std::atan2(r[1].x(), r[0].x());  // R = [[cos, -sin], [sin, cos]] in its xy block
}

double wrapAngle(double a) {
  double w = std::remainder(a, 2.0 * kPi);  // in [-π, π]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

void UnwrappedAngle::update(const btTransform& t) {
  // A Bullet step turns at most π/4 (btTransformUtil.h:53), so the wrapped change is the true one.
  const double now = planarAngle(t);
  angle_ += wrapAngle(now - wrapped_);
  wrapped_ = now;
}

}  // namespace pba::adapters
