// SPDX-License-Identifier: MIT
// The forces F6–F9 on every particle and sphere as a function of the whole state: what each integrator evaluates.
#pragma once
#include <cstddef>
#include <vector>

#include "core/api/scene.h"
#include "core/integrators/euler.h"

namespace pba {

/// Weight F6 and damping F7 on each body, springs F8 and attractions F9 between bodies (or to anchors). Springs
/// couple the bodies, so the force on one depends on the others' positions: it is evaluated on a whole state.
class ForceField {
 public:
  /// Resolves the scene's body names to indices; `variant` selects the corrected or printed F8 and F9.
  void load(const Scene& scene, FormulaVariant variant);
  /// forces[i] = the total force on bodies[i] (scene order) at that state, N.
  void evaluate(const std::vector<PointMass>& bodies, std::vector<Vec3>& forces) const;

 private:
  struct SpringLink {
    std::size_t a = 0, b = 0;  // x1 = bodies[a] (or anchor), x2 = bodies[b]
    bool anchored = false;
    Vec3 anchor = Vec3::Zero();
    double k = 0.0, restLength = 0.0;
  };
  struct AttractionLink {
    std::size_t a = 0, b = 0;
    double Gm1m2 = 0.0;  // G m1 m2, N·m²
  };
  Vec3 gravity_ = Vec3::Zero();
  FormulaVariant variant_ = FormulaVariant::Corrected;
  std::vector<double> damping_;
  std::vector<SpringLink> springs_;
  std::vector<AttractionLink> attractions_;
};

}  // namespace pba
