// SPDX-License-Identifier: MIT
// The Engine interface every profile implements: core, analytic, Bullet, ODE (docs/profiles.md).
#pragma once
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba {

/// State of one body, in scene order; world frame, centre of mass.
struct BodyState {
  Vec3 position = Vec3::Zero();  ///< m
  Vec3 velocity = Vec3::Zero();  ///< m/s
  double angle = 0.0;            ///< rad
  double angularVelocity = 0.0;  ///< rad/s
};

class Engine {
 public:
  virtual ~Engine() = default;
  /// The profile name it was made with (the harness's registry gives it; core and the adapters spell none).
  virtual std::string name() const = 0;
  /// Whether this engine can express the scene; if not, `whyNot` says why (the report prints it).
  virtual bool supports(const Scene& scene, std::string* whyNot) const = 0;
  /// Builds the scene; throws std::invalid_argument on a scene it cannot express.
  virtual void load(const Scene& scene) = 0;
  /// Advances exactly one scene.timeStep (no accumulator, no substeps).
  virtual void step() = 0;
  /// Bodies in scene order.
  virtual std::vector<BodyState> state() const = 0;
  /// One line recording every setting of this profile, printed in each report header.
  virtual std::string settings() const = 0;
};

}  // namespace pba
