// SPDX-License-Identifier: MIT
// Bodies that would meet a one-sided triangle other than from its free side, refused at load (docs/scenes.md).
// Core and analytic see a triangle as the course does (the plane crossing, then the inside test) and only from the
// side its normal (b - a) x (c - a) points to; Bullet's and ODE's sphere-triangle tests are two-sided. A body that
// starts behind one, or reaches it from behind or through an edge while straddling its plane, passes through in
// core and analytic, bounces in Bullet and is thrown out by ODE: the engines would judge different scenes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck::detail {
namespace {
// m: a start closer than this to the free side's contact counts as on it (as the start overlap's slack).
constexpr double kSideSlack = 1e-9;
constexpr double kNever = std::numeric_limits<double>::infinity();

/// The path a body follows until its first contact: x(t) = x0 + v0 t + g t²/2 (gravity only, F6).
struct Path {
  Vec3 x0, v0, g;
  Vec3 at(double t) const { return x0 + v0 * t + 0.5 * g * t * t; }
  Vec3 velocity(double t) const { return v0 + g * t; }
};

/// The roots in [0, until] of f(t) = (x(t) - p)·m - level, a quadratic in t, in increasing order.
std::vector<double> crossings(const Path& path, const Vec3& p, const Vec3& m, double level, double until) {
  const double a = 0.5 * path.g.dot(m), b = path.v0.dot(m), c = (path.x0 - p).dot(m) - level;
  std::vector<double> roots;
  if (a == 0.0) {
    if (b != 0.0) roots.push_back(-c / b);
  } else if (const double disc = b * b - 4.0 * a * c; disc >= 0.0) {
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // the stable form of both roots
    roots.push_back(q / a);
    if (q != 0.0) roots.push_back(c / q);
  }
  std::vector<double> in;
  for (double t : roots)
    if (t >= 0.0 && t <= until) in.push_back(t);
  std::sort(in.begin(), in.end());
  return in;
}

/// A triangle's free-side normal and the inward normals of the walls of its prism along that normal (one per edge).
struct Prism {
  Vec3 n;
  std::array<Vec3, 3> corner, inward;
  explicit Prism(const Triangle& t) : n(t.normal()), corner{t.a, t.b, t.c} {
    for (int e = 0; e < 3; ++e) inward[e] = n.cross(corner[(e + 1) % 3] - corner[e]).normalized();
  }
  double height(const Vec3& x) const { return (x - corner[0]).dot(n); }
  /// Whether x projects inside the triangle (edges included, within round-off), skipping wall `except`.
  bool inside(const Vec3& x, int except = -1) const {
    for (int e = 0; e < 3; ++e)
      if (e != except && (x - corner[e]).dot(inward[e]) < -kSideSlack) return false;
    return true;
  }
};

/// How a body's path first meets a triangle's prism: the time (kNever: not within the run) and the way.
enum class Meeting { Front, Behind, Edge };
struct FirstMeeting {
  double t = kNever;
  Meeting way = Meeting::Front;
};

/// The first time the path touches the triangle: its front (centre r above the plane, moving down), its back (r
/// below, moving up) or an edge wall while the body straddles the plane (|height| < r), all within the outline.
FirstMeeting firstMeeting(const Path& path, double r, const Prism& prism, double until) {
  FirstMeeting first;
  auto consider = [&](double t, Meeting way) {
    if (t < first.t) first = {t, way};
  };
  for (double t : crossings(path, prism.corner[0], prism.n, r, until))
    if (path.velocity(t).dot(prism.n) < 0.0 && prism.inside(path.at(t))) consider(t, Meeting::Front);
  for (double t : crossings(path, prism.corner[0], prism.n, -r, until))
    if (path.velocity(t).dot(prism.n) > 0.0 && prism.inside(path.at(t))) consider(t, Meeting::Behind);
  for (int e = 0; e < 3 && r > 0.0; ++e)
    for (double t : crossings(path, prism.corner[e], prism.inward[e], 0.0, until))
      if (path.velocity(t).dot(prism.inward[e]) > 0.0 && std::abs(prism.height(path.at(t))) < r - kSideSlack &&
          prism.inside(path.at(t), e))
        consider(t, Meeting::Edge);
  return first;
}

/// The first time the path lands on one of the scene's planes (which ends the ballistic path), kNever if none.
double firstPlaneContact(const Scene& s, const Path& path, double r) {
  double first = kNever;
  for (const Plane& p : s.planes) {
    const Vec3 n = p.normal.normalized();
    for (double t : crossings(path, p.point, n, r, s.duration()))
      if (path.velocity(t).dot(n) < 0.0) first = std::min(first, t);
  }
  return first;
}

std::string shortest(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const char* kWhy =
    ": core and analytic see a triangle only from its free side (the side (b - a) x (c - a) points to) and let "
    "the body through, while Bullet and ODE, whose sphere-triangle tests are two-sided, bounce it or throw it "
    "out, so the engines would run different scenes; start the body on the free side, or list the vertices in "
    "the other order to turn the triangle";
}  // namespace

// A body that starts behind a triangle within its outline, or whose path (gravity only, until its first contact
// with a plane or the front of a triangle) reaches one from behind or through an edge (docs/scenes.md).
void checkTriangleSides(const Scene& s, const StartPositions& at, Problems& problems) {
  if (at.bodies.size() != s.bodies.size() || s.triangles.empty()) return;  // a body failed to read: reported
  std::vector<Prism> prisms;
  for (const Triangle& t : s.triangles) prisms.emplace_back(t);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    if (isRigid2D(b)) continue;  // boxes and polygons never meet triangles (no engine runs the pair)
    const Path path{b.position, b.velocity, s.gravity};
    const std::string key = "bodies[" + std::to_string(i) + "].position", who = "'" + b.name + "' ";
    FirstMeeting first;
    std::size_t which = 0;
    for (std::size_t k = 0; k < prisms.size(); ++k) {
      const double h = prisms[k].height(b.position);
      if (prisms[k].inside(b.position) && h < b.radius - kSideSlack) {
        const bool behind = h <= -b.radius;
        problems.add(
            at.bodies[i], key,
            who + "starts " + (behind ? shortest(-h) + " m behind" : std::string("overlapping")) +
                " the one-sided triangle '" + s.triangles[k].name + "'" +
                (behind ? std::string()
                        : " (its centre " + shortest(h) + " m over its plane, radius " + shortest(b.radius) + " m)") +
                ", within its outline" + kWhy);
        which = prisms.size();
        break;
      }
      const FirstMeeting m = firstMeeting(path, b.radius, prisms[k], s.duration());
      if (m.t < first.t) {
        first = m;
        which = k;
      }
    }
    if (which == prisms.size() || first.way == Meeting::Front || first.t >= firstPlaneContact(s, path, b.radius))
      continue;
    problems.add(at.bodies[i], key,
                 who + "would reach the one-sided triangle '" + s.triangles[which].name + "' " +
                     (first.way == Meeting::Behind ? "from behind" : "through an edge, straddling its plane,") +
                     " at t = " + shortest(first.t) +
                     " s (its path from the start under gravity, before it touches a plane or the front of a "
                     "triangle)" +
                     kWhy);
  }
}

}  // namespace pba::crosscheck::detail
