// SPDX-License-Identifier: MIT
// `crosscheck verify`: the teaching oracle. Grades a trajectory written by someone else's solver against a
// scene's checks, as if it were one of the core profiles, and names the most likely cause of each failure.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/runner.h"

namespace pba::crosscheck {

struct VerifyOptions {
  std::string scene;       ///< a scene name of the suite, or a path to a .toml file
  std::string trajectory;  ///< the CSV written by the solver under test (trajectory_csv.h)
  /// The profile whose checks judge it: one the registry marks kVerifyAs (core, F4, by default; or core-symplectic).
  std::string as = profilesFor(kVerifyAs).front();
  std::string scenesDir;
  bool json = false;  ///< one JSON object instead of the text (docs/verify.md, "JSON")
};

/// A model of what the solver under test may have done: a core profile, or core with a classic mistake.
struct HintModel {
  std::string engine;  ///< a profile or hint model of the registry, e.g. core-symplectic, core+no-correction
  std::string cause;   ///< the hint printed when the trajectory is closest to this model
};

/// The models compared with the trajectory when `as` is the profile it should match.
std::vector<HintModel> hintModels(const std::string& as);

/// RMS distance between the positions of two runs over their common samples, m (NaN if either did not run);
/// verify_models.h has the one that counts the turn of boxes and polygons too.
double rmsDistance(const Trajectory& a, const Trajectory& b);

/// Runs verify; writes the report to `out`. Returns 0 (every check passes), 1 (a check failed); throws
/// InputError for bad input (exit 4).
int runVerify(const VerifyOptions& options, std::ostream& out);

}  // namespace pba::crosscheck
