// SPDX-License-Identifier: MIT
// A check of a scene judged on each profile: measured vs reference vs tolerance, one row per item (checks.cpp).
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// One line of checks.csv: one item of one check on one profile.
struct Row {
  std::string scene, engine, check, quantity;
  double measured = 0.0, reference = 0.0, deviation = 0.0, tolerance = 0.0;  ///< NaN when not measured
  std::string unit;
  Verdict verdict = Verdict::Pass;  ///< a row verdict: pass, fail, info, n/a, error, diverged
  std::string note;                 ///< why n/a, the error, or extra detail
  std::size_t checkIndex = 0;
  CheckMode mode = CheckMode::Agree;  ///< of its check: agree passes at use <= 1, differ at use > 1
};

/// The checkIndex of a solver column's scheme row (`run --solver`, `grade`): verify's scheme line as a row, of no check
/// of the scene file. It passes when the run is the scheme the column claims, within half the distance between the
/// two schemes on the scene, and fails when it is the other one (crosscheck/cli/verify_checks.h SchemeVerdict).
constexpr std::size_t kSchemeCheck = static_cast<std::size_t>(-1);

/// A row's use of its tolerance, |deviation| / tolerance: 0.5 is half of what the check allows, 1 its edge. An agree
/// row passes at use <= 1, a differ row at use > 1 (the use is then how many tolerances apart the two are); on an
/// informational row it is the departure in tolerances, not judged. A tolerance of 0 gives 0 for a deviation of 0
/// and infinity otherwise. NaN when the deviation or the tolerance is not a number (the row measured nothing).
double rowUse(const Row& row);

/// The use of check `checkIndex` in `rows` (a scene's): the largest rowUse over its judged rows (pass or fail), or
/// with `informational` over its info rows; only rows of `profile` when it is not empty. NaN when no row has one.
double checkUse(const std::vector<Row>& rows, std::size_t checkIndex, bool informational,
                const std::string& profile = "");

/// Below this use a judged agree check must give the reason in its `why` (kLowUseMarker), or a tighter bound.
constexpr double kLowUse = 0.01;
/// The phrase a check's `why` carries when its judged use is below kLowUse, followed by the reason (docs/scenes.md).
inline constexpr const char* kLowUseMarker = "use below 1 %:";

/// A row of check `index` of the scene for `profile`, nothing measured yet (NaN numbers, verdict pass).
Row emptyRow(const SceneFile& file, std::size_t index, const std::string& profile);

/// The engine runs evaluateCheck() will ask `runs` for at its check's window and F16 passes, as far as they can be
/// told without running: each of its profiles in `selected` and its reference. Not those of a dt sweep. A run it
/// names that the check does not use costs time, never a result: the keys are RunCache's own (keyOf).
std::vector<RunKey> plannedCheckRuns(const SceneFile& file, std::size_t index, RunCache runs,
                                     const std::vector<std::string>& selected);

/// Evaluates one check of the scene for each of its profiles in `selected`.
std::vector<Row> evaluateCheck(const SceneFile& file, std::size_t index, RunCache& runs,
                               const std::vector<std::string>& selected);

}  // namespace pba::crosscheck
