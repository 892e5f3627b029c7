// SPDX-License-Identifier: MIT
// `crosscheck grade SUBMISSION...` (docs/solver-protocol.md, "grade"): many solvers at once, each a column judged on
// the suite (or the scenes given) in a report folder of its own, and one gradebook of them all. A submission is
// untrusted code: each runs in the bubblewrap sandbox unless told --no-sandbox.
#pragma once
#include <csignal>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/cli/solver_columns.h"
#include "crosscheck/workers/parallel.h"

namespace pba::crosscheck {

/// The entry point of a submission folder: the program `grade` runs in it (docs/solver-protocol.md).
inline constexpr const char* kSubmissionEntryPoint = "solve";

struct GradeArgs {
  std::vector<std::string> submissions;  ///< folders (each with kSubmissionEntryPoint) or NAME=COMMAND
  std::vector<std::string> scenes;       ///< --scene (repeatable): these scenes; none: the whole suite
  std::string out = "grades";
  std::string as = profilesFor(kVerifyAs).front();  ///< core
  bool noSandbox = false;
  double seconds = 60.0;
  int jobs = 1;
  std::optional<std::string> shard;  ///< --shard K/N: only shard K of the submissions
};

/// The file a grade shard leaves in its grade folder beside the gradebook, for `crosscheck merge`: the shard, the
/// profile judged as, the scenes and every submission's name of the whole grade (grade_merge.h).
inline constexpr const char* kGradeShardRecord = "grade-shard.json";

/// What the gradebook says of one submission.
struct Grade {
  std::string name;
  int scenes = 0, passed = 0, failed = 0, errors = 0, notApplicable = 0, exitCode = 0;
  std::set<std::string> mistakes = {};  ///< the hint models its failed rows name (core+...), and the other scheme
                                        ///< when its scheme row fails
};

/// Writes `text` to `path` through a temporary file in the same folder, renamed over it (never half-written).
void writeAtomically(const std::string& path, const std::string& text);
/// grade's line for one submission: "grade: NAME: S scene(s), P passed, F failed, E error(s); named: ...".
void printGradeLine(std::ostream& out, const Grade& g);
/// gradebook.csv and gradebook.json in `out`, each written through a temporary file (never half-written).
void writeGradebook(const std::string& out, const std::vector<Grade>& grades);
/// The grade folder's problem ("" if none): it must be absent, empty, or hold only what grade or merge wrote there.
std::string gradeFolderProblem(const std::string& out);

/// Runs `grade`; returns the exit code (0 every submission passes every check it was judged by, 1 one failed, 2
/// interrupted, 3 internal error); throws InputError (exit 4) for bad input, before anything runs or is written.
int runGrade(const GradeArgs& args, const std::string& scenesDir, const volatile std::sig_atomic_t* interrupted);

}  // namespace pba::crosscheck
