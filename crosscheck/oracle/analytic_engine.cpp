// SPDX-License-Identifier: MIT
// Closed forms of the `analytic` profile. Time is n·dt (no accumulated rounding).
#include "crosscheck/oracle/analytic_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pba::crosscheck {
namespace {
// First time τ ≥ 0 at which s0 + u0 τ + ½ a τ² = 0 with the point arriving (moving toward s < 0); -1 if none. A
// point that starts in contact (s0 ≤ 0, within the loader's overlap allowance) arrives at τ = 0 if it moves into the
// plane, or if it is at rest there with a pulling it in: that is an impact of speed 0, after which it rests.
double firstImpact(double s0, double u0, double a) {
  if (s0 <= 0.0 && (u0 < 0.0 || (u0 == 0.0 && a < 0.0))) return 0.0;
  if (a == 0.0) return u0 < 0.0 ? -s0 / u0 : -1.0;
  const double disc = u0 * u0 - 2.0 * a * s0;
  if (disc < 0.0) return -1.0;
  const double sq = std::sqrt(disc);
  // Numerically stable roots of ½ a τ² + u0 τ + s0 = 0.
  const double q = -(u0 + std::copysign(sq, u0));
  const double r1 = q / a, r2 = (q != 0.0) ? 2.0 * s0 / q : r1;
  double best = -1.0;
  for (double r : {r1, r2}) {
    if (r >= 0.0 && u0 + a * r < 0.0 && (best < 0.0 || r < best)) best = r;
  }
  return best;
}
}  // namespace

BounceSequence BounceSequence::build(double s0, double u0, double a, double e, double horizon) {
  BounceSequence b;
  b.s0 = s0, b.u0 = u0, b.a = a, b.e = e;
  double tau = firstImpact(s0, u0, a);
  if (tau < 0.0 || tau > horizon) return b;
  double t = tau, uIn = -(u0 + a * tau);  // incoming speed: > 0, or 0 for a point resting on the plane at t = 0
  const double uStop = 1e-12 * std::max(1.0, uIn);
  while (t <= horizon) {
    b.impactTimes.push_back(t);
    const double uOut = e * uIn;  // F11: the normal velocity reversed and scaled
    b.outSpeeds.push_back(uOut);
    if (a >= 0.0 || uOut <= uStop) {
      // Zeno limit: the remaining flights sum to 2 ε u / (|a| (1 - ε)) (geometric series).
      b.restTime = (a < 0.0 && e < 1.0) ? t + 2.0 * uOut / (-a * (1.0 - e)) : t;
      if (a >= 0.0 && uOut > 0.0) b.restTime = -1.0;  // leaves the plane for good
      break;
    }
    t += 2.0 * uOut / -a;  // flight time of a parabola leaving at uOut
    uIn = uOut;
  }
  return b;
}

void BounceSequence::at(double t, double* s, double* u) const {
  if (impactTimes.empty() || t < impactTimes.front()) {
    *s = s0 + u0 * t + 0.5 * a * t * t;  // F2 before the first impact
    *u = u0 + a * t;
    return;
  }
  if (restTime >= 0.0 && t >= restTime) {
    *s = 0.0, *u = 0.0;
    return;
  }
  // The last impact at or before t.
  const auto it = std::upper_bound(impactTimes.begin(), impactTimes.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - impactTimes.begin()) - 1;
  const double tau = t - impactTimes[k];
  *s = outSpeeds[k] * tau + 0.5 * a * tau * tau;
  *u = outSpeeds[k] + a * tau;
  if (*s < 0.0) *s = 0.0;  // between the Zeno cutoff and restTime: rounding only
}

void freeMotion(const Vec3& x0, const Vec3& v0, const Vec3& g, double k, double m, double t, Vec3* x, Vec3* v) {
  if (k == 0.0) {  // F2
    *x = x0 + v0 * t + 0.5 * t * t * g;
    *v = v0 + g * t;
    return;
  }
  // m v' = m g - k v: v = v_term + (v0 - v_term) e^{-t/τ}, τ = m/k, v_term = g τ.
  const double tau = m / k;
  const Vec3 vTerm = g * tau;
  const double decay = std::exp(-t / tau);
  *v = vTerm + (v0 - vTerm) * decay;
  *x = x0 + vTerm * t + (v0 - vTerm) * (tau * -std::expm1(-t / tau));
}

bool AnalyticEngine::usesEvents(const Scene& scene) {
  int spheres = 0;
  for (const Body& b : scene.bodies) spheres += (b.radius > 0.0);
  // Several planes (a corner) need the events too: the bounce sequence follows one plane.
  return spheres > 1 || scene.planes.size() > 1 || !scene.staticSpheres.empty() || !scene.triangles.empty();
}

AnalyticEngine::RigidMode AnalyticEngine::rigidMode(const Scene& scene, std::string* why) {
  if (!RigidEventSimulation::fits(scene, why)) return RigidMode::None;
  if (scene.bodies.size() == 1 && flatDropOffset(scene, 0) >= 0.0) return RigidMode::Flat;
  RigidEventSimulation sim;
  return sim.build(scene, scene.duration() + scene.timeStep, why) ? RigidMode::Events : RigidMode::None;
}

bool AnalyticEngine::supports(const Scene& scene, std::string* whyNot) const {
  std::string why;
  if (scene.hasPairForces()) return ForceOracle::fits(scene, whyNot);  // F8, F9
  if (scene.hasRigid2D()) {
    if (rigidMode(scene, &why) != RigidMode::None) return true;
    if (whyNot) *whyNot = why;
    return false;
  }
  if (usesEvents(scene)) {
    if (EventSimulation::fits(scene, &why)) return true;
    if (whyNot) *whyNot = why;
    return false;
  }
  auto no = [&](const std::string& reason) {
    if (whyNot) *whyNot = reason;
    return false;
  };
  if (scene.planes.size() > 1) return no("the bounce sequence handles one plane");
  if (!scene.planes.empty()) {
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      if (scene.dampingOf(i) > 0.0) return no("no closed form for bounces under F7 drag");
    }
  }
  return true;
}

void AnalyticEngine::load(const Scene& scene) {
  std::string why;
  if (!supports(scene, &why)) throw std::invalid_argument(why);
  scene_ = scene;
  stepIndex_ = 0;
  pairForces_ = scene.hasPairForces();
  if (pairForces_) {
    forceOracle_.load(scene);
    return;
  }
  const RigidMode rigid = scene.hasRigid2D() ? rigidMode(scene, &why) : RigidMode::None;
  rigidEvents_ = rigid == RigidMode::Events;
  if (rigidEvents_) {
    rigidSim_.build(scene, scene.duration() + scene.timeStep, &why);
    return;
  }
  events_ = rigid == RigidMode::None && usesEvents(scene);
  if (events_) {
    eventSim_.build(scene, scene.duration() + scene.timeStep);
    return;
  }
  tracks_.assign(scene.bodies.size(), {});
  if (scene.planes.empty()) return;
  const Plane& p = scene.planes.front();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    tracks_[i].offset = rigid == RigidMode::Flat ? flatDropOffset(scene, i) : b.radius;
    const double s0 = (b.position - p.point).dot(p.normal) - tracks_[i].offset;
    const double e = scene.material(b.name, p.name).restitution;
    tracks_[i].plane = 0;
    tracks_[i].bounce = BounceSequence::build(s0, b.velocity.dot(p.normal), scene.gravity.dot(p.normal), e,
                                              scene.duration() + scene.timeStep);
  }
}

std::vector<BodyState> AnalyticEngine::state() const {
  const double t = static_cast<double>(stepIndex_) * scene_.timeStep;
  if (pairForces_) return forceOracle_.at(t);
  if (rigidEvents_) return rigidSim_.at(t);
  if (events_) return eventSim_.at(t);
  std::vector<BodyState> out(scene_.bodies.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Body& b = scene_.bodies[i];
    Vec3 x, v;
    freeMotion(b.position, b.velocity, scene_.gravity, scene_.dampingOf(i), b.mass, t, &x, &v);
    if (tracks_[i].plane >= 0) {
      // μ = 0: the tangential motion is F2 throughout; the normal motion is the bounce sequence.
      const Plane& p = scene_.planes[static_cast<std::size_t>(tracks_[i].plane)];
      double s, u;
      tracks_[i].bounce.at(t, &s, &u);
      x += ((s + tracks_[i].offset) - (x - p.point).dot(p.normal)) * p.normal;
      v += (u - v.dot(p.normal)) * p.normal;
    }
    out[i].position = x;
    out[i].velocity = v;
    if (isRigid2D(b)) {  // torque-free rotation; spheres do not turn in any profile
      out[i].angle = b.angle + b.angularVelocity * t;
      out[i].angularVelocity = b.angularVelocity;
    }
  }
  return out;
}

std::string AnalyticEngine::settings() const {
  return "closed forms at t = n dt: F2; linear drag v = v_term + (v0 - v_term) exp(-k t / m); "
         "event-exact bounce on one plane (impact at s = 0, F11 on the exact impact speed, Zeno limit for the rest "
         "time; at rest on it at t = 0: rests); with pairs, several planes, static spheres or triangles: ballistic "
         "flights between exact contact instants, impulses along the unit normal at contact (F11, F14), the contacts "
         "of one instant resolved one after another at that instant, resting contact refused; boxes and "
         "polygons: G by F2, theta = theta0 + omega0 t + alpha t^2 / 2 under a constant couple (F18, F20), a flat "
         "drop as a point, otherwise flights between exact contact instants (bisection to 1e-15 s) with F23 or F27 "
         "(corrected) at the F22/F26 contact point, at most 200 contacts; one body on a spring to an anchor (F8, "
         "with F7 underdamped): x_eq + exp(-zeta omega t) (y0 cos omega_d t + (v0 + zeta omega y0)/omega_d sin "
         "omega_d t); two bodies on a circular F9 orbit: the separation turns at Omega = sqrt(G (m1 + m2) / r^3)";
}

}  // namespace pba::crosscheck
