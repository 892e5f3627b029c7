// SPDX-License-Identifier: MIT
// The grading benchmark (bench_grading.h).
#include "crosscheck/cli/bench_grading.h"

#include <cstdio>
#include <map>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/cli/solver_columns.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/workers/shard.h"
#include "crosscheck/workers/solver_process.h"

namespace pba::crosscheck {
namespace {

struct Timing {
  double solverSeconds = 0.0;   // the solver's process, from start to exit (in its sandbox)
  double readingSeconds = 0.0;  // the scene's JSON written, the solver's CSV read
  double judgeSeconds = 0.0;    // the checks, the hint models under each reading, the scheme line
  int passed = 0, failed = 0, errors = 0;
};

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 10.0 ? "%.3f" : "%.1f", s);
  return b;
}

Timing timeOne(const SceneFile& file, const SolverColumn& column, const SolverOptions& options,
               const std::string& scenesDir) {
  const SolverSceneRun r = runAndGradeSolver(file, column, options, scenesDir);
  Timing t{r.processSeconds, r.runSeconds - r.processSeconds, r.judgeSeconds};
  for (const Row& w : r.rows) {
    t.passed += w.verdict == Verdict::Pass, t.failed += w.verdict == Verdict::Fail;
    t.errors += w.verdict == Verdict::Error || w.verdict == Verdict::Diverged;
  }
  return t;
}

// bench_grading.md's tables: per scene the seconds of each solver's process, of the reading of its output and of its
// judging, then each solver's totals; and bench_grading.csv, one line per (scene, solver).
void writeTables(const std::vector<SceneFile>& files, const std::vector<SolverColumn>& columns,
                 std::map<std::pair<std::string, std::string>, Timing>& timing, std::string& md, std::string& csv) {
  md = "| scene | body states |";
  std::string rule = "|---|---|";
  for (const SolverColumn& c : columns)
    md += " " + c.name + ": solver s | reading s | judging s |", rule += "---|---|---|";
  md += "\n" + rule + "\n";
  csv = "scene,body_states,solver,solver_seconds,reading_seconds,judge_seconds,passed,failed,errors\n";
  std::map<std::string, Timing> total;
  for (const SceneFile& f : files) {
    const std::string states = std::to_string(sceneCost(f.scene));
    md += "| " + f.scene.name + " | " + states + " |";
    for (const SolverColumn& c : columns) {
      const Timing& t = timing[{f.scene.name, c.name}];
      const std::string figures[] = {seconds(t.solverSeconds), seconds(t.readingSeconds), seconds(t.judgeSeconds)};
      md += " " + figures[0] + " | " + figures[1] + " | " + figures[2] + " |";
      csv += f.scene.name + "," + states + "," + c.name + "," + figures[0] + "," + figures[1] + "," + figures[2] + "," +
             std::to_string(t.passed) + "," + std::to_string(t.failed) + "," + std::to_string(t.errors) + "\n";
      Timing& sum = total[c.name];
      sum.solverSeconds += t.solverSeconds, sum.readingSeconds += t.readingSeconds, sum.judgeSeconds += t.judgeSeconds;
      sum.passed += t.passed, sum.failed += t.failed, sum.errors += t.errors;
    }
    md += "\n";
  }
  md +=
      "\n| solver | scenes | solver s | reading s | judging s | total s | mean s per scene | rows passed | failed | "
      "errors |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SolverColumn& c : columns) {
    const Timing& t = total[c.name];
    const double all = t.solverSeconds + t.readingSeconds + t.judgeSeconds;
    md += "| " + c.name + " | " + std::to_string(files.size()) + " | " + seconds(t.solverSeconds) + " | " +
          seconds(t.readingSeconds) + " | " + seconds(t.judgeSeconds) + " | " + seconds(all) + " | " +
          seconds(all / files.size()) + " | " + std::to_string(t.passed) + " | " + std::to_string(t.failed) + " | " +
          std::to_string(t.errors) + " |\n";
  }
}
}  // namespace

std::vector<std::string> exampleSolvers() {
  return {std::string("cpp=") + PBA_CPP_SOLVER_EXE, std::string("py=") + PBA_EXAMPLES_DIR + "/python_solver/solve"};
}

int runGradingBench(const std::vector<std::string>& solvers, const std::vector<std::string>& scenes,
                    const std::string& out, const std::string& scenesDir) {
  SolverOptions options;
  options.solvers = solvers.empty() ? exampleSolvers() : solvers;
  options.sandbox = sandboxAvailable();  // as grade runs a submission
  options.limits.wallSeconds = 600.0;
  for (const std::string& spec : options.solvers)  // each command's own files, read-only in the sandbox (as grade)
    for (const std::string& folder : foldersNamedBy(spec.substr(spec.find('=') + 1)))
      options.readOnly.push_back(folder);
  configureSolverColumns(options, scenesDir);  // checks every NAME=COMMAND (bad input, exit 4)
  if (const std::string problem = outputFolderProblem(out); !problem.empty()) throw InputError({problem});
  const std::vector<SceneFile> files = loadSuite(scenes, scenesDir);
  std::fprintf(stderr, "bench: grading %zu solver(s) on %zu scene(s), one at a time, %s\n", solverColumns().size(),
               files.size(), options.sandbox ? "each run in the bubblewrap sandbox" : "NOT sandboxed (no bubblewrap)");
  std::map<std::pair<std::string, std::string>, Timing> timing;
  for (const SceneFile& f : files)
    for (const SolverColumn& c : solverColumns()) {
      const Timing t = timing[{f.scene.name, c.name}] = timeOne(f, c, options, scenesDir);
      std::fprintf(stderr, "bench: %-24s %-6s solver %8.3f s  reading %8.3f s  judging %8.3f s  %d passed %d failed\n",
                   f.scene.name.c_str(), c.name.c_str(), t.solverSeconds, t.readingSeconds, t.judgeSeconds, t.passed,
                   t.failed);
    }
  std::string md, csv;
  writeTables(files, solverColumns(), timing, md, csv);
  std::printf("%s", md.c_str());
  StagedReport staged(out);
  staged.write("bench_grading.md", md);
  staged.write("bench_grading.csv", csv);
  staged.add();
  return 0;
}

}  // namespace pba::crosscheck
