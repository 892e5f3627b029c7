// SPDX-License-Identifier: MIT
// Contact instants from closed forms: pairs (relative motion is linear: gravity cancels), planes (a
// quadratic), triangles (the plane's roots, then the inside test), static spheres (a quartic, bracketed on a
// fine grid then bisected to rounding).
#include "crosscheck/oracle/analytic_events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pba::crosscheck {
namespace {
constexpr double kNone = std::numeric_limits<double>::infinity();
enum Kind { kPair = 0, kPlane = 1, kSphere = 2, kTriangle = 3 };

Vec3 ballistic(const BodyState& s, const Vec3& g, double tau) {
  return s.position + s.velocity * tau + 0.5 * tau * tau * g;
}

// First τ ≥ 0 with s0 + u τ + ½ a τ² = 0 while moving to s < 0; kNone if none. A point in contact (s0 ≤ 0: an event
// just resolved, or the loader's overlap allowance) gives 0 when it moves in, or rests there pulled in (a < 0, u = 0:
// apply() refuses that); one leaving it (u > 0) comes back at the larger root, which the general case finds.
double quadraticContact(double s0, double u, double a) {
  if (s0 <= 0.0 && (u < 0.0 || (u == 0.0 && a < 0.0))) return 0.0;
  std::vector<double> roots;
  if (a == 0.0) {
    if (u != 0.0) roots.push_back(-s0 / u);
  } else {
    const double disc = u * u - 2.0 * a * s0;
    if (disc < 0.0) return kNone;
    const double q = -(u + std::copysign(std::sqrt(disc), u));
    roots = {q / a, q != 0.0 ? 2.0 * s0 / q : q / a};
  }
  double best = kNone;
  for (double r : roots)
    if (r >= 0.0 && u + a * r < 0.0) best = std::min(best, r);
  return best;
}

// Whether p, projected on the plane of triangle abc, lands inside it or on an edge: its barycentric coordinates
// (u, v) along b − a and c − a, from the normal equations of p − a ≈ u (b − a) + v (c − a), are ≥ 0 with u + v ≤ 1.
// The harness's own test, not core's (whose same-side test uses edge cross products).
bool landsInTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, d = p - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), r1 = d.dot(e1), r2 = d.dot(e2);
  const double det = g11 * g22 - g12 * g12;  // > 0 for a triangle that is not degenerate (the loader's rule)
  const double u = (g22 * r1 - g12 * r2) / det, v = (g11 * r2 - g12 * r1) / det;
  return u >= 0.0 && v >= 0.0 && u + v <= 1.0;
}

// Pair: |d0 + w τ| = R with d0·w < 0; relative motion is linear because both fall alike.
double pairContact(const Vec3& d0, const Vec3& w, double R) {
  const double b = d0.dot(w), c = d0.squaredNorm() - R * R, a = w.squaredNorm();
  if (b >= 0.0) return kNone;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - a * c;
  if (disc < 0.0) return kNone;
  return c / (-b + std::sqrt(disc));  // the smaller root, in its stable form
}
}  // namespace

bool EventSimulation::fits(const Scene& scene, std::string* why) {
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (scene.dampingOf(i) > 0.0) return *why = "no closed form for contacts under F7 drag", false;
  }
  if (scene.bodies.size() > kMaxBodies)
    return *why = "the event-exact oracle follows at most " + std::to_string(kMaxBodies) + " bodies", false;
  return true;
}

void EventSimulation::build(const Scene& scene, double horizon) {
  scene_ = scene;
  Snapshot s{0.0, {}};
  for (const Body& b : scene.bodies) s.bodies.push_back({b.position, b.velocity, 0.0, 0.0});
  snapshots_ = {s};
  while (true) {
    int kind = 0;
    std::size_t a = 0, b = 0;
    const double tau = nextEvent(snapshots_.back(), horizon - snapshots_.back().t, &kind, &a, &b);
    if (tau == kNone) return;
    if (snapshots_.size() > kMaxEvents)
      throw std::invalid_argument("more than " + std::to_string(kMaxEvents) + " contact events before t = " +
                                  std::to_string(snapshots_.back().t) + " s (Zeno bounces?): no event-exact answer");
    Snapshot next{snapshots_.back().t + tau, snapshots_.back().bodies};
    for (BodyState& st : next.bodies) {
      st.position = ballistic(st, scene.gravity, tau);
      st.velocity += scene.gravity * tau;
    }
    apply(next, kind, a, b);
    snapshots_.push_back(std::move(next));
  }
}

double EventSimulation::nextEvent(const Snapshot& s, double horizon, int* kind, std::size_t* a, std::size_t* b) const {
  const Scene& sc = scene_;
  double best = kNone;
  auto consider = [&](double tau, int k, std::size_t i, std::size_t j) {
    if (tau <= horizon && tau < best) best = tau, *kind = k, *a = i, *b = j;
  };
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const BodyState& bi = s.bodies[i];
    const double r = sc.bodies[i].radius;
    for (std::size_t j = i + 1; j < s.bodies.size(); ++j) {
      if (r == 0.0 && sc.bodies[j].radius == 0.0) continue;  // two points never meet
      consider(
          pairContact(s.bodies[j].position - bi.position, s.bodies[j].velocity - bi.velocity, r + sc.bodies[j].radius),
          kPair, i, j);
    }
    for (std::size_t k = 0; k < sc.planes.size(); ++k) {
      const Plane& p = sc.planes[k];
      consider(quadraticContact((bi.position - p.point).dot(p.normal) - r, bi.velocity.dot(p.normal),
                                sc.gravity.dot(p.normal)),
               kPlane, i, k);
    }
    for (std::size_t k = 0; k < sc.triangles.size(); ++k) {  // the plane's crossing, then the inside test
      const Triangle& t = sc.triangles[k];
      const Vec3 n = t.normal();
      const double tau = quadraticContact((bi.position - t.a).dot(n) - r, bi.velocity.dot(n), sc.gravity.dot(n));
      if (tau != kNone && landsInTriangle(ballistic(bi, sc.gravity, tau), t.a, t.b, t.c))
        consider(tau, kTriangle, i, k);
    }
    for (std::size_t k = 0; k < sc.staticSpheres.size(); ++k)
      consider(sphereContact(bi, i, k, std::min(horizon, best)), kSphere, i, k);
  }
  return best;
}

// First contact of body i with static sphere k before `end`: 0 if touching and not leaving; otherwise the first
// sign change of the gap on a grid finer than a step, after the gap has opened (a body that just bounced starts at a
// gap of 0 or a rounding below it), bisected to rounding.
double EventSimulation::sphereContact(const BodyState& bi, std::size_t i, std::size_t k, double end) const {
  const Scene& sc = scene_;
  const StaticSphere& ss = sc.staticSpheres[k];
  const double r = sc.bodies[i].radius;
  auto f = [&](double tau) { return (ballistic(bi, sc.gravity, tau) - ss.center).norm() - ss.radius - r; };
  const Vec3 d = bi.position - ss.center;
  bool open = f(0.0) > 0.0;
  if (!open && (d.dot(bi.velocity) < 0.0 || (d.dot(bi.velocity) == 0.0 && d.dot(sc.gravity) < 0.0))) return 0.0;
  const double h = sc.timeStep / 8.0;
  for (double t0 = 0.0; t0 < end; t0 += h) {
    const double t1 = std::min(t0 + h, end);
    if (!open || f(t1) > 0.0) {
      open = open || f(t1) > 0.0;
      continue;
    }
    double lo = t0, hi = t1;
    for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return hi;
  }
  return kNone;
}

void EventSimulation::apply(Snapshot& s, int kind, std::size_t a, std::size_t b) const {
  const Scene& sc = scene_;
  BodyState& p = s.bodies[a];
  if (kind == kPair) {
    // F14 along the unit normal at the contact instant (the printed N, normalised): exact for spheres.
    BodyState& q = s.bodies[b];
    const Vec3 n = (q.position - p.position).normalized();
    const double ia = 1.0 / sc.bodies[a].mass, ib = 1.0 / sc.bodies[b].mass;
    const double e = sc.material(sc.bodies[a].name, sc.bodies[b].name).restitution;
    const double j = -(1.0 + e) * (q.velocity - p.velocity).dot(n) / (ia + ib);
    p.velocity -= j * ia * n;
    q.velocity += j * ib * n;
    return;
  }
  const bool plane = kind == kPlane, triangle = kind == kTriangle;
  const Vec3 n =
      plane ? sc.planes[b].normal
            : (triangle ? sc.triangles[b].normal() : Vec3((p.position - sc.staticSpheres[b].center).normalized()));
  const std::string& other = plane ? sc.planes[b].name : (triangle ? sc.triangles[b].name : sc.staticSpheres[b].name);
  const double e = sc.material(sc.bodies[a].name, other).restitution;
  p.velocity -= (1.0 + e) * p.velocity.dot(n) * n;  // F11 at the exact instant
  // Left on the collider with gravity pressing it on (a start at rest on it, or e = 0): a resting contact, whose
  // force this oracle does not model; following the flight would sink the body through it, so it refuses.
  if (p.velocity.dot(n) <= 0.0 && sc.gravity.dot(n) < 0.0)
    throw std::invalid_argument("body '" + sc.bodies[a].name + "' rests on '" + other +
                                "' at t = " + std::to_string(s.t) +
                                " s (no normal speed left after the contact): the event-exact oracle follows flights "
                                "and impacts, not resting contact");
}

std::vector<BodyState> EventSimulation::at(double t) const {
  auto it =
      std::upper_bound(snapshots_.begin(), snapshots_.end(), t, [](double v, const Snapshot& s) { return v < s.t; });
  const Snapshot& s = *(it == snapshots_.begin() ? it : it - 1);
  std::vector<BodyState> out = s.bodies;
  const double tau = t - s.t;
  for (BodyState& st : out) {
    st.position = ballistic(st, scene_.gravity, tau);
    st.velocity += scene_.gravity * tau;
  }
  return out;
}

}  // namespace pba::crosscheck
