// SPDX-License-Identifier: MIT
// What the engine adapters share: the profile choice, how a particle (F10) becomes an engine body, object ids
// and O(1) pair-material lookups (F11).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/api/scene.h"

namespace pba::adapters {

/// Which settings an adapter uses (docs/findings.md, §7).
enum class EngineProfile {
  Textbook,  ///< settings chosen so the engine reproduces the course's contact model
  Defaults,  ///< the engine as a user gets it out of the box (its demos, its defaults)
};

/// m; engines have no point shape, so a particle is a sphere this small, colliding with copies of the static
/// objects moved back by this much (planes and triangles along their normal, static spheres shrunk): its centre
/// then touches the true surface, as in F10.
inline constexpr double kParticleRadius = 1e-3;

inline bool isParticle(const Body& b) { return b.shape == Shape::Particle; }
/// Radius the engine's sphere gets, in m.
inline double collisionRadius(const Body& b) { return isParticle(b) ? kParticleRadius : b.radius; }
inline bool hasParticle(const Scene& s) {
  for (const Body& b : s.bodies)
    if (isParticle(b)) return true;
  return false;
}

/// Checks every adapter needs before building a world; on failure writes the reason to `why`. Boxes and polygons
/// are refused unless `acceptRigid2D` (Bullet, which checks their outlines itself; ODE keeps refusing them).
inline bool checkSceneShapes(const Scene& s, std::string* why, bool acceptRigid2D = false) {
  std::string reason;
  if (!(s.timeStep > 0.0)) reason = "timeStep must be > 0";
  for (const Body& b : s.bodies) {
    if (!reason.empty()) break;
    if (!(b.mass > 0.0)) reason = "body '" + b.name + "' needs mass > 0";
    else if (isRigid2D(b)) {
      if (!acceptRigid2D) reason = "'" + b.name + "' is a 2D box or polygon; this adapter runs particles and spheres";
    } else if (!isParticle(b) && !(b.radius > 0.0)) reason = "sphere '" + b.name + "' needs radius > 0";
  }
  for (const Plane& p : s.planes)
    if (reason.empty() && !(p.normal.norm() > 0.0)) reason = "plane '" + p.name + "' has a zero normal";
  // A particle meets a static sphere shrunk by kParticleRadius, which must keep a positive radius.
  const double minRadius = hasParticle(s) ? kParticleRadius : 0.0;
  for (const StaticSphere& q : s.staticSpheres)
    if (reason.empty() && !(q.radius > minRadius))
      reason = "static sphere '" + q.name + "' needs radius > " + (minRadius > 0.0 ? "1 mm (particles)" : "0");
  for (const Triangle& t : s.triangles)
    if (reason.empty() && !((t.b - t.a).cross(t.c - t.a).norm() > 0.0))
      reason = "triangle '" + t.name + "' has zero area";
  if (why && !reason.empty()) *why = reason;
  return reason.empty();
}

/// How an adapter builds the scene's planes. The suite always gets Planes (each engine's infinite plane);
/// `crosscheck bench` also times Boxes, the walls as an engine's users build them (docs/bench.md).
enum class WallShape { Planes, Boxes };

/// m: how thick a wall box is (WallShape::Boxes), behind its plane.
inline constexpr double kWallBoxThickness = 1.0;
/// m: how far a wall box reaches past the bodies' bounding box, along its plane, on every side.
inline constexpr double kWallBoxReach = 1.0;

/// A plane as a static box: its inner face lies on the plane, kWallBoxThickness behind it, square along the plane
/// and centred on the point of the plane nearest the bodies' bounding-box centre, so every body that starts
/// within the bounding box, or up to kWallBoxReach beyond it, meets the box where it would meet the plane.
struct WallBox {
  Vec3 center;           ///< m, the box's centre, half a thickness behind the plane
  Vec3 normal;           ///< unit, the plane's: the box's local y axis
  double halfThickness;  ///< m, along the normal
  double halfWidth;      ///< m, along the plane (both directions; in 2D the one in the xy plane)
};
inline WallBox wallBox(const Scene& s, const Plane& p) {
  Vec3 lo = p.point, hi = p.point;
  for (const Body& b : s.bodies) lo = lo.cwiseMin(b.position), hi = hi.cwiseMax(b.position);
  const Vec3 n = p.normal.normalized(), middle = 0.5 * (lo + hi);
  const Vec3 onPlane = middle - n.dot(middle - p.point) * n;
  return {onPlane - 0.5 * kWallBoxThickness * n, n, 0.5 * kWallBoxThickness, 0.5 * (hi - lo).norm() + kWallBoxReach};
}

/// Object ids shared by the adapters: bodies in scene order, then planes, static spheres, triangles.
struct ObjectIds {
  explicit ObjectIds(const Scene& s)
      : bodies(s.bodies.size()),
        planes(s.planes.size()),
        spheres(s.staticSpheres.size()),
        triangles(s.triangles.size()) {}
  std::size_t plane(std::size_t j) const { return bodies + j; }
  std::size_t sphere(std::size_t j) const { return bodies + planes + j; }
  std::size_t triangle(std::size_t j) const { return bodies + planes + spheres + j; }
  std::size_t size() const { return bodies + planes + spheres + triangles; }
  /// Name of object `id` in `s`.
  static const std::string& name(const Scene& s, std::size_t id) {
    if (id < s.bodies.size()) return s.bodies[id].name;
    id -= s.bodies.size();
    if (id < s.planes.size()) return s.planes[id].name;
    id -= s.planes.size();
    if (id < s.staticSpheres.size()) return s.staticSpheres[id].name;
    return s.triangles.at(id - s.staticSpheres.size()).name;
  }
  std::size_t bodies, planes, spheres, triangles;
};

/// The scene's [[materials]] by name id, in O(1) per pair (Scene::material scans every entry). Names that no
/// entry mentions share the id kUnnamed, and every pair with such an object has the default material.
class MaterialIndex {
 public:
  static constexpr int kUnnamed = -1;
  explicit MaterialIndex(const Scene& s) : default_(s.defaultMaterial) {
    for (const Material& m : s.materials) pairs_.emplace(key(intern(m.first), intern(m.second)), m);  // first wins
  }
  /// Name id of `name`, or kUnnamed.
  int nameId(const std::string& name) const {
    const auto it = ids_.find(name);
    return it == ids_.end() ? kUnnamed : it->second;
  }
  /// Material of the pair of name ids (a, b): the scene's entry, or its default material.
  const Material& pair(int a, int b) const {
    if (a == kUnnamed || b == kUnnamed) return default_;
    const auto it = pairs_.find(key(a, b));
    return it == pairs_.end() ? default_ : it->second;
  }
  /// Whether the pair (a, b) has a [[materials]] entry.
  bool listed(int a, int b) const { return a != kUnnamed && b != kUnnamed && pairs_.count(key(a, b)) > 0; }

 private:
  int intern(const std::string& name) { return ids_.emplace(name, static_cast<int>(ids_.size())).first->second; }
  static std::uint64_t key(int a, int b) {
    if (a > b) std::swap(a, b);  // the order of a pair does not matter
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  std::unordered_map<std::string, int> ids_;
  std::unordered_map<std::uint64_t, Material> pairs_;
  Material default_;
};

}  // namespace pba::adapters
