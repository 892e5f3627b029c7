// SPDX-License-Identifier: MIT
// Force records of a scene (docs/report.md): damping F7, springs F8, attraction F9,
// and point forces on 2D rigid bodies (F18).
#pragma once
#include <string>

#include "core/api/math.h"

namespace pba {

/// F7: linear damping force F = -k v on one body.
struct LinearDamping {
  std::string body;
  double k = 0.0;  ///< N·s/m (kg/s), ≥ 0
};

/// F8: a spring from body `first` (x1) to body `second` (x2), or from the fixed point `anchor` (x1) to `first`
/// (then x2) when `second` is empty. Particles and spheres only.
struct Spring {
  std::string first;           ///< body name
  std::string second;          ///< body name, or empty for a spring tied to `anchor`
  Vec3 anchor = Vec3::Zero();  ///< m, the fixed end x1 when `second` is empty
  double k = 0.0;              ///< N/m, > 0
  double restLength = 0.0;     ///< m, ≥ 0
  bool anchored() const { return second.empty(); }
};

/// F9: gravitational attraction between bodies `first` (x1, m1) and `second` (x2, m2). Particles and spheres only.
struct Attraction {
  std::string first, second;  ///< body names
  double G = 0.0;             ///< N·m²/kg², > 0 (a scene's own constant, not necessarily 6.674e-11)
};

/// In which frame a point force's direction is given.
enum class ForceFrame { World, Body };

/// A force applied at a material point of a 2D rigid body (F18: it also gives a moment about G).
struct PointForce {
  std::string body;
  Vec2 force = Vec2::Zero();  ///< N; world axes, or body axes (turning with the body) if frame == Body
  Vec2 point = Vec2::Zero();  ///< m, in the body frame, relative to G (a point of the body)
  ForceFrame frame = ForceFrame::World;
  double until = 1e300;  ///< s: applied during the steps that start before this time
};

}  // namespace pba
