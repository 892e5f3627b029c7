// SPDX-License-Identifier: MIT
// Metrics of oscillations and orbits (F8, F9): period, amplitude growth per step, stability limit of the step map,
// and the potential energies of springs and attractions.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "crosscheck/metrics/metrics.h"

namespace pba::crosscheck {

/// How a body oscillates or orbits. Spring: the coordinate y = (x - x_other)·u - s_eq along the spring's axis u
/// at t = 0, from its equilibrium s_eq (anchor: l + m g·u / k; two bodies: l). Orbit (F9): the separation from the
/// attracting partner, turning about the normal of its initial plane.
struct Oscillator {
  bool orbit = false;
  std::size_t body = 0, partner = 0;
  bool anchored = false;
  Vec3 anchor = Vec3::Zero(), axis = Vec3::UnitX(), normal = Vec3::UnitZ();
  double equilibrium = 0.0;  ///< m, s_eq
  double restLength = 0.0;   ///< m
  double omega = 0.0;        ///< rad/s: spring √(k/m) (two bodies: √(k/μ)); orbit Ω = √(G (m1 + m2)/r0³)
  double zeta = 0.0;         ///< damping ratio c / (2√(k m)) of an anchored spring (0 otherwise)
  double amplitude = 0.0;    ///< m: spring, the envelope at t = 0; orbit, r0
  /// The first spring or attraction on `body`; nullopt (with the reason) if it has neither.
  static std::optional<Oscillator> of(const Scene& scene, std::size_t body, std::string* why);
  /// Spring coordinate y of the body at a state of all bodies, m.
  double coordinate(const Trajectory& tr, std::size_t step) const;
};

/// Period, s. Spring: mean time between successive up-crossings of the equilibrium (y from < 0 to >= 0, times
/// interpolated linearly); damping leaves the spacing of the crossings exactly 2π/ω_d. Orbit: 2π T / (angle the
/// separation swept in T). Empty when fewer than two crossings (or no sweep) are found.
std::vector<Item> period(const Trajectory& tr, const Oscillator& o);
/// Amplitude ratio per step: the extremes of y (refined by the parabola through three samples), then the
/// least-squares slope of log |y_extreme| against time, as exp(slope dt). Empty with fewer than two extremes.
std::vector<Item> amplitudeGrowth(const Trajectory& tr, const Oscillator& o);

/// One step of an engine from `scene`'s initial state at its timeStep: the state of body 0 after it, or nullopt.
using OneStep = std::function<std::optional<BodyState>(const Scene& scene)>;
/// ρ ≤ 1 + kStabilitySlack counts as stable: the round-off of the finite-difference step map is ~1e-15.
inline constexpr double kStabilitySlack = 1e-12;
/// Largest dt at which the one-step map of the scene's linear oscillator (one body, one spring to an anchor, no
/// collider) has spectral radius ≤ 1 + kStabilitySlack. The map is found from `step` itself: the 2×2 Jacobian
/// along the spring's axis by finite differences about the equilibrium (exact: the map is affine); the limit by
/// doubling or halving dt from the scene's, then bisection. `failure` says why when it cannot be measured.
std::vector<Item> stabilityLimit(const Scene& scene, const Oscillator& o, const OneStep& step, std::string* failure);

/// Potential energy of the corrected F8 (½ k (‖d‖ - l)²) and F9 (-G m1 m2 / r) terms at a step, J. With
/// `onlyBody`, only the springs tied from an anchor to that body (a per-body energy); all terms otherwise.
double forcePotential(const Scene& scene, const Trajectory& tr, std::size_t step, std::optional<std::size_t> onlyBody);

}  // namespace pba::crosscheck
