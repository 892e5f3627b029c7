// SPDX-License-Identifier: MIT
// CoreEngine: the course's simulation loop (F5) for particles and spheres, static colliders and pairs, with the
// forces F6–F9 evaluated on the whole state by every integrator (F4, semi-implicit Euler, midpoint, RK4).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/api/engine.h"
#include "core/broadphase/broadphase.h"
#include "core/engine/rigid_world.h"
#include "core/forces/force_field.h"
#include "core/integrators/euler.h"
#include "core/integrators/runge_kutta.h"

namespace pba {

class CoreEngine final : public Engine {
 public:
  /// `name` is what name() reports (the harness's profile name); `variant` is the profile's choice of integrator,
  /// formulas and mistake; the solver settings (passes, broad phase) come from the scene.
  CoreEngine(std::string name, CoreVariant variant);

  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override;
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override;

 private:
  void loadStaticRestitution(const Scene& scene);  // staticRestitution_ and staticRow_ from the materials
  void rememberPositions();                        // x(t) into previousPositions_ (scenes with triangles)
  bool usesStageForces() const;  // midpoint and RK4 evaluate F6–F9 at their stages, not once per step
  void computeForces();          // F6–F9 on the state at t into forces_ (Euler schemes)
  void integrate();              // F4, semi-implicit, midpoint or RK4
  void resolveCollisions();      // F16: settings_.collisionPasses sweeps of the two below
  void resolveBodyPairs();       // F29 broad phase, F13 test, F14 impulse, F15 correction
  void resolveStaticContacts();  // F10–F12 against planes, static spheres, triangles
  void respondStatic(std::size_t i, const Vec3& normal, double s, double restitution);  // F11 + F12
  double pairRestitution(std::int32_t i, std::int32_t j) const;
  double staticRadius(std::size_t i) const;  // body i's radius in F10 against static colliders (0 for IgnoreRadius)
  double mistakenRestitution(double e, Mistake factorMistake) const;  // ε giving 1 + ε = ε under that mistake
  double correctionRestitution(double e) const;                       // the ε of F12/F15's factor 1 + ε

  std::string name_;
  CoreVariant variant_;
  SolverSettings settings_;
  Scene scene_;
  std::vector<PointMass> bodies_;
  std::vector<double> radius_;
  ForceField forceField_;                  // F6–F9 on a whole state
  std::vector<Vec3> forces_;               // per step, the forces at the start of the step (Euler schemes)
  RungeKuttaScratch scratch_;              // stages of the midpoint and RK4 steps
  std::vector<Vec3> previousPositions_;    // positions at t, for the triangle crossing test (F10); empty without
  std::vector<Vec3> triangleNormals_;      // unit normals of scene_.triangles, from load()
  std::vector<double> staticRestitution_;  // [row * statics + k]: planes, then spheres, then triangles; distinct rows
  std::vector<std::uint32_t> staticRow_;   // per body: its row of staticRestitution_
  std::unordered_map<std::uint64_t, double> explicitPairs_;  // body–body ε given in the scene
  std::unique_ptr<BroadPhase> broadPhase_;
  std::vector<double> sx_, sy_, sz_;  // broad-phase input (structure of arrays)
  std::vector<BodyPair> pairs_;
  std::unique_ptr<RigidWorld> rigid_;  // set when the scene has boxes or polygons (F17–F28)
};

}  // namespace pba
