// SPDX-License-Identifier: MIT
// The harmonic oscillator (F8, F7) and the circular two-body orbit (F9) in closed form (analytic_oscillator.h).
#include "crosscheck/oracle/analytic_oscillator.h"

#include <cmath>
#include <stdexcept>

namespace pba::crosscheck {
namespace {
constexpr double kParallel = 1e-12;  // relative: a component across the spring's axis below this is round-off
constexpr double kCircular = 1e-9;   // relative: r0·w0 and |w0|² - G M / r below this count as a circular orbit

std::size_t indexOf(const Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (s.bodies[i].name == name) return i;
  throw std::invalid_argument("unknown body '" + name + "'");
}

// Length of the part of v across the unit axis u.
double across(const Vec3& v, const Vec3& u) { return (v - v.dot(u) * u).norm(); }

bool no(std::string* why, const std::string& reason) {
  if (why) *why = reason;
  return false;
}

bool fitsOscillator(const Scene& s, std::string* why) {
  const Spring& sp = s.springs.front();
  if (s.bodies.size() != 1 || !sp.anchored() || s.springs.size() != 1)
    return no(why, "the closed form follows one body on one spring to an anchor (F8); this scene couples more");
  const Body& b = s.bodies.front();
  const double c = s.dampingOf(0), zeta = c / (2.0 * std::sqrt(sp.k * b.mass));
  if (!(zeta < 1.0)) return no(why, "critically or over-damped (zeta >= 1): only the underdamped closed form is here");
  if (sp.restLength == 0.0) return true;  // F8 with l = 0 is -k (x - anchor): linear in 3D
  const Vec3 d = b.position - sp.anchor;
  if (!(d.norm() > 0.0)) return no(why, "the body starts on the anchor, where F8's direction is undefined");
  const Vec3 u = d.normalized();
  const double scale = b.velocity.norm() + s.gravity.norm();
  if (across(b.velocity, u) > kParallel * scale || across(s.gravity, u) > kParallel * scale)
    return no(why,
              "with rest_length > 0, F8 is linear only along the spring: the body must move and fall along "
              "the line through the anchor (a swinging spring has no closed form)");
  // The motion must stay on one side of the anchor, where u keeps its sign: s_eq above the envelope at t = 0.
  const double omega = std::sqrt(sp.k / b.mass), omegaD = omega * std::sqrt(1.0 - zeta * zeta);
  const double sEq = sp.restLength + b.mass * s.gravity.dot(u) / sp.k, y0 = d.norm() - sEq;
  const double v0 = b.velocity.dot(u), envelope = std::hypot(y0, (v0 + zeta * omega * y0) / omegaD);
  if (!(sEq > envelope)) return no(why, "the body would pass through the anchor, where F8 changes direction");
  return true;
}

bool fitsOrbit(const Scene& s, std::string* why) {
  if (s.bodies.size() != 2 || s.attractions.size() != 1 || !s.springs.empty())
    return no(why, "the closed form follows two bodies under one attraction (F9) and nothing else");
  if (s.dampingOf(0) > 0.0 || s.dampingOf(1) > 0.0) return no(why, "no closed form for an orbit under F7 drag");
  const Attraction& a = s.attractions.front();
  const Body &b1 = s.bodies[indexOf(s, a.first)], &b2 = s.bodies[indexOf(s, a.second)];
  const Vec3 r0 = b2.position - b1.position, w0 = b2.velocity - b1.velocity;
  const double r = r0.norm(), gm = a.G * (b1.mass + b2.mass);
  if (!(r > b1.radius + b2.radius)) return no(why, "the two bodies start in contact");
  const bool circular =
      std::fabs(r0.dot(w0)) <= kCircular * r * w0.norm() && std::fabs(w0.squaredNorm() - gm / r) <= kCircular * gm / r;
  if (!circular)
    return no(why,
              "not a circular orbit (relative velocity not perpendicular to the separation, or |v|^2 != G (m1 + "
              "m2) / r): an eccentric Kepler orbit needs Kepler's equation, which is not implemented");
  return true;
}
}  // namespace

bool ForceOracle::fits(const Scene& s, std::string* why) {
  if (!s.planes.empty() || !s.staticSpheres.empty() || !s.triangles.empty())
    return no(why, "no closed form for springs or attractions among colliders");
  if (!s.springs.empty() && s.attractions.empty()) return fitsOscillator(s, why);
  if (!s.attractions.empty()) return fitsOrbit(s, why);
  return no(why, "the scene has no spring or attraction");
}

void ForceOracle::load(const Scene& s) {
  std::string why;
  if (!fits(s, &why)) throw std::invalid_argument(why);
  gravity_ = s.gravity;
  orbit_ = !s.attractions.empty();
  if (orbit_) {
    const Attraction& a = s.attractions.front();
    first_ = indexOf(s, a.first), second_ = indexOf(s, a.second);
    const Body &b1 = s.bodies[first_], &b2 = s.bodies[second_];
    const double M = b1.mass + b2.mass;
    share1_ = b2.mass / M, share2_ = b1.mass / M;
    y0_ = b2.position - b1.position;
    v0_ = b2.velocity - b1.velocity;
    omega_ = std::sqrt(a.G * M / std::pow(y0_.norm(), 3));  // Kepler: Ω² r³ = G (m1 + m2)
    center0_ = (b1.mass * b1.position + b2.mass * b2.position) / M;
    centerVelocity_ = (b1.mass * b1.velocity + b2.mass * b2.velocity) / M;
    return;
  }
  const Spring& sp = s.springs.front();
  const Body& b = s.bodies.front();
  const Vec3 d = b.position - sp.anchor;
  const Vec3 u = d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3::Zero();  // unused when l = 0
  omega_ = std::sqrt(sp.k / b.mass);
  zeta_ = s.dampingOf(0) / (2.0 * std::sqrt(sp.k * b.mass));
  equilibrium_ = sp.anchor + sp.restLength * u + (b.mass / sp.k) * s.gravity;
  y0_ = b.position - equilibrium_;
  v0_ = b.velocity;
}

std::vector<BodyState> ForceOracle::at(double t) const {
  if (orbit_) {
    // The separation turns in the plane of (r0, w0) at the constant rate Ω; the centre of mass moves by F2.
    const double c = std::cos(omega_ * t), sn = std::sin(omega_ * t);
    const Vec3 r = y0_ * c + v0_ * (sn / omega_), w = v0_ * c - y0_ * (omega_ * sn);
    const Vec3 X = center0_ + centerVelocity_ * t + 0.5 * t * t * gravity_, V = centerVelocity_ + gravity_ * t;
    std::vector<BodyState> out(2);
    out[first_].position = X - share1_ * r, out[first_].velocity = V - share1_ * w;
    out[second_].position = X + share2_ * r, out[second_].velocity = V + share2_ * w;
    return out;
  }
  // Underdamped oscillator about x_eq: y(t) = e^(-ζωt) (y0 cos ω_d t + (v0 + ζω y0)/ω_d sin ω_d t).
  const double omegaD = omega_ * std::sqrt(1.0 - zeta_ * zeta_), decay = std::exp(-zeta_ * omega_ * t);
  const double c = std::cos(omegaD * t), sn = std::sin(omegaD * t);
  std::vector<BodyState> out(1);
  out[0].position = equilibrium_ + decay * (y0_ * c + (v0_ + zeta_ * omega_ * y0_) * (sn / omegaD));
  out[0].velocity = decay * (v0_ * c - (omega_ * omega_ * y0_ + zeta_ * omega_ * v0_) * (sn / omegaD));
  return out;
}

}  // namespace pba::crosscheck
