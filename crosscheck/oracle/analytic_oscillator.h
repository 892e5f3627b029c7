// SPDX-License-Identifier: MIT
// Closed forms under springs (F8) and attraction (F9): the harmonic oscillator, underdamped by F7 or not, and
// the two-body circular orbit (Kepler).
#pragma once
#include <string>
#include <vector>

#include "core/api/engine.h"

namespace pba::crosscheck {

/// The `analytic` profile for scenes with springs or attractions. It follows exactly:
/// - one particle or sphere on one spring to an anchor, optionally damped (F7) with ζ < 1, under uniform gravity:
///   x = x_eq + e^(-ζωt) (y0 cos ω_d t + (v0 + ζω y0)/ω_d sin ω_d t), ω² = k/m, ζ = c/(2√(km)), ω_d = ω√(1-ζ²),
///   x_eq = anchor + l u + m g/k. With l > 0 F8 is linear only along the spring, so the motion must be 1D.
/// - two bodies on a circular orbit under F9 (no other force but uniform gravity, which moves their centre of
///   mass by F2): the separation turns at Ω = √(G (m1 + m2)/r³), the period 2π/Ω of Kepler's third law.
/// Anything else is refused with the reason (an eccentric orbit needs Kepler's equation; overdamped, coupled
/// or colliding systems are not implemented).
class ForceOracle {
 public:
  static bool fits(const Scene& scene, std::string* why);
  void load(const Scene& scene);
  std::vector<BodyState> at(double t) const;

 private:
  bool orbit_ = false;
  std::size_t first_ = 0, second_ = 1;          // orbit: bodies of the attraction (r = x_second - x_first)
  Vec3 equilibrium_ = Vec3::Zero();             // oscillator: x_eq, m
  Vec3 y0_ = Vec3::Zero(), v0_ = Vec3::Zero();  // oscillator: x0 - x_eq (m), v0 (m/s); orbit: r0, w0 = v2 - v1
  double omega_ = 0.0, zeta_ = 0.0;             // rad/s; oscillator ω and ζ, orbit Ω
  Vec3 center0_ = Vec3::Zero(), centerVelocity_ = Vec3::Zero(), gravity_ = Vec3::Zero();
  double share1_ = 0.5, share2_ = 0.5;  // orbit: m2/M and m1/M
};

}  // namespace pba::crosscheck
