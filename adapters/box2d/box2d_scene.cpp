// SPDX-License-Identifier: MIT
// Which scenes Box2D can express: 2D circles, boxes and convex polygons (F17–F20) among planes and static spheres.
#include "adapters/box2d/box2d_scene.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "adapters/box2d/convert.h"
#include "adapters/planar_scene.h"

namespace pba::adapters {
namespace {

constexpr PlanarEngineWords kWords{"Box2D", "world", "edge"};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Within float's range with a margin (3.4e38 overflows; products of two such values must not): |x| <= 1e30.
bool inFloatRange(double x) { return std::abs(x) <= 1e30; }
bool inFloatRange(const Vec3& v) { return v.cwiseAbs().maxCoeff() <= 1e30; }

/// Why Box2D cannot take a box or polygon of this area (empty if it can): b2PolygonShape::ComputeMass and
/// ComputeCentroid assert area > b2_epsilon (1.19e-7 m², in float), so 10 times that is the least taken; and a
/// sliver whose float round-off (6e-8 of its size d, squared) is not under 1e-3 of its area would make Set's float
/// hull drop a vertex or degenerate (an assertion too).
std::string areaProblem(const std::string& what, double area, double size) {
  const double least = 10.0 * b2_epsilon;
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.3g", area);
  if (!(area >= least))
    return what + " has an area of " + shown +
           " m^2; Box2D computes its mass in float and needs at "
           "least 10 b2_epsilon = 1.2e-6 m^2 (it asserts area > b2_epsilon)";
  if (!(area >= 1e-4 * size * size))
    return what + " is a sliver (area below 1e-4 of its size squared): Box2D's float hull would degenerate";
  return {};
}

/// Why Box2D cannot take this outline as the polygon it is (empty if it can). b2PolygonShape::Set builds a convex
/// hull: it would silently drop collinear, reflex or welded vertices (closer than b2_linearSlop/2), so those are
/// refused here, and the hull it builds must keep every vertex.
std::string polygonProblem(const Body& b) {
  const std::vector<Vec2>& v = b.vertices;
  const std::size_t n = v.size();
  const std::string what = "polygon '" + b.name + "'";
  if (n < 3) return what + " needs at least 3 vertices";
  if (n > b2_maxPolygonVertices)
    return what + " has " + std::to_string(n) +
           " vertices; Box2D allows at most b2_maxPolygonVertices = " + std::to_string(b2_maxPolygonVertices);
  double extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 edge = v[(i + 1) % n] - v[i];
    const Vec2 next = v[(i + 2) % n] - v[(i + 1) % n];
    if (!(cross2(edge, next) > 0.0)) return what + " is not strictly convex and counter-clockwise";
    extent = std::max(extent, v[i].norm());
  }
  // Before Set, which asserts when its float hull degenerates: an area Box2D can take (areaProblem).
  const std::string area = areaProblem(what, outlineArea(v), 2.0 * extent);
  if (!area.empty()) return area;
  const double weld = 0.5 * b2_linearSlop;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if ((v[i] - v[j]).norm() < weld) return what + " has two vertices closer than b2_linearSlop/2 = 2.5 mm";
  // Scene contract: the area centroid is the origin, so that position is the centre of mass G.
  Vec2 c = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) c += cross2(v[i], v[(i + 1) % n]) * (v[i] + v[(i + 1) % n]);
  c /= 3.0 * 2.0 * outlineArea(v);
  if (!(c.norm() <= 1e-9 * (1.0 + extent))) return what + " has its vertices' area centroid away from the origin";
  b2Vec2 points[b2_maxPolygonVertices];
  for (std::size_t i = 0; i < n; ++i) points[i] = toB2(v[i]);
  b2PolygonShape shape;
  shape.Set(points, static_cast<int32>(n));
  if (shape.m_count != static_cast<int32>(n))
    return what + ": Box2D's hull keeps " + std::to_string(shape.m_count) + " of its " + std::to_string(n) +
           " vertices (nearly collinear ones are dropped in float)";
  return {};
}

std::string bodyProblem(const Body& b, double dt) {
  const std::string what = "body '" + b.name + "'";
  if (b.shape == Shape::Particle)
    return what +
           " is a particle: Box2D has no point body, and a small circle would still meet the edges at "
           "b2_polygonRadius = 0.01 m (use a sphere, box or polygon)";
  if (std::string state = planarBodyStateProblem(b, kWords); !state.empty()) return state;
  // Box2D keeps them in float: beyond its range b2Body's constructor asserts (bd->position.IsValid()).
  if (!inFloatRange(b.position) || !inFloatRange(b.velocity) || !inFloatRange(b.mass) ||
      !inFloatRange(b.radius + b.size.norm()))
    return what +
           " has a position, velocity, mass or size beyond what Box2D's float holds here (|x| <= 1e30; "
           "float overflows at 3.4e38)";
  // Box2D clamps the motion of one step (b2_common.h:95,100), which would change the scene's physics silently.
  if (!(b.velocity.norm() * dt <= b2_maxTranslation))
    return what + " moves more than b2_maxTranslation = 2 m in one step; Box2D would clamp its speed";
  if (!(std::abs(b.angularVelocity) * dt <= b2_maxRotation))
    return what + " turns more than b2_maxRotation = pi/2 in one step; Box2D would clamp its spin";
  if (b.shape == Shape::Sphere && !(b.radius > 0.0)) return "sphere '" + b.name + "' needs radius > 0";
  if (b.shape == Shape::Box && !(b.size.x() > 0.0 && b.size.y() > 0.0))
    return "box '" + b.name + "' needs both sides > 0";
  if (b.shape == Shape::Box) return areaProblem("box '" + b.name + "'", b.size.x() * b.size.y(), b.size.norm());
  if (b.shape == Shape::Polygon) return polygonProblem(b);
  return {};
}

std::string sceneProblem(const Scene& s) {
  if (std::string frame = planarFrameProblem(s, kWords); !frame.empty()) return frame;
  if (s.hasPairForces())
    return "springs (F8) and attractions (F9) are not set up for Box2D: its b2DistanceJoint is a soft constraint, "
           "not F8, and it has no attraction; the scenes with them are 3D scenes of particles and spheres";
  for (const Body& b : s.bodies)
    if (std::string reason = bodyProblem(b, s.timeStep); !reason.empty()) return reason;
  if (std::string forces = pointForcesProblem(s); !forces.empty()) return forces;
  return planarStaticsProblem(s, kWords);
}

}  // namespace

double outlineArea(const std::vector<Vec2>& outline) {
  double twice = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) twice += cross2(outline[i], outline[(i + 1) % outline.size()]);
  return 0.5 * twice;
}

bool checkBox2dScene(const Scene& scene, std::string* why) {
  const std::string reason = sceneProblem(scene);
  if (why && !reason.empty()) *why = reason;
  return reason.empty();
}

}  // namespace pba::adapters
