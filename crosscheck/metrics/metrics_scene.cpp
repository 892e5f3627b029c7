// SPDX-License-Identifier: MIT
// Velocity and whole-scene metrics (see metrics_scene.h).
#include "crosscheck/metrics/metrics_scene.h"

#include <algorithm>
#include <cmath>

#include "crosscheck/metrics/metrics_oscillator.h"
#include "crosscheck/oracle/rigid_contact_oracle.h"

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
  return placeOutline(Vec2(s.position.x(), s.position.y()), s.angle, outline(b));
}

// Pairs of bodies whose bounding spheres (centre, reach) meet, i < j: sorted along the axis where the centres
// spread most, then swept (n log n for bodies spread out). The harness's own culling, not core's broad phase (F29):
// a pair that core's misses must still be measured here.
std::vector<std::pair<std::size_t, std::size_t>> boundingSpheresMeeting(const std::vector<Vec3>& centre,
                                                                        const std::vector<double>& reach) {
  Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
  for (const Vec3& c : centre) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  int axis = 0;
  if (!centre.empty()) (hi - lo).maxCoeff(&axis);
  std::vector<std::size_t> order(centre.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto start = [&](std::size_t i) { return centre[i][axis] - reach[i]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return start(a) < start(b); });
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < order.size(); ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < order.size() && start(order[b]) <= centre[i][axis] + reach[i]; ++b) {
      const std::size_t j = order[b];
      if ((centre[i] - centre[j]).norm() <= reach[i] + reach[j]) out.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  return out;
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
  std::vector<Vec3> centre(n);
  std::vector<double> reach(n);
  std::vector<std::vector<Vec2>> world(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = tr.at(k, i).position;
    const Body& b = scene.bodies[i];
    centre[i] = p, reach[i] = b.radius;
    if (isRigid2D(b)) {  // the lowest vertex against each plane (its own distance); pairs by pairTouch below
      world[i] = worldOutline(b, tr.at(k, i));
      reach[i] = 0.0;
      for (const Vec2& v : outline(b)) reach[i] = std::max(reach[i], v.norm());  // bounding circle for the culling
      for (const Plane& pl : scene.planes)
        worst = std::max(
            worst, planeTouch(world[i], Vec2(pl.point.x(), pl.point.y()), Vec2(pl.normal.x(), pl.normal.y())).depth);
      continue;
    }
    for (const Plane& pl : scene.planes) worst = std::max(worst, reach[i] - (p - pl.point).dot(pl.normal));
    for (const StaticSphere& s : scene.staticSpheres)
      worst = std::max(worst, s.radius + reach[i] - (p - s.center).norm());
  }
  for (const auto& [i, j] : boundingSpheresMeeting(centre, reach)) {
    if (!world[i].empty() && !world[j].empty()) {
      const PairTouch c = pairTouch(world[i], world[j]);  // the least depth behind an edge (F24, F26)
      if (c.overlap) worst = std::max(worst, c.depth);
      continue;
    }
    if (!world[i].empty() || !world[j].empty()) continue;  // no circle/polygon test in this harness
    worst = std::max(worst, reach[i] + reach[j] - (centre[i] - centre[j]).norm());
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
