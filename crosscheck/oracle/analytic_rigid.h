// SPDX-License-Identifier: MIT
// Event-exact motion of 2D rigid bodies for the `analytic` profile: closed-form flights (F2 for G, θ quadratic
// under a constant couple, F20) between exact contact instants, where F23 (plane) or F27 (pair) acts at the
// F22/F26 contact point, in their corrected forms. The contact mechanics are the harness's own
// (rigid_contact_oracle.h), not core's: a defect in core cannot move this reference with it.
#pragma once
#include <string>
#include <vector>

#include "core/api/engine.h"
#include "crosscheck/oracle/rigid_contact_oracle.h"

namespace pba::crosscheck {

class RigidEventSimulation {
 public:
  /// Whether the scene has a closed-form flight: only boxes and polygons, no F7 drag, and point forces only as
  /// couples (forces in the body frame summing to zero on each body, applied for the whole run).
  static bool fits(const Scene& scene, std::string* why);
  /// Finds every contact up to `horizon` (s). Returns false, with the reason, when the contacts come too often
  /// to follow one by one (a body coming to rest by rocking or bouncing: an infinite sequence of impacts).
  bool build(const Scene& scene, double horizon, std::string* why);
  /// Bodies at time t.
  std::vector<BodyState> at(double t) const;
  /// Constant angular acceleration of body i from its couples, rad/s² (F18, F20).
  static double angularAcceleration(const Scene& scene, std::size_t i);

  static constexpr std::size_t kMaxEvents = 200;

 private:
  struct Snapshot {
    double t;
    std::vector<PlanarBody> bodies;  // right after the event's impulse
  };
  std::vector<PlanarBody> advance(const Snapshot& s, double t) const;
  // Gaps of every contact candidate (body–plane, then body pairs) for bodies in these states.
  void gaps(const std::vector<PlanarBody>& b, std::vector<double>& out) const;
  void apply(std::vector<PlanarBody>& b, std::size_t candidate) const;
  /// Takes the scene's bodies (outlines, constant angular accelerations) and returns their state at t = 0.
  Snapshot initialState(const Scene& scene);
  /// The armed candidate whose gap turns from > 0 at t0 to ≤ 0 at t1 (`after`, its gaps at t1) first, and its
  /// instant `tHit`; after.size() when none does.
  std::size_t firstContact(double t0, double t1, const std::vector<double>& after, const std::vector<bool>& armed,
                           double& tHit) const;
  /// The instant in [t0, t1] where candidate c's gap reaches 0, by bisection from the latest snapshot.
  double contactInstant(double t0, double t1, std::size_t c) const;

  Scene scene_;
  std::vector<std::vector<Vec2>> outlines_;
  std::vector<double> alpha_;
  std::vector<Snapshot> snapshots_;
};

/// A body that falls flat onto a plane: not turning, no couple, and the mean of its lowest vertices right below G
/// along the normal, so F23 acts through G and the body moves as a point (the bounce sequence applies). Returns
/// the height of G above its lowest point, or a negative number when the body is not such a case.
double flatDropOffset(const Scene& scene, std::size_t body);

}  // namespace pba::crosscheck
