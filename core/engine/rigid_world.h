// SPDX-License-Identifier: MIT
// The course's loop (F5) for 2D rigid bodies: boxes and convex polygons against planes and each other.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/api/engine.h"
#include "core/broadphase/broadphase.h"
#include "core/rigid2d/rigid_body.h"

namespace pba {

/// What CoreEngine runs when a scene has boxes or polygons. Per step: forces (F6, F7, point forces with their
/// moment F18), integration (F20, F21 with F4 or semi-implicit), then `collisionPasses` sweeps (F16) of: body
/// pairs found by a broad phase on bounding circles (F29) and bounding boxes, SAT (F24) with the contact of F26,
/// the impulse F27 and the correction F28; then planes: F22 contact, F23 impulse, and a push out along the normal.
class RigidWorld {
 public:
  /// Why core cannot run `scene` as a rigid-body scene (empty if it can).
  static std::string unsupported(const Scene& scene);
  /// F19: the moment of inertia about G of a box (m (l² + h²)/12) or polygon (uniform density) that core uses
  /// (kg m²); `crosscheck scene --json` prints it, so a solver written elsewhere uses the same number.
  static double inertiaAboutG(const Body& body);
  void load(const Scene& scene, const SolverSettings& settings, const CoreVariant& variant);
  void step();
  std::vector<BodyState> state() const;

 private:
  struct AppliedForce {
    std::size_t body;
    Vec2 force, point;  // N; m, body frame
    bool bodyFrame;
    double until;  // s
  };
  void computeForces();         // F6, F7, F18 into force_ and torque_
  void integrate();             // F20, F21
  void resolveCollisions();     // F16 passes of the two below
  void resolvePairs();          // F29, F24, F26, F27, F28
  void resolvePlanes();         // F22, F23, push out
  void refresh(std::size_t i);  // world vertices and bounding box of body i after it moved
  double pairRestitution(std::size_t i, std::size_t j) const;
  double impulseRestitution(double e) const;  // the ε F23/F27 use: e, or e - 1 under Mistake::EInsteadOfOnePlusE
  Vec2 impulseNormal(const Vec2& n, double vn) const;             // n, or -n for a separating contact (a mistake)
  void mistakenSpin(rigid2d::RigidBody& b, double before) const;  // the angular mistakes of F23/F27, after them

  Scene scene_;
  SolverSettings settings_;
  CoreVariant variant_;
  PlaneReading reading_;  // where the course is silent about a polygon on a plane (scene.h): variant_.reading
  long long steps_ = 0;   // steps taken
  std::vector<rigid2d::RigidBody> bodies_;
  std::vector<std::vector<Vec2>> local_, world_;  // outlines: body frame, and world frame at the current state
  std::vector<Vec2> lo_, hi_;                     // world bounding boxes
  std::vector<double> boundingRadius_, damping_;
  std::vector<AppliedForce> forces_;
  std::vector<Vec2> planePoint_, planeNormal_;
  std::vector<double> planeRestitution_;  // [body * planes + k]
  std::unordered_map<std::uint64_t, double> explicitPairs_;
  std::unique_ptr<BroadPhase> broadPhase_;
  std::vector<double> sx_, sy_, sz_;
  std::vector<BodyPair> pairs_;
  std::vector<Vec2> force_;  // per step: sum of forces (N) and of their moments about G (N m)
  std::vector<double> torque_;
};

}  // namespace pba
