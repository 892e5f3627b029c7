// SPDX-License-Identifier: MIT
// `crosscheck run --solver NAME=CMD [--as P]` (docs/solver-protocol.md): a program as a column of the whole report,
// run once per scene on the scene's JSON, its CSV judged by the checks of profile P as `crosscheck verify` judges a
// file (the same rows, readings and hints). A crash, a hang, garbage or a scene it does not support costs its own
// rows of that scene only.
#pragma once
#include <string>

#include <vector>
#include "crosscheck/checks/checks.h"

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/workers/solver_process.h"

namespace pba::crosscheck {

/// The command line's solver options.
struct SolverOptions {
  std::vector<std::string> solvers;                 ///< NAME=CMD, each a column
  std::string as = profilesFor(kVerifyAs).front();  ///< the profile whose checks judge them (core)
  SolverLimits limits;
  bool sandbox = false;  ///< run them in bubblewrap (a solver you did not write; `run` trusts yours by default)
  std::vector<std::string> readOnly = {};  ///< folders the sandbox shows read-only (a submission's own)
};

/// Why `name` cannot name a solver column ("" if it can): it names the column and its files, so 1 to 64 letters,
/// digits, '.', '_' or '-', not starting with '.', and no profile's or hint model's.
std::string solverNameProblem(const std::string& name);

/// One solver's run of one scene and its rows, graded as verify grades a file, with how long each half took.
struct SolverSceneRun {
  Trajectory run;
  std::vector<Row> rows;
  double processSeconds = 0.0;  ///< wall time of the solver's process (in its sandbox, if any)
  double runSeconds = 0.0;      ///< the same with the scene's JSON written and its CSV read
  double judgeSeconds = 0.0;    ///< wall time of grading it: the checks, the hint models, the readings, the scheme
};
/// Runs `column`'s command on `file` under `options` (its limits, sandbox and read-only folders) and grades it.
SolverSceneRun runAndGradeSolver(const SceneFile& file, const SolverColumn& column, const SolverOptions& options,
                                 const std::string& scenesDir);

/// Checks the options (InputError, exit 4, on a bad name, a duplicate, an empty command, a profile that is not one
/// verify grades as, a sandbox asked for and missing), then sets the registry's solver columns and the runner that
/// runs and grades them in every scene. `scenesDir` is the suite the hints name scenes of.
void configureSolverColumns(const SolverOptions& options, const std::string& scenesDir);

}  // namespace pba::crosscheck
