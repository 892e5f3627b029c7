// SPDX-License-Identifier: MIT
// `crosscheck bench --scenario grading` (docs/bench.md, "Grading"): what grading a solver costs, per solver and
// scene over the suite: the solver's own run (in the sandbox grade uses, where bubblewrap can make one) and the
// judging of its output (the checks, every hint model under every reading, the scheme line), timed apart.
#pragma once
#include <string>
#include <vector>

namespace pba::crosscheck {

/// The solvers the grading benchmark times when none is given: the example solvers a student starts from
/// (crosscheck/cli/examples), as NAME=COMMAND.
std::vector<std::string> exampleSolvers();

/// Times each solver (NAME=COMMAND) on each scene (none: the whole suite), one at a time, prints the table and adds
/// bench_grading.md and bench_grading.csv to the report folder `out`. Returns the exit code (0; bad input throws
/// InputError before anything runs).
int runGradingBench(const std::vector<std::string>& solvers, const std::vector<std::string>& scenes,
                    const std::string& out, const std::string& scenesDir);

}  // namespace pba::crosscheck
