// SPDX-License-Identifier: MIT
// Which case or run ahead a run of runCases() starts next (parallel.h): cases run again, split scenes and their
// runs ahead, then the others in suite order.
#pragma once
#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// What a worker is started on: case `index`, or one of its runs ahead.
struct Job {
  std::size_t index = 0;
  std::optional<RunKey> ahead;
};

/// The cases of a run with workers: which is next, which run again (a run of theirs crashed), the runs ahead of the
/// split ones, and their state. A scene is split when there is more than one job and it has at least
/// kSplitBodySteps body-steps (bodies × steps): its planned runs (plannedRuns()) are made ahead, each in a worker of
/// its own, the most costly scene's first, and its case starts once they are all back.
class CaseSchedule {
 public:
  using Clock = std::chrono::steady_clock;
  CaseSchedule(const std::vector<SceneFile>& files, const std::vector<std::string>& engines, std::size_t jobs);
  /// The next job: a case to run again first (the cases after it wait for it to be reported in order), then a split
  /// case whose runs are back (it is among the longest), then the runs ahead, then the others in order. Nothing
  /// while the only cases left wait for their runs.
  std::optional<Job> take();
  /// A run ahead of case `index` is back: `run` when it came back whole, nothing when the case is to make it itself.
  void runAheadBack(std::size_t index, const RunKey& key, std::optional<Trajectory> run);

  std::size_t finished = 0, inOrder = 0;  ///< cases finished; cases reported in order (reportInOrder)
  std::vector<std::size_t> again;         ///< cases to run again, the next one last
  std::vector<std::optional<SceneResult>> done;
  std::vector<std::map<RunKey, std::string>> crashed;  ///< each case's runs that killed a worker, with the message
  std::vector<Clock::time_point> start;                ///< when each case's first job started
  std::vector<PreloadedRuns> preloaded;                ///< per case: its runs ahead that came back

 private:
  Job startCase(std::size_t i);
  std::size_t next_ = 0;              ///< the first case in suite order that may not have started
  std::vector<Job> ahead_;            ///< runs ahead not started yet, the next one last
  std::vector<std::size_t> split_;    ///< the split cases, the most costly first
  std::vector<std::size_t> pending_;  ///< per case: its runs ahead not back yet
  std::vector<bool> started_;         ///< per case: a job of it (the case or a run ahead) was started
  std::vector<bool> caseTaken_;       ///< per case: the case itself (not a run ahead) was started
};

}  // namespace pba::crosscheck
