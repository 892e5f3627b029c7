// SPDX-License-Identifier: MIT
// Velocity and whole-scene metrics (see metrics_scene.h).
#include "crosscheck/metrics/metrics_scene.h"

#include <algorithm>
#include <cmath>

#include "core/broadphase/broadphase.h"
#include "core/collision/polygon_contact.h"
#include "core/rigid2d/rigid_body.h"
#include "crosscheck/metrics/metrics_oscillator.h"
#include "crosscheck/oracle/analytic_rigid.h"

namespace pba::crosscheck {
namespace {
Item item(const std::string& label, double value, const char* unit, double t) {
  return Item{label, value, unit, {{"t", t}}};
}

std::vector<Item> components(const Vec3& v, double t, bool withSpeed) {
  std::vector<Item> out = {item("vx", v.x(), "m/s", t), item("vy", v.y(), "m/s", t), item("vz", v.z(), "m/s", t)};
  if (withSpeed) out.push_back(item("speed", v.norm(), "m/s", t));
  return out;
}

std::size_t last(const Trajectory& tr) { return tr.sampleCount() - 1; }

// ½ m v² plus, for a box or polygon, ½ I_G ω² (F19, F20), J.
double kinetic(const Body& b, const BodyState& s) {
  double e = 0.5 * b.mass * s.velocity.squaredNorm();
  if (isRigid2D(b)) e += 0.5 * rigidInertia(b) * s.angularVelocity * s.angularVelocity;
  return e;
}

// World outline of a box or polygon in state s.
std::vector<Vec2> worldOutline(const Body& b, const BodyState& s) {
  rigid2d::RigidBody rb;
  rb.position = Vec2(s.position.x(), s.position.y());
  rb.angle = s.angle;
  std::vector<Vec2> w;
  rigid2d::worldVertices(rb, outline(b), w);
  return w;
}
}  // namespace

std::vector<Item> finalVelocity(const Trajectory& tr, std::size_t body, bool rigid) {
  std::vector<Item> out = components(tr.at(last(tr), body).velocity, tr.time(last(tr)), false);
  if (rigid) out.push_back(item("omega", tr.at(last(tr), body).angularVelocity, "rad/s", tr.time(last(tr))));
  return out;
}

std::vector<Item> displacement(const Trajectory& tr, std::size_t body, bool rigid) {
  const BodyState &a = tr.at(0, body), &b = tr.at(last(tr), body);
  const Vec3 d = b.position - a.position;
  const double t = tr.time(last(tr));
  std::vector<Item> out = {item("dx", d.x(), "m", t), item("dy", d.y(), "m", t), item("dz", d.z(), "m", t)};
  if (rigid) out.push_back(item("d_angle", b.angle - a.angle, "rad", t));
  return out;
}

std::vector<Item> massCenterDrift(const Trajectory& tr, const Scene& scene) {
  double mass = 0.0;
  Vec3 x0 = Vec3::Zero(), x1 = Vec3::Zero(), v0 = Vec3::Zero();
  for (std::size_t i = 0; i < tr.bodyCount; ++i) {
    const double m = scene.bodies[i].mass;
    mass += m;
    x0 += m * tr.at(0, i).position;
    x1 += m * tr.at(last(tr), i).position;
    v0 += m * tr.at(0, i).velocity;
  }
  const double T = tr.time(last(tr));
  const Vec3 drift = (x1 - x0 - v0 * T) / mass - 0.5 * T * T * scene.gravity;
  return {item("mass_center_drift", drift.norm(), "m", T)};
}

std::vector<Item> finalDirection(const Trajectory& tr, std::size_t body) {
  const Vec3& v = tr.at(last(tr), body).velocity;
  return {item("angle", std::atan2(v.y(), v.x()), "rad", tr.time(last(tr)))};
}

std::vector<Item> reboundVelocity(const Trajectory& tr, const Vec3& gravity, std::size_t body, bool rigid) {
  auto contact = [&](std::size_t k) {
    const BodyState &now = tr.at(k, body), &before = tr.at(k - 1, body);
    const Vec3 dv = now.velocity - before.velocity - gravity * tr.dt;
    const double dw = now.angularVelocity - before.angularVelocity;  // no torque in free flight
    return dv.norm() > 1e-6 * std::max(1.0, before.velocity.norm()) ||
           std::fabs(dw) > 1e-6 * std::max(1.0, std::fabs(before.angularVelocity));
  };
  std::size_t k = 1;
  while (k < tr.sampleCount() && !contact(k)) ++k;
  if (k >= tr.sampleCount()) return {};
  const double vBefore = tr.at(k - 1, body).velocity.norm();
  while (k + 1 < tr.sampleCount() && contact(k + 1)) ++k;
  std::vector<Item> out = components(tr.at(k, body).velocity, tr.time(k), true);
  if (rigid) out.push_back(item("omega", tr.at(k, body).angularVelocity, "rad/s", tr.time(k)));
  for (Item& it : out) it.vars["v_impact"] = vBefore;
  return out;
}

std::vector<Item> totalMomentumChange(const Trajectory& tr, const Scene& scene) {
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  for (std::size_t i = 0; i < tr.bodyCount; ++i) {
    p0 += scene.bodies[i].mass * tr.at(0, i).velocity;
    p1 += scene.bodies[i].mass * tr.at(last(tr), i).velocity;
  }
  return {item("momentum_change", (p1 - p0).norm(), "kg*m/s", tr.time(last(tr)))};
}

std::vector<Item> totalEnergyChange(const Trajectory& tr, const Scene& scene) {
  auto energy = [&](std::size_t k) {
    double e = 0.0;
    for (std::size_t i = 0; i < tr.bodyCount; ++i) {
      const double m = scene.bodies[i].mass;
      e += kinetic(scene.bodies[i], tr.at(k, i)) - m * scene.gravity.dot(tr.at(k, i).position);
    }
    if (scene.hasPairForces()) e += forcePotential(scene, tr, k, std::nullopt);  // F8, F9 (corrected)
    return e;
  };
  const double e0 = energy(0);
  return {item("relative_energy_change", (energy(last(tr)) - e0) / std::fabs(e0), "1", tr.time(last(tr)))};
}

std::vector<Item> maxPenetration(const Trajectory& tr, const Scene& scene) {
  const std::size_t k = last(tr), n = tr.bodyCount;
  double worst = 0.0;
  std::vector<double> x(n), y(n), z(n), r(n);
  std::vector<std::vector<Vec2>> world(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = tr.at(k, i).position;
    const Body& b = scene.bodies[i];
    x[i] = p.x(), y[i] = p.y(), z[i] = p.z(), r[i] = b.radius;
    if (isRigid2D(b)) {  // the deepest vertex against each plane; pairs by F24 below
      world[i] = worldOutline(b, tr.at(k, i));
      r[i] = 0.0;
      for (const Vec2& v : outline(b)) r[i] = std::max(r[i], v.norm());  // bounding circle for the broad phase
      for (const Plane& pl : scene.planes)
        for (const Vec2& v : world[i]) worst = std::max(worst, -((Vec3(v.x(), v.y(), 0.0) - pl.point).dot(pl.normal)));
      continue;
    }
    for (const Plane& pl : scene.planes) worst = std::max(worst, r[i] - (p - pl.point).dot(pl.normal));
    for (const StaticSphere& s : scene.staticSpheres) worst = std::max(worst, s.radius + r[i] - (p - s.center).norm());
  }
  std::vector<BodyPair> pairs;
  makeBroadPhase(BroadPhaseKind::Grid)->findPairs(x.data(), y.data(), z.data(), r.data(), n, 0.0, pairs);
  for (const BodyPair& pr : pairs) {
    const auto i = static_cast<std::size_t>(pr.first), j = static_cast<std::size_t>(pr.second);
    if (!world[i].empty() && !world[j].empty()) {
      const rigid2d::PolygonContact c = rigid2d::polygonContact(world[i], world[j]);
      if (c.overlap) worst = std::max(worst, c.depth);
      continue;
    }
    if (!world[i].empty() || !world[j].empty()) continue;  // no circle/polygon test in this harness
    worst = std::max(worst, r[i] + r[j] - (tr.at(k, i).position - tr.at(k, j).position).norm());
  }
  return {item("max_penetration", worst, "m", tr.time(k))};
}

std::vector<Item> meanHeight(const Trajectory& tr, const Scene& scene) {
  const HeightFrame f = HeightFrame::of(scene, 0);
  double sum = 0.0;
  for (std::size_t i = 0; i < tr.bodyCount; ++i) sum += (tr.at(last(tr), i).position - f.point).dot(f.up);
  return {item("mean_height", sum / static_cast<double>(tr.bodyCount), "m", tr.time(last(tr)))};
}

std::vector<Item> maxSpeed(const Trajectory& tr) {
  double v = 0.0;
  for (std::size_t i = 0; i < tr.bodyCount; ++i) v = std::max(v, tr.at(last(tr), i).velocity.norm());
  return {item("max_speed", v, "m/s", tr.time(last(tr)))};
}

std::vector<Item> kineticEnergy(const Trajectory& tr, const Scene& scene) {
  std::vector<Item> out;
  for (int q = 1; q <= 5; ++q) {
    const std::size_t k = last(tr) * static_cast<std::size_t>(q) / 5;
    double e = 0.0;
    for (std::size_t i = 0; i < tr.bodyCount; ++i) e += kinetic(scene.bodies[i], tr.at(k, i));
    char label[32];
    std::snprintf(label, sizeof label, "ke_t%.6g", tr.time(k));
    out.push_back(item(label, e, "J", tr.time(k)));
  }
  return out;
}

}  // namespace pba::crosscheck
