// SPDX-License-Identifier: MIT
// `crosscheck grade SUBMISSION...` (docs/solver-protocol.md, "grade"): many solvers at once, each a column judged on
// the suite (or the scenes given) in a report folder of its own, and one gradebook of them all. A submission is
// untrusted code: each runs in the bubblewrap sandbox unless told --no-sandbox.
#pragma once
#include <csignal>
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
};

/// Runs `grade`; returns the exit code (0 every submission passes every check it was judged by, 1 one failed, 2
/// interrupted, 3 internal error); throws InputError (exit 4) for bad input, before anything runs or is written.
int runGrade(const GradeArgs& args, const std::string& scenesDir, const volatile std::sig_atomic_t* interrupted);

}  // namespace pba::crosscheck
