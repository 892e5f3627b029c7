// SPDX-License-Identifier: MIT
// Which scenes Chipmunk2D can express: 2D circles, boxes and convex polygons (F17–F20) among planes and static
// circles. Chipmunk's cpFloat is a double here (CP_USE_DOUBLES, chipmunk_types.h), so no float ranges apply.
#include "adapters/chipmunk/chipmunk_scene.h"

#include <cmath>
#include <string>

#include "adapters/planar_scene.h"

namespace pba::adapters {
namespace {

constexpr PlanarEngineWords kWords{"Chipmunk2D", "space", "segment"};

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
  if (std::string state = planarBodyStateProblem(b, kWords); !state.empty()) return state;
  if (b.shape == Shape::Sphere && !(b.radius > 0.0)) return "sphere '" + b.name + "' needs radius > 0";
  if (b.shape == Shape::Box && !(b.size.x() > 0.0 && b.size.y() > 0.0))
    return "box '" + b.name + "' needs both sides > 0";
  if (b.shape == Shape::Polygon) return polygonProblem(b);
  return {};
}

std::string sceneProblem(const Scene& s) {
  if (std::string frame = planarFrameProblem(s, kWords); !frame.empty()) return frame;
  if (s.hasPairForces())
    return "springs (F8) and attractions (F9) are not set up for Chipmunk2D: its cpDampedSpring is F8 but the "
           "scenes with springs or attractions are 3D scenes of particles and spheres";
  for (const Body& b : s.bodies)
    if (std::string reason = bodyProblem(b); !reason.empty()) return reason;
  if (std::string forces = pointForcesProblem(s); !forces.empty()) return forces;
  return planarStaticsProblem(s, kWords);
}

}  // namespace

bool checkChipmunkScene(const Scene& scene, std::string* why) {
  const std::string reason = sceneProblem(scene);
  if (why && !reason.empty()) *why = reason;
  return reason.empty();
}

}  // namespace pba::adapters
