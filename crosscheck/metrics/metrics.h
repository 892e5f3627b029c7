// SPDX-License-Identifier: MIT
// Metrics measured on a trajectory: apexes, impacts, rest, deviation from a reference, energy.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/api/scene.h"
#include "crosscheck/metrics/trajectory.h"

namespace pba::crosscheck {

/// One measured number with the quantities its tolerance may use (v_impact, t, k, ...).
struct Item {
  std::string label;  ///< e.g. "apex_2"
  double value = 0.0;
  std::string unit;  ///< "m", "s", "J", "1"
  std::map<std::string, double> vars;
};

/// Height of the body's lowest point above the scene's first plane (or along -g when there is none). For a box
/// or polygon the lowest point is its lowest vertex at the state's angle.
struct HeightFrame {
  Vec3 point = Vec3::Zero();
  Vec3 up = Vec3::UnitY();
  double radius = 0.0;
  std::vector<Vec2> outline;  ///< body frame (boxes and polygons), empty for spheres and particles
  static HeightFrame of(const Scene& scene, std::size_t body);
  double height(const BodyState& s) const;
  double speedUp(const BodyState& s) const { return s.velocity.dot(up); }
};

/// Apexes: samples where the upward speed goes from > 0 to ≤ 0, refined by the parabola through three
/// samples (exact for a trajectory quadratic in the step index, as all three integrators give under gravity).
std::vector<Item> apexHeights(const Trajectory& tr, const HeightFrame& f, std::size_t body);
/// Impacts: the first sample whose upward speed is > 0 after a sample < 0 (the step that reversed it).
std::vector<Item> impactTimes(const Trajectory& tr, const HeightFrame& f, std::size_t body);
/// Rest height: the lowest point's height at the last sample, m.
std::vector<Item> restHeight(const Trajectory& tr, const HeightFrame& f, std::size_t body);
/// Deepest the body's lowest point is seen behind the plane at any sample, m (0 if never): after F12 a
/// point is back on the free side at every sample; an engine that corrects over later steps is not.
std::vector<Item> maxDepth(const Trajectory& tr, const HeightFrame& f, std::size_t body);
/// Speed below which a body counts as at rest, m/s: (2 e / (1 - e) + 2) g dt, e its restitution on the plane.
/// No per-step scheme reaches v = 0 on a plane: core (F4 + F11 + F12) ends in micro-bounces whose launch speed is
/// the fixed point of u = e (u + 2 g dt), i.e. 2 e g dt / (1 - e), plus one step of gravity when sampled;
/// one more g dt of slack is added. 0 when e = 1 (a perfectly elastic ball never rests).
double restSpeed(const Scene& scene, std::size_t body, double dt);
/// Time to rest: first sample after which |v| ≤ vRest for good; NaN if the body never rests.
std::vector<Item> timeToRest(const Trajectory& tr, std::size_t body, double vRest);
/// Deviation from a reference trajectory, minus an expected offset along gravity: max and RMS, m.
/// `offset[k]` is the expected signed displacement along ĝ at sample k (empty: none).
std::vector<Item> trajectoryDeviation(const Trajectory& tr, const Trajectory& ref, std::size_t body,
                                      const Vec3& gravityDir, const std::vector<double>& offset);
/// Tilt at the last sample of a box or polygon resting on the first plane: the smallest angle between one of its
/// edges and the plane, rad (0 = lying flat on a side).
std::vector<Item> restTilt(const Trajectory& tr, const Scene& scene, std::size_t body);
/// Angle deviation from a reference run, minus an expected signed offset per sample: max |Δθ| and its time, rad.
std::vector<Item> angleDeviation(const Trajectory& tr, const Trajectory& ref, std::size_t body,
                                 const std::vector<double>& offset);
/// Mechanical energy change E(end) - E(0), E = ½ m v² - m g·x (+ ½ k (‖d‖ - l)² of springs from an anchor), J.
std::vector<Item> energyDrift(const Trajectory& tr, const Scene& scene, std::size_t body);
/// Least-squares slope of log(error) against log(dt).
double fitOrder(const std::vector<double>& dts, const std::vector<double>& errors);

}  // namespace pba::crosscheck
