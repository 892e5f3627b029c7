// SPDX-License-Identifier: MIT
// Which scenes Chipmunk2D can express: 2D circles, boxes and convex polygons (F17–F20) among planes and static
// circles. Chipmunk's cpFloat is a double here (CP_USE_DOUBLES, chipmunk_types.h), so no float ranges apply.
#include "adapters/chipmunk/chipmunk_scene.h"

#include <cmath>
#include <string>
#include <unordered_set>

namespace pba::adapters {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Why the polygon cannot be a cpPolyShapeNewRaw (empty if it can): Raw takes the vertices as given, which must
/// be convex and counter-clockwise (cpPolyShapeNew would build a hull and may drop or reorder them).
std::string polygonProblem(const Body& b) {
  const std::vector<Vec2>& v = b.vertices;
  const std::size_t n = v.size();
  const std::string what = "polygon '" + b.name + "'";
  if (n < 3) return what + " needs at least 3 vertices";
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite()) return what + " has a non-finite vertex";
    const Vec2 edge = v[(i + 1) % n] - v[i];
    const Vec2 next = v[(i + 2) % n] - v[(i + 1) % n];
    if (!(cross2(edge, next) > 0.0)) return what + " is not strictly convex and counter-clockwise";
  }
  return {};
}

std::string bodyProblem(const Body& b) {
  const std::string what = "body '" + b.name + "'";
  if (b.shape == Shape::Particle)
    return what +
           " is a particle: Chipmunk2D has no point shape, and no 2D scene of the suite has one (use a "
           "sphere, box or polygon)";
  if (!(b.mass > 0.0)) return what + " needs mass > 0";
  if (!(b.position.z() == 0.0) || !(b.velocity.z() == 0.0))
    return what + " must lie and move in the xy plane (position z and velocity z = 0) for Chipmunk2D";
  if (!b.position.allFinite() || !b.velocity.allFinite() || !std::isfinite(b.angle) ||
      !std::isfinite(b.angularVelocity))
    return what + " has a non-finite position, velocity, angle or angular velocity";
  if (b.shape == Shape::Sphere && !(b.radius > 0.0)) return "sphere '" + b.name + "' needs radius > 0";
  if (b.shape == Shape::Box && !(b.size.x() > 0.0 && b.size.y() > 0.0))
    return "box '" + b.name + "' needs both sides > 0";
  if (b.shape == Shape::Polygon) return polygonProblem(b);
  return {};
}

std::string staticsProblem(const Scene& s) {
  if (!s.triangles.empty())
    return "triangle '" + s.triangles[0].name +
           "': static triangles are 3D surfaces; a 2D Chipmunk2D space has none (use a plane, which becomes a "
           "segment)";
  for (const Plane& p : s.planes) {
    if (!(p.normal.z() == 0.0) || !(p.normal.head<2>().norm() > 0.0))
      return "plane '" + p.name + "' needs a non-zero normal in the xy plane (z = 0) to be a Chipmunk2D segment";
    if (!p.point.head<2>().allFinite()) return "plane '" + p.name + "' has a non-finite point";
  }
  for (const StaticSphere& q : s.staticSpheres) {
    if (!(q.center.z() == 0.0)) return "static sphere '" + q.name + "' must have its centre at z = 0";
    if (!(q.radius > 0.0)) return "static sphere '" + q.name + "' needs radius > 0";
  }
  return {};
}

std::string sceneProblem(const Scene& s) {
  if (s.dimension != 2) return "Chipmunk2D is a 2D engine and the scene has dimension " + std::to_string(s.dimension);
  if (!(s.timeStep > 0.0)) return "timeStep must be > 0";
  if (!(s.gravity.z() == 0.0) || !s.gravity.allFinite()) return "gravity must be finite and in the xy plane (z = 0)";
  if (s.hasPairForces())
    return "springs (F8) and attractions (F9) are not set up for Chipmunk2D: its cpDampedSpring is F8 but the "
           "scenes with springs or attractions are 3D scenes of particles and spheres";
  std::unordered_set<std::string> names;
  for (const Body& b : s.bodies) {
    names.insert(b.name);
    const std::string reason = bodyProblem(b);
    if (!reason.empty()) return reason;
  }
  for (const PointForce& f : s.pointForces) {
    if (names.count(f.body) == 0) return "point force on '" + f.body + "': no body has that name";
    if (!f.force.allFinite() || !f.point.allFinite()) return "point force on '" + f.body + "' is not finite";
  }
  return staticsProblem(s);
}

}  // namespace

bool checkChipmunkScene(const Scene& scene, std::string* why) {
  const std::string reason = sceneProblem(scene);
  if (why && !reason.empty()) *why = reason;
  return reason.empty();
}

}  // namespace pba::adapters
