// SPDX-License-Identifier: MIT
// A run of one profile on one scene: every step's state, or why it stopped.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "core/api/engine.h"

namespace pba::crosscheck {

/// m, m/s, rad/s: a state with a coordinate of x or v (or omega) beyond this has exploded (diverged).
constexpr double kExplosionBound = 1e12;

/// The divergence rule of every run, an engine's or one read from a file: a state is diverged when a coordinate of x
/// or v, the angle or omega is not finite, or one of x, v, omega is beyond kExplosionBound.
inline bool isDivergedState(const BodyState& s) {
  const bool finite =
      s.position.allFinite() && s.velocity.allFinite() && std::isfinite(s.angle) && std::isfinite(s.angularVelocity);
  return !finite || s.position.lpNorm<Eigen::Infinity>() > kExplosionBound ||
         s.velocity.lpNorm<Eigen::Infinity>() > kExplosionBound || std::fabs(s.angularVelocity) > kExplosionBound;
}

/// Outcome of running a profile.
enum class RunStatus { Ok, NotApplicable, NotBuilt, Diverged, Error };

struct Trajectory {
  std::string profile;
  RunStatus status = RunStatus::Ok;
  std::string message;   ///< why n/a, the error, or "diverged at step k (t = …)"
  std::string settings;  ///< the engine's settings line
  double dt = 0.0;       ///< s
  std::size_t bodyCount = 0;
  std::vector<BodyState> states;  ///< (steps + 1) × bodyCount, step-major; step 0 is the initial state
  double seconds = 0.0;           ///< wall time the run took where it was made (printed by `run`, not in the report)

  std::size_t sampleCount() const { return bodyCount ? states.size() / bodyCount : 0; }
  const BodyState& at(std::size_t step, std::size_t body) const { return states[step * bodyCount + body]; }
  double time(std::size_t step) const { return static_cast<double>(step) * dt; }
  bool ok() const { return status == RunStatus::Ok; }
};

}  // namespace pba::crosscheck
