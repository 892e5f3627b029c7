// SPDX-License-Identifier: MIT
// What `crosscheck verify` checks besides the scene's checks (verify.cpp): that the scene can grade the claimed
// profile from a file, that the CSV's digits can support the checks' tolerances, that the run is the claimed scheme;
// and the words of its closing lines (docs/verify.md).
#pragma once
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/checks/checks.h"
#include "crosscheck/cli/verify.h"
#include "crosscheck/scene/scene_file.h"
#include "crosscheck/scene/trajectory_csv.h"

namespace pba::crosscheck {

/// Why a check cannot grade a trajectory read from a file ("" when it can): a dt sweep runs the scene at other time
/// steps, stability_limit steps the engine itself.
std::string whyAFileCannotBeGraded(const CheckSpec& c);

/// Throws InputError (exit 4) when no check of `file` grades `as` from a file: naming the scene, the profile, and the
/// scenes of the suite in `scenesDir` that do.
void requireACheckFor(const SceneFile& file, const std::string& as, const std::string& scenesDir);

/// One check as verify grades it: its rows, or (when it cannot grade a file) the reason.
struct GradedCheck {
  std::size_t index = 0;
  bool judges = false, shows = false;
  std::string cannot;  ///< whyAFileCannotBeGraded(), for a judged check
  std::vector<Row> rows;
};

/// Throws InputError (exit 4) when a short column's rounding reaches the tolerance of a judged row in its unit: the
/// digits cannot support that check. `csv` names the file.
void requireDigitsFor(const std::string& csv, const std::vector<ShortColumn>& shortColumns,
                      const std::vector<GradedCheck>& graded, const SceneFile& file);
/// The warning lines of the short columns (none: nothing printed).
void printShortColumns(std::ostream& out, const std::string& csv, const std::vector<ShortColumn>& shortColumns);

/// The line of the distances to the hint models: a model whose distance is no number (it did not run, or one of the
/// runs diverged) is listed with the reason instead of `nan m`; `reading`: the reading model they ran under ("":
/// core's reading).
void printNearestModels(std::ostream& out, const Scene& scene, const Trajectory& mine,
                        const std::vector<std::pair<std::string, double>>& distances, const std::string& reading = "");

/// What the scheme line found: the run is the claimed scheme, the other one (a failure), neither, or it was not judged
/// (the two schemes are not apart by more than twice the CSV's rounding here, or a run is missing).
struct SchemeVerdict {
  enum class Kind { NotJudged, Claimed, Other, Neither };
  Kind kind = Kind::NotJudged;
  double toClaimed = 0.0;  ///< the run's RMS distance to the claimed scheme's run, m
  double half = 0.0;       ///< half the distance between the two schemes' runs, m: the bound that splits them
  bool fails() const { return kind == Kind::Other; }
};

/// The scheme line: whether `mine` is the scheme `as` claims (within half the distance between the two schemes of
/// kVerifyAs on this scene), the other one (also nearer it than any of `modelDistances`, the hint models), or
/// neither. `claimedRun` and `otherRun` are the two schemes under the reading the run follows (verify_readings.h):
/// `as` and its other scheme under core's.
SchemeVerdict printScheme(std::ostream& out, const Scene& scene, const Trajectory& mine, const std::string& as,
                          const std::vector<ShortColumn>& shortColumns,
                          const std::vector<std::pair<std::string, double>>& modelDistances,
                          const std::string& claimedRun, const std::string& otherRun);

/// The fallback hint's step-by-step comparison, with the real scene and a command that writes the claimed
/// profile's trajectory.
std::string compareStepByStep(const VerifyOptions& o, const std::string& sceneName);

}  // namespace pba::crosscheck
