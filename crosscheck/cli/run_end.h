// SPDX-License-Identifier: MIT
// The end of `run` and of `merge` (which ends as the unsharded run would have): the failure lines, the closing
// line and the exit code.
#pragma once
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/workers/parallel.h"

namespace pba::crosscheck {

/// Where the wall time of a run went, printed at its end (the suite's speed is read from it, docs/tests.md).
struct RunTimes {
  double loaded = 0.0;   ///< s from the start: the scenes loaded and checked
  double ran = 0.0;      ///< s from the start: every case run
  double longest = 0.0;  ///< s: the longest case, from its first worker's start to its result
  std::string longestScene;
  std::map<std::string, double> runSeconds;  ///< per profile, summed over the scenes (SceneResult::runSeconds)
  void finished(const CaseDone& d, const std::string& scene);
  void addRuns(const std::vector<SceneResult>& results);
  /// "crosscheck: 43 scenes in 6.12 s of wall time (-j 2): loading 0.05 s, running 5.80 s, the report 0.27 s; the
  /// longest case box_settle 3.95 s", then where the running went: "crosscheck: engine runs 30.12 s in all (each
  /// run's wall time, summed): jolt 9.41 s, dart 3.05 s, ..." (most first; every profile that stepped a scene)
  void print(std::ostream& out, std::size_t scenes, const RunOptions& opt, double total) const;
};

/// The failed rows of a scene's result on stdout, one line each ("fail: <scene> <engine> <check> ...").
void printFailures(const SceneResult& r);

/// After the report is written: the internal-error line on stderr (when `internalErrors`), the closing line
/// "crosscheck: P passed, F failed, S skipped" on stdout, and the exit code: 3 on an internal error, 1 when a check
/// failed, `skipCode` when no row was judged, else 0.
int closeRun(const std::vector<SceneResult>& results, std::size_t internalErrors, int skipCode);

}  // namespace pba::crosscheck
