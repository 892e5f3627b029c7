// SPDX-License-Identifier: MIT
// Event-exact 2D rigid bodies (see analytic_rigid.h).
#include "crosscheck/oracle/analytic_rigid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pba::crosscheck {
namespace {
Vec2 xy(const Vec3& v) { return Vec2(v.x(), v.y()); }
constexpr double kLostContact = 1e-9;  // m: deeper than the bisection's round-off, a contact was missed
std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
constexpr double kTouching = 1e-11;  // m: a vertex this close to a plane at a contact instant touches it

}  // namespace

double RigidEventSimulation::angularAcceleration(const Scene& scene, std::size_t i) {
  const Body& b = scene.bodies.at(i);
  if (!isRigid2D(b)) return 0.0;
  double torque = 0.0;  // F18 about G, in the body frame (the moment of a body-frame couple does not change)
  for (const PointForce& f : scene.pointForces)
    if (f.body == b.name) torque += f.point.x() * f.force.y() - f.point.y() * f.force.x();
  return torque / rigidInertia(b);  // F20
}

bool RigidEventSimulation::fits(const Scene& scene, std::string* why) {
  auto no = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (!scene.staticSpheres.empty() || !scene.triangles.empty())
    return no("rigid bodies meet planes and each other only");
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    if (!isRigid2D(b)) return no("no closed form for circles among polygons");
    if (scene.dampingOf(i) > 0.0) return no("no closed form for a rigid body under F7 drag");
    Vec2 net = Vec2::Zero();
    for (const PointForce& f : scene.pointForces) {
      if (f.body != b.name) continue;
      if (f.frame != ForceFrame::Body || f.until < scene.duration())
        return no(
            "a point force other than a body-frame couple applied throughout has no closed form "
            "(the moment changes as the body turns)");
      net += f.force;
    }
    if (net.norm() > 1e-12 * (1.0 + net.norm()))
      return no("the point forces on '" + b.name + "' do not sum to zero: G would follow the turning force");
  }
  return true;
}

std::vector<PlanarBody> RigidEventSimulation::advance(const Snapshot& s, double t) const {
  const double tau = t - s.t;
  const Vec2 g = xy(scene_.gravity);
  std::vector<PlanarBody> out = s.bodies;
  for (std::size_t i = 0; i < out.size(); ++i) {
    PlanarBody& b = out[i];
    b.position += b.velocity * tau + 0.5 * tau * tau * g;  // F2 for G
    b.velocity += g * tau;
    b.angle += b.angularVelocity * tau + 0.5 * alpha_[i] * tau * tau;  // F20 with a constant moment
    b.angularVelocity += alpha_[i] * tau;
  }
  return out;
}

void RigidEventSimulation::gaps(const std::vector<PlanarBody>& b, std::vector<double>& out) const {
  out.clear();
  std::vector<std::vector<Vec2>> world(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) world[i] = placeOutline(b[i].position, b[i].angle, outlines_[i]);
  // One candidate per vertex and plane (a rocking body touches with one corner, then another), then per pair.
  for (std::size_t i = 0; i < b.size(); ++i)
    for (const Plane& p : scene_.planes)
      for (const Vec2& v : world[i]) out.push_back((v - xy(p.point)).dot(xy(p.normal)));
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j) out.push_back(pairGap(world[i], world[j]));
}

void RigidEventSimulation::apply(std::vector<PlanarBody>& b, std::size_t c) const {
  std::vector<Vec2> wi;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (const Plane& p : scene_.planes) {
      if (c >= outlines_[i].size()) {
        c -= outlines_[i].size();
        continue;
      }
      // F23 at the touching vertex that approaches fastest, repeated while one still approaches: at the exact
      // instant only the vertices on the plane can touch (a corner of a rocking box, or two at once).
      const Vec2 n = xy(p.normal);
      const double e = scene_.material(scene_.bodies[i].name, p.name).restitution;
      for (int pass = 0; pass < 32; ++pass) {
        wi = placeOutline(b[i].position, b[i].angle, outlines_[i]);
        std::size_t best = wi.size();
        double fastest = 0.0;
        for (std::size_t k = 0; k < wi.size(); ++k) {
          if ((wi[k] - xy(p.point)).dot(n) > kTouching) continue;
          const double un = normalSpeed(b[i], wi[k], n);
          if (un < fastest) fastest = un, best = k;
        }
        if (best == wi.size()) break;
        planeImpulse(b[i], wi[best], n, e);  // F22, F23
      }
      return;
    }
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j, --c) {
      if (c != 0) continue;
      const PairTouch k = pairTouch(placeOutline(b[i].position, b[i].angle, outlines_[i]),
                                    placeOutline(b[j].position, b[j].angle, outlines_[j]));  // F24, F26
      if (k.overlap)
        pairImpulse(b[i], b[j], k.point, k.normal,
                    scene_.material(scene_.bodies[i].name, scene_.bodies[j].name).restitution);  // F27
      return;
    }
}

RigidEventSimulation::Snapshot RigidEventSimulation::initialState(const Scene& scene) {
  scene_ = scene;
  outlines_.clear();
  alpha_.clear();
  Snapshot s{0.0, {}};
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    outlines_.push_back(outline(b));
    alpha_.push_back(angularAcceleration(scene, i));
    s.bodies.push_back({xy(b.position), xy(b.velocity), b.angle, b.angularVelocity, b.mass, rigidInertia(b)});
  }
  return s;
}

double RigidEventSimulation::contactInstant(double t0, double t1, std::size_t c) const {
  double lo = t0, hi = t1;
  std::vector<double> mid;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++it) {
    const double m = 0.5 * (lo + hi);
    gaps(advance(snapshots_.back(), m), mid);
    (mid[c] > 0.0 ? lo : hi) = m;
  }
  return hi;
}

std::size_t RigidEventSimulation::firstContact(double t0, double t1, const std::vector<double>& after,
                                               const std::vector<bool>& armed, double& tHit) const {
  std::size_t hit = after.size();
  tHit = t1;
  for (std::size_t c = 0; c < after.size(); ++c) {
    if (!armed[c] || after[c] > 0.0) continue;
    const double hi = contactInstant(t0, t1, c);
    if (hi < tHit || hit == after.size()) hit = c, tHit = hi;
  }
  return hit;
}

bool RigidEventSimulation::build(const Scene& scene, double horizon, std::string* why) {
  snapshots_.assign(1, initialState(scene));
  // Scan in quarter steps for a gap turning from > 0 to ≤ 0, then bisect that candidate's instant.
  const double h = scene.timeStep / 4.0;
  std::vector<double> before, after;
  gaps(snapshots_.back().bodies, before);
  for (double gap : before) {
    if (gap <= 0.0) {
      if (why) *why = "bodies start touching or overlapping: a resting contact has no event-exact solution";
      return false;
    }
  }
  std::vector<bool> armed(before.size(), true);
  double t = 0.0;
  while (t < horizon) {
    const double t1 = std::min(horizon, t + h);
    gaps(advance(snapshots_.back(), t1), after);
    double tHit = t1;
    const std::size_t hit = firstContact(t, t1, after, armed, tHit);
    if (hit == after.size()) {
      for (std::size_t c = 0; c < after.size(); ++c) {
        // A disarmed candidate (touching after its impulse) that sinks deeper than round-off was missed: the
        // bodies would pass through each other. Refuse rather than give a wrong reference.
        if (after[c] < -kLostContact) {
          if (why)
            *why = "lost a contact at t = " + shortNumber(t1) + " s (a vertex sank " + shortNumber(-after[c]) +
                   " m without an impact): the contacts come too close together to follow one by one, as when a body "
                   "comes to rest by rocking; a check can look at an earlier window (`until`)";
          return false;
        }
        armed[c] = after[c] > 0.0;
      }
      t = t1;
      continue;
    }
    if (snapshots_.size() > kMaxEvents) {
      if (why)
        *why = "more than " + std::to_string(kMaxEvents) + " contacts before t = " + shortNumber(tHit) +
               " s: the bodies come to rest by rocking or bouncing (an endless sequence of ever smaller impacts); "
               "a check can look at an earlier window (`until`)";
      return false;
    }
    Snapshot next{tHit, advance(snapshots_.back(), tHit)};
    apply(next.bodies, hit);
    snapshots_.push_back(next);
    gaps(next.bodies, before);
    for (std::size_t c = 0; c < before.size(); ++c) armed[c] = before[c] > 0.0;
    t = tHit;
  }
  return true;
}

std::vector<BodyState> RigidEventSimulation::at(double t) const {
  auto it =
      std::upper_bound(snapshots_.begin(), snapshots_.end(), t, [](double v, const Snapshot& s) { return v < s.t; });
  const Snapshot& s = it == snapshots_.begin() ? snapshots_.front() : *(it - 1);
  const std::vector<PlanarBody> b = advance(s, t);
  std::vector<BodyState> out(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    out[i].position = Vec3(b[i].position.x(), b[i].position.y(), 0.0);
    out[i].velocity = Vec3(b[i].velocity.x(), b[i].velocity.y(), 0.0);
    out[i].angle = b[i].angle;
    out[i].angularVelocity = b[i].angularVelocity;
  }
  return out;
}

double flatDropOffset(const Scene& scene, std::size_t body) {
  const Body& b = scene.bodies.at(body);
  if (!isRigid2D(b) || b.angularVelocity != 0.0 || scene.planes.size() != 1) return -1.0;
  if (RigidEventSimulation::angularAcceleration(scene, body) != 0.0) return -1.0;
  const Vec2 n = xy(scene.planes.front().normal);
  const std::vector<Vec2> w = placeOutline(Vec2::Zero(), b.angle, outline(b));  // relative to G
  double lowest = 1e300;
  for (const Vec2& v : w) lowest = std::min(lowest, v.dot(n));
  Vec2 mean = Vec2::Zero();
  int count = 0;
  for (const Vec2& v : w)
    if (v.dot(n) <= lowest + 1e-12) mean += v, ++count;
  mean /= count;
  // The impulse acts through G only if the contact point lies on the normal through G.
  if (std::fabs(mean.x() * n.y() - mean.y() * n.x()) > 1e-12) return -1.0;
  return -lowest;
}

}  // namespace pba::crosscheck
