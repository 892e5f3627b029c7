// SPDX-License-Identifier: MIT
// The errata report: one row per formula that docs/formulas.md corrects, with the scene that shows the difference and
// the difference measured there (core-printed against the reference, and the corrected core beside it).
#pragma once
#include <string>
#include <vector>

#include "core/api/scene.h"
#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// One correction of docs/formulas.md and where the suite measures it.
struct Erratum {
  std::string id;         ///< "F23"
  std::string what;       ///< "polygon vs plane: angular update"
  std::string printed;    ///< the form as printed
  std::string corrected;  ///< the corrected form
  std::string scene;      ///< the scene whose `differ` check pins it
  std::string metric;     ///< the metric of that check
  std::string quantity;   ///< the item shown (e.g. "omega")
  /// The integrator of the core profile shown with the corrected form (F4 by default: the profile `core`).
  Integrator corrected_integrator = Integrator::ExplicitEuler;
};

const std::vector<Erratum>& errata();

/// What the suite measured for an erratum: the printed form's row (core-printed, its differ check) or the corrected
/// form's (the core profile of its corrected_integrator): "measured unit against reference (check), deviation d:
/// verdict", or why not.
std::string erratumMeasured(const std::vector<SceneResult>& results, const Erratum& e, bool printed);

/// The markdown section: a table with, per erratum, the printed and corrected forms, the scene, the printed
/// form's measured value against its reference and the corrected core's value (or why it was not measured).
std::string errataMarkdown(const std::vector<SceneResult>& results);

}  // namespace pba::crosscheck
