// SPDX-License-Identifier: MIT
// Running a suite's cases (one scene each) in worker processes, at most N at a time, with results in suite order.
#pragma once
#include <csignal>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// The signals that stop a run as Ctrl-C does: the caller's handler sets RunOptions::interrupted.
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

/// A case that has just finished, as runCases() reports it (in completion order).
struct CaseDone {
  std::size_t index = 0;       ///< in `files`
  std::size_t finished = 0;    ///< cases finished so far, this one included
  std::size_t total = 0;       ///< cases in the run
  std::size_t running = 0;     ///< workers still running
  double seconds = 0.0;        ///< wall time of the case
  bool internalError = false;  ///< an engine run of it crashed, or its worker failed otherwise (RunOutcome)
};

struct RunOptions {
  int jobs = 1;            ///< at most this many workers at once (below 1: 1)
  bool inProcess = false;  ///< run the cases in this process, one after the other, as for gdb (no isolation)
  /// Set by the caller's handler of kStopSignals. While runCases() waits on its workers they are blocked except
  /// inside its ppoll(), so a Ctrl-C, SIGTERM or SIGHUP wakes it at once: it kills and reaps every worker and returns.
  const volatile std::sig_atomic_t* interrupted = nullptr;
  std::function<void(const CaseDone&)> onFinished;                 ///< each case as it finishes (completion order)
  std::function<void(std::size_t, const SceneResult&)> onInOrder;  ///< case i once cases 0..i have all finished
};

/// How a run of runCases() went.
struct RunOutcome {
  bool interrupted = false;        ///< stopped by `interrupted`; no result is returned
  std::size_t internalErrors = 0;  ///< cases where an engine run crashed or whose worker failed otherwise
};

/// Runs runScene(files[i], engines) for every i, each in a forked worker process (no exec) that sends
/// encodeResult() of its result (what the report uses: rows, sampled states) back through a pipe, which the parent
/// reads to its end, up to a bound of bytes, and decodes; results are in the order of `files` whatever the order of
/// completion, so the output is the same for any `jobs`. A worker ignores kStopSignals and dies with the parent
/// (PR_SET_PDEATHSIG, SIGKILL).
///
/// Crash isolation is per engine run: the worker notes each run it starts (RunWatch) in a page shared with the
/// parent. A worker killed by a signal inside a run (an engine that aborts or segfaults; runProfile()'s test hook
/// CROSSCHECK_TEST_CRASH makes one) is started again on its scene, told that this run crashed: that run becomes an
/// Error trajectory, "the engine crashed: killed by signal 6 (Aborted) in step k", so its profile's rows are verdict
/// error with that note, and every other row of the scene is as without the crash. Each run crashes at most once,
/// so a scene is started at most once more than it has runs. A worker killed outside any run, exiting non-zero or
/// sending undecodable bytes makes its case an internalErrorResult(). Either way the other cases go on and the case
/// counts in RunOutcome::internalErrors. Interrupted: every worker is killed with SIGKILL and reaped, and the result
/// is empty. No worker is left behind when it returns or throws (std::runtime_error when a pipe, a page or a process
/// cannot be made). opt.inProcess runs the cases here with no isolation: a crash ends the process.
///
/// A long scene (at least 10⁵ body-steps: bodies × steps) is split when jobs > 1, so that it does not keep one worker
/// busy while the others are idle: each run it will ask for (plannedRuns()) is first made in a worker of its own and
/// sent back whole (writeRun()); its case is then forked with them (RunCache::preload()) and makes only the runs no
/// plan foresaw. The result is bit for bit the same. A run ahead that crashes or fails is not sent, and the case
/// makes it itself, under crash isolation as above. Test only: CROSSCHECK_TEST_SPLIT=<body-steps> sets the bound
/// (0 splits every scene).
std::vector<SceneResult> runCases(const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                                  const RunOptions& opt, RunOutcome* outcome = nullptr);

/// A scene whose worker failed: the profiles runScene() would show, each run an Error with `message`, and one row
/// per profile with check "internal", verdict "error" and `message` as its note.
SceneResult internalErrorResult(const SceneFile& file, const std::vector<std::string>& engines,
                                const std::string& message);

/// The progress of a run on stderr. On a terminal: one line, updated in place, "[k/N] <last finished scene>
/// (<n> running)", ended by finish(); otherwise one line per finished case, "[k/N] <scene> (1.23 s)".
class Progress {
 public:
  Progress(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}
  void update(const CaseDone& d, const std::string& scene);
  void finish();  ///< ends the terminal's line, if one was started

 private:
  std::FILE* out_;
  bool terminal_;
  bool started_ = false;
};

}  // namespace pba::crosscheck
