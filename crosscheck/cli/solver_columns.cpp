// SPDX-License-Identifier: MIT
// A program as a report column (see solver_columns.h).
#include "crosscheck/cli/solver_columns.h"

#include <chrono>
#include <filesystem>
#include <set>
#include <sstream>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/cli/verify_checks.h"
#include "crosscheck/cli/verify_json.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/scene_json.h"
#include "crosscheck/scene/trajectory_csv.h"

namespace pba::crosscheck {
namespace {

[[noreturn]] void bad(const std::string& option, const std::string& message) {
  throw InputError({"(command line):1:1: " + option + ": " + message});
}

// NAME=CMD, checked: a name a file may carry (trajectories/<scene>/<name>.csv) and no profile's or model's.
SolverColumn parseSolver(const std::string& spec, const std::string& as, const std::set<std::string>& taken) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos) bad("--solver", "expected NAME=COMMAND, found '" + spec + "'");
  const std::string name = spec.substr(0, eq), command = spec.substr(eq + 1);
  if (const std::string problem = solverNameProblem(name); !problem.empty()) bad("--solver", problem);
  if (taken.count(name)) bad("--solver", "the name '" + name + "' is given twice");
  if (command.find_first_not_of(" \t") == std::string::npos) bad("--solver", "the command of '" + name + "' is empty");
  return {name, command, as};
}

// The solver's run of the scene as a trajectory: its CSV, or why there is none (n/a: unsupported; else an error).
Trajectory solverRun(const SceneFile& file, const SolverColumn& s, const SolverOptions& o,
                     std::vector<ShortColumn>& shortColumns, double& processSeconds) {
  std::ostringstream json;
  writeSceneJson(file.scene, json);
  SolverCommand command{s.command, o.sandbox, o.readOnly, ""};
  if (!o.sandbox) command.workingDir = std::filesystem::current_path().string();  // your own program, from here
  const SolverOutcome out = runSolver(command, "scene.json", json.str(), o.limits);
  processSeconds = out.seconds;
  Trajectory t;
  if (out.status == SolverStatus::Ok) {
    try {
      t = parseTrajectoryCsv(out.out, s.name + "'s output on " + file.scene.name, file.scene, s.as, &shortColumns);
      stopAtDivergence(file.scene, t);
    } catch (const InputError& e) {
      t.status = RunStatus::Error, t.message = "its output is not a trajectory: " + e.messages().front();
    }
  } else {
    t.status = out.status == SolverStatus::Unsupported ? RunStatus::NotApplicable : RunStatus::Error;
    t.message = out.reason();
  }
  t.profile = s.name, t.dt = file.scene.timeStep, t.bodyCount = file.scene.bodies.size();
  t.settings = "command: " + s.command + "; judged as " + s.as + (o.sandbox ? "; in a sandbox" : "");
  return t;
}

// verify's hint lines as one line of a row's note.
std::string oneLine(const std::string& hint) {
  std::string s;
  std::istringstream lines(hint);
  for (std::string line; std::getline(lines, line);) {
    line.erase(0, line.find_first_not_of(' '));
    if (!line.empty()) s += (s.empty() ? "" : "; ") + line;
  }
  return s;
}

// Rows of a run verify cannot grade (it did not run, or its digits cannot decide a check): one per check of `as`.
std::vector<Row> ungradedRows(const SceneFile& file, const SolverColumn& s, const Trajectory& t) {
  RunCache runs(file.scene);
  runs.inject(s.as, t);
  std::vector<Row> rows;
  for (std::size_t i = 0; i < file.checks.size(); ++i)
    for (Row r : evaluateCheck(file, i, runs, {s.as})) rows.push_back(r);
  return rows;
}

// The row of a check that no run read from a file or a solver's output can pass (a dt sweep, ...): n/a, with why.
Row notGradedRow(const SceneFile& file, const GradedCheck& g, const std::string& as) {
  Row r = emptyRow(file, g.index, as);
  r.verdict = Verdict::NotApplicable;
  r.note = "not graded from a solver's output: " + g.cannot;
  return r;
}

// verify's scheme line as a row (kSchemeCheck): the run's distance to the claimed scheme within half the distance
// between the two schemes, failed when it is the other one, informational when it is neither (the checks judge it).
Row schemeRow(const SceneFile& file, const VerifyReport& v) {
  using Kind = SchemeVerdict::Kind;
  Row r;
  r.scene = file.scene.name, r.check = "integration scheme vs " + v.options.as, r.quantity = "rms_distance";
  r.measured = r.deviation = v.scheme.toClaimed, r.reference = 0.0, r.tolerance = v.scheme.half, r.unit = "m";
  r.verdict = v.scheme.kind == Kind::Claimed ? Verdict::Pass
              : v.scheme.kind == Kind::Other ? Verdict::Fail
                                             : Verdict::Info;
  r.note = oneLine(v.schemeLine), r.checkIndex = kSchemeCheck;
  return r;
}

// The rows of one solver's run, graded as verify grades a file, each failed row with verify's hint.
std::vector<Row> solverRows(const SceneFile& file, const SolverColumn& s, Trajectory t,
                            const std::vector<ShortColumn>& shortColumns, const std::string& scenesDir) {
  if (!t.ok()) return ungradedRows(file, s, t);
  const VerifyOptions vo{file.scene.name, s.name + "'s output", s.as, scenesDir};
  try {
    const VerifyReport v = gradeRun(file, t, vo, shortColumns);
    std::vector<Row> rows;
    for (std::size_t k = 0; k < v.graded.size(); ++k) {
      if (!v.graded[k].cannot.empty()) {  // a check no file can pass: an n/a row that says why
        if (v.graded[k].judges) rows.push_back(notGradedRow(file, v.graded[k], s.as));
        continue;
      }
      for (Row r : v.graded[k].rows) {
        if (isFailure(r.verdict) && !v.checks[k].hint.empty())
          r.note += (r.note.empty() ? "" : "; ") + oneLine(v.checks[k].hint);
        rows.push_back(r);
      }
    }
    if (v.scheme.kind != SchemeVerdict::Kind::NotJudged) rows.push_back(schemeRow(file, v));
    return rows;
  } catch (const InputError& e) {  // its digits cannot decide a judged check
    t.status = RunStatus::Error, t.message = e.messages().front();
    return ungradedRows(file, s, t);
  }
}
}  // namespace

std::string solverNameProblem(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '.' ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") != std::string::npos)
    return "the name '" + name +
           "' must be 1 to 64 letters, digits, '.', '_' or '-', not starting with '.' (it names files)";
  if (findProfile(name)) return "the name '" + name + "' is a profile's; choose another";
  return "";
}

SolverSceneRun runAndGradeSolver(const SceneFile& file, const SolverColumn& s, const SolverOptions& o,
                                 const std::string& scenesDir) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  SolverSceneRun r;
  std::vector<ShortColumn> shortColumns;
  const Clock::time_point start = Clock::now();
  r.run = solverRun(file, s, o, shortColumns, r.processSeconds);
  const Clock::time_point ran = Clock::now();
  r.rows = solverRows(file, s, r.run, shortColumns, scenesDir);
  r.runSeconds = seconds(start, ran), r.judgeSeconds = seconds(ran, Clock::now());
  return r;
}

void configureSolverColumns(const SolverOptions& o, const std::string& scenesDir) {
  if (o.solvers.empty()) return;
  const ProfileInfo* as = findProfile(o.as);
  if (!as || !(as->uses & kVerifyAs)) bad("--as", "expected core or core-symplectic, found '" + o.as + "'");
  if (o.sandbox && !sandboxAvailable())
    bad("--sandbox", bubblewrapProgram() +
                         " is missing or cannot make a sandbox here (Debian's package "
                         "bubblewrap; scripts/setup installs it)");
  std::vector<SolverColumn> columns;
  std::set<std::string> taken;
  for (const std::string& spec : o.solvers) {
    columns.push_back(parseSolver(spec, o.as, taken));
    taken.insert(columns.back().name);
  }
  setSolverColumns(columns);
  setSolverColumnRunner([o, scenesDir](const SceneFile& file, std::vector<std::string>& profiles,
                                       std::vector<Trajectory>& runs, std::vector<Row>& rows) {
    for (const SolverColumn& s : solverColumns()) {
      SolverSceneRun graded = runAndGradeSolver(file, s, o, scenesDir);
      for (Row& r : graded.rows) rows.push_back((r.engine = s.name, r));
      profiles.push_back(s.name);
      runs.push_back(std::move(graded.run));
    }
  });
}

}  // namespace pba::crosscheck
