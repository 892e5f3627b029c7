// SPDX-License-Identifier: MIT
// The `analytic` profile: closed forms sampled at t = n dt (F2, linear drag under F7, event-exact bounces F11).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/api/engine.h"
#include "crosscheck/oracle/analytic_events.h"
#include "crosscheck/oracle/analytic_oscillator.h"
#include "crosscheck/oracle/analytic_rigid.h"

namespace pba::crosscheck {

/// Event-exact bounce sequence of a point in 1D: height s(t) ≥ 0 above a plane, acceleration a (< 0 to fall).
struct BounceSequence {
  double s0 = 0.0, u0 = 0.0, a = 0.0, e = 1.0;
  std::vector<double> impactTimes;  ///< s, every impact up to the horizon (or the Zeno limit)
  std::vector<double> outSpeeds;    ///< m/s, normal speed just after each impact (ε times the incoming)
  double restTime = -1.0;           ///< s, Zeno limit t_k + 2 ε u_k / (|a| (1 - ε)); < 0 if none before horizon
  /// Builds the sequence up to `horizon` seconds.
  static BounceSequence build(double s0, double u0, double a, double e, double horizon);
  /// Height and normal velocity at time t.
  void at(double t, double* s, double* u) const;
};

/// F2 with optional F7 drag: position and velocity of a free point at time t (k = 0 gives F2 exactly).
void freeMotion(const Vec3& x0, const Vec3& v0, const Vec3& g, double k, double m, double t, Vec3* x, Vec3* v);

class AnalyticEngine final : public Engine {
 public:
  /// `name` is what name() reports (the harness's profile name).
  explicit AnalyticEngine(std::string name = {}) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override;
  void load(const Scene& scene) override;
  void step() override { ++stepIndex_; }
  std::vector<BodyState> state() const override;
  std::string settings() const override;

 private:
  std::string name_;
  struct Track {
    int plane = -1;         // the one plane this body can hit, or -1
    BounceSequence bounce;  // normal motion against that plane
    double offset = 0.0;    // height of the centre above the body's lowest point (radius, or a flat box's h/2)
  };
  // Which closed form a scene of boxes and polygons takes: none (n/a), the flat drop, or the events.
  enum class RigidMode { None, Flat, Events };
  static RigidMode rigidMode(const Scene& scene, std::string* why);
  static bool usesEvents(const Scene& scene);  // pairs, static spheres or triangles
  Scene scene_;
  bool events_ = false;
  EventSimulation eventSim_;
  bool rigidEvents_ = false;
  RigidEventSimulation rigidSim_;
  bool pairForces_ = false;  // springs or attractions: the oscillator or the circular orbit
  ForceOracle forceOracle_;
  std::vector<Track> tracks_;
  long long stepIndex_ = 0;
};

}  // namespace pba::crosscheck
