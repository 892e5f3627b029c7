// SPDX-License-Identifier: MIT
// Invariants of a reference run: no penetration, no energy gained, momentum as the scene implies; each bound is
// kInvariantEpsilons ε times the largest magnitude among the doubles it involves, measured on the run itself.
#include "crosscheck/run/reference_invariants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "crosscheck/oracle/analytic_rigid.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"

namespace pba::crosscheck {
namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();

double roundOff(double magnitude) { return kInvariantEpsilons * kEps * magnitude; }

std::string at(const Trajectory& tr, std::size_t step) {
  return " at step " + std::to_string(step) + " (t = " + formatNumber(tr.time(step)) + " s)";
}

// Signed distance of body b's lowest point to plane p (its vertices for a box or polygon), and the body's extent.
double gap(const Body& body, const BodyState& s, const Plane& p, double* extent) {
  if (!isRigid2D(body)) return *extent = body.radius, (s.position - p.point).dot(p.normal) - body.radius;
  const Eigen::Rotation2Dd turn(s.angle);
  double lowest = std::numeric_limits<double>::infinity();
  *extent = 0.0;
  for (const Vec2& v : outline(body)) {
    const Vec2 w = turn * v;
    *extent = std::max(*extent, w.norm());
    lowest = std::min(lowest, (s.position + Vec3(w.x(), w.y(), 0.0) - p.point).dot(p.normal));
  }
  return lowest;
}

// Largest |x|∞ + |v|∞ T of body b over the run, plus |g| T²: what the terms of its closed-form position reach.
double lengthScale(const Scene& scene, const Trajectory& tr, std::size_t b) {
  const double T = tr.time(tr.sampleCount() - 1);
  double most = 0.0;
  for (std::size_t k = 0; k < tr.sampleCount(); ++k)
    most = std::max(
        most, tr.at(k, b).position.lpNorm<Eigen::Infinity>() + tr.at(k, b).velocity.lpNorm<Eigen::Infinity>() * T);
  return most + scene.gravity.lpNorm<Eigen::Infinity>() * T * T;
}

std::string penetration(const Scene& scene, const Trajectory& tr, const std::vector<double>& scale) {
  for (std::size_t b = 0; b < tr.bodyCount; ++b) {
    const Body& body = scene.bodies[b];
    for (const Plane& p : scene.planes) {
      double extent = 0.0;
      const double allowed = std::max(0.0, -gap(body, tr.at(0, b), p, &extent)) +
                             roundOff(scale[b] + p.point.lpNorm<Eigen::Infinity>() + extent);
      for (std::size_t k = 0; k < tr.sampleCount(); ++k) {
        const double depth = -gap(body, tr.at(k, b), p, &extent);
        if (depth > allowed)
          return "body '" + body.name + "' is " + formatNumber(depth) + " m below plane '" + p.name + "'" + at(tr, k) +
                 ", beyond the round-off bound " + formatNumber(allowed) + " m";
      }
    }
    if (isRigid2D(body)) continue;
    for (const StaticSphere& ss : scene.staticSpheres) {
      auto depthAt = [&](std::size_t k) { return ss.radius + body.radius - (tr.at(k, b).position - ss.center).norm(); };
      const double allowed = std::max(0.0, depthAt(0)) +
                             roundOff(scale[b] + ss.center.lpNorm<Eigen::Infinity>() + ss.radius + body.radius);
      for (std::size_t k = 0; k < tr.sampleCount(); ++k)
        if (depthAt(k) > allowed)
          return "body '" + body.name + "' is " + formatNumber(depthAt(k)) + " m inside static sphere '" + ss.name +
                 "'" + at(tr, k) + ", beyond the round-off bound " + formatNumber(allowed) + " m";
    }
  }
  return {};
}

double mechanicalEnergy(const Scene& scene, const Trajectory& tr, std::size_t k) {
  double e = 0.0;
  for (std::size_t b = 0; b < tr.bodyCount; ++b) {
    const Body& body = scene.bodies[b];
    const BodyState& s = tr.at(k, b);
    e += 0.5 * body.mass * s.velocity.squaredNorm() - body.mass * scene.gravity.dot(s.position);
    if (isRigid2D(body)) e += 0.5 * rigidInertia(body) * s.angularVelocity * s.angularVelocity;
  }
  return e;
}

// The magnitude the energy's terms reach: m v² and m |g|₁ |x|∞ of each body (and I ω²), at their largest.
double energyScale(const Scene& scene, const Trajectory& tr, const std::vector<double>& scale) {
  double total = 0.0;
  for (std::size_t b = 0; b < tr.bodyCount; ++b) {
    const Body& body = scene.bodies[b];
    double v2 = 0.0, w2 = 0.0;
    for (std::size_t k = 0; k < tr.sampleCount(); ++k) {
      v2 = std::max(v2, tr.at(k, b).velocity.squaredNorm());
      w2 = std::max(w2, tr.at(k, b).angularVelocity * tr.at(k, b).angularVelocity);
    }
    total += body.mass * (v2 + scene.gravity.lpNorm<1>() * scale[b]);
    if (isRigid2D(body)) total += rigidInertia(body) * w2;
  }
  return total;
}

std::string energyGain(const Scene& scene, const Trajectory& tr, const std::vector<double>& scale) {
  if (!scene.pointForces.empty() || scene.hasPairForces()) return {};  // work from outside, or a potential not counted
  const double e0 = mechanicalEnergy(scene, tr, 0), allowed = roundOff(energyScale(scene, tr, scale));
  for (std::size_t k = 1; k < tr.sampleCount(); ++k) {
    const double gained = mechanicalEnergy(scene, tr, k) - e0;
    if (gained > allowed)
      return "the energy (kinetic + gravity's potential) gained " + formatNumber(gained) + " J since t = 0" +
             at(tr, k) + ", beyond the round-off bound " + formatNumber(allowed) +
             " J, with restitution <= 1 and no work from outside";
  }
  return {};
}

// Total momentum P0 + M g t where only gravity acts from outside: no collider, point force, anchored spring or drag.
std::string momentumChange(const Scene& scene, const Trajectory& tr) {
  if (!scene.planes.empty() || !scene.staticSpheres.empty() || !scene.triangles.empty() || !scene.pointForces.empty())
    return {};
  for (const Spring& s : scene.springs)
    if (s.anchored()) return {};
  double mass = 0.0, scale = 0.0;
  const double T = tr.time(tr.sampleCount() - 1);
  for (std::size_t b = 0; b < tr.bodyCount; ++b) {
    if (scene.dampingOf(b) > 0.0) return {};
    double v = 0.0;
    for (std::size_t k = 0; k < tr.sampleCount(); ++k) v = std::max(v, tr.at(k, b).velocity.lpNorm<Eigen::Infinity>());
    mass += scene.bodies[b].mass;
    scale += scene.bodies[b].mass * (v + scene.gravity.lpNorm<Eigen::Infinity>() * T);
  }
  auto momentum = [&](std::size_t k) {
    Vec3 p = Vec3::Zero();
    for (std::size_t b = 0; b < tr.bodyCount; ++b) p += scene.bodies[b].mass * tr.at(k, b).velocity;
    return p;
  };
  const Vec3 p0 = momentum(0);
  for (std::size_t k = 1; k < tr.sampleCount(); ++k) {
    const double off = (momentum(k) - p0 - mass * scene.gravity * tr.time(k)).lpNorm<Eigen::Infinity>();
    if (off > roundOff(scale))
      return "the total momentum is " + formatNumber(off) + " kg m/s off P0 + M g t" + at(tr, k) +
             ", beyond the round-off bound " + formatNumber(roundOff(scale)) +
             " kg m/s, with only gravity acting from outside";
  }
  return {};
}
}  // namespace

std::string brokenInvariant(const Scene& scene, const Trajectory& tr) {
  if (!tr.ok() || tr.sampleCount() == 0) return {};
  std::vector<double> scale(tr.bodyCount);
  for (std::size_t b = 0; b < tr.bodyCount; ++b) scale[b] = lengthScale(scene, tr, b);
  std::string broken = penetration(scene, tr, scale);
  if (broken.empty()) broken = energyGain(scene, tr, scale);
  if (broken.empty()) broken = momentumChange(scene, tr);
  return broken;
}

void markBrokenReference(const Scene& scene, Trajectory& tr) {
  const ProfileInfo* info = findProfile(tr.profile);
  if (!info || !(info->uses & kClosedForm)) return;
  const std::string broken = brokenInvariant(scene, tr);
  if (broken.empty()) return;
  tr.status = RunStatus::Error;
  tr.message = "the reference broke an invariant: " + broken;
}

}  // namespace pba::crosscheck
