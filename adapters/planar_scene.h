// SPDX-License-Identifier: MIT
// What every 2D engine here asks of a scene before it can express it (Box2D, Chipmunk2D): a 2D scene with its
// gravity, bodies, point forces and statics in the xy plane. Each engine adds its own limits (shapes, ranges).
#pragma once
#include <cmath>
#include <string>
#include <unordered_set>

#include "core/api/scene.h"

namespace pba::adapters {

/// The names of a 2D engine in its messages: "Box2D", "world" and "edge", or "Chipmunk2D", "space" and "segment".
struct PlanarEngineWords {
  const char* engine;     ///< its name
  const char* container;  ///< what holds its bodies
  const char* planeAs;    ///< what a plane becomes in it
};

/// Why the scene's frame is not one of a 2D engine (empty if it is): dimension 2, dt > 0, gravity in the plane.
inline std::string planarFrameProblem(const Scene& s, const PlanarEngineWords& w) {
  if (s.dimension != 2)
    return std::string(w.engine) + " is a 2D engine and the scene has dimension " + std::to_string(s.dimension);
  if (!(s.timeStep > 0.0)) return "timeStep must be > 0";
  if (!(s.gravity.z() == 0.0) || !s.gravity.allFinite()) return "gravity must be finite and in the xy plane (z = 0)";
  return {};
}

/// Why a body's mass and state cannot be a 2D engine's (empty if they can): mass > 0, in the xy plane, finite.
inline std::string planarBodyStateProblem(const Body& b, const PlanarEngineWords& w) {
  const std::string what = "body '" + b.name + "'";
  if (!(b.mass > 0.0)) return what + " needs mass > 0";
  if (!(b.position.z() == 0.0) || !(b.velocity.z() == 0.0))
    return what + " must lie and move in the xy plane (position z and velocity z = 0) for " + w.engine;
  if (!b.position.allFinite() || !b.velocity.allFinite() || !std::isfinite(b.angle) ||
      !std::isfinite(b.angularVelocity))
    return what + " has a non-finite position, velocity, angle or angular velocity";
  return {};
}

/// Why a point force cannot be applied (empty if every one can): on a body of the scene, finite.
inline std::string pointForcesProblem(const Scene& s) {
  std::unordered_set<std::string> names;
  for (const Body& b : s.bodies) names.insert(b.name);
  for (const PointForce& f : s.pointForces) {
    if (names.count(f.body) == 0) return "point force on '" + f.body + "': no body has that name";
    if (!f.force.allFinite() || !f.point.allFinite()) return "point force on '" + f.body + "' is not finite";
  }
  return {};
}

/// Why the statics cannot be a 2D engine's (empty if they can): no triangle, planes with a normal in the xy plane
/// (each becomes an edge or segment), static spheres centred at z = 0.
inline std::string planarStaticsProblem(const Scene& s, const PlanarEngineWords& w) {
  if (!s.triangles.empty())
    return "triangle '" + s.triangles[0].name + "': static triangles are 3D surfaces; a 2D " + w.engine + " " +
           w.container + " has none (use a plane, which becomes " + (w.planeAs[0] == 'e' ? "an " : "a ") + w.planeAs +
           ")";
  for (const Plane& p : s.planes) {
    if (!(p.normal.z() == 0.0) || !(p.normal.head<2>().norm() > 0.0))
      return "plane '" + p.name + "' needs a non-zero normal in the xy plane (z = 0) to be a " + w.engine + " " +
             w.planeAs;
    if (!p.point.head<2>().allFinite()) return "plane '" + p.name + "' has a non-finite point";
  }
  for (const StaticSphere& q : s.staticSpheres) {
    if (!(q.center.z() == 0.0)) return "static sphere '" + q.name + "' must have its centre at z = 0";
    if (!(q.radius > 0.0)) return "static sphere '" + q.name + "' needs radius > 0";
  }
  return {};
}

}  // namespace pba::adapters
