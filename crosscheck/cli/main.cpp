// SPDX-License-Identifier: MIT
// The `crosscheck` command line (docs/cli.md): list, run, merge, grade, scene, bench, verify. Exit codes 0 1 2 3 4.
// `run -j N` runs each scene in a worker process of its own, N at a time (parallel.h); --in-process runs them here.
// `run` exits with the first that applies: 4 bad input (nothing run or written); 2 interrupted (SIGINT, SIGTERM or
// SIGHUP; the report is not written); 3 internal error (an engine crashed: the rows of its run are verdict error;
// or a scene's worker failed otherwise: its rows are check "internal"; the report is written either way; or an
// exception, and no report); 1 a check failed; 0, or --skip-code's N when no row was judged (every row n/a or info).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "crosscheck/cli/bench.h"
#include "crosscheck/cli/grade.h"
#include "crosscheck/cli/grade_merge.h"
#include "crosscheck/cli/merge.h"
#include "crosscheck/cli/run_end.h"
#include "crosscheck/cli/solver_columns.h"
#include "crosscheck/cli/verify.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/scene_json.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/workers/parallel.h"

using namespace pba::crosscheck;

namespace {
volatile std::sig_atomic_t gInterrupted = 0;
void onStopSignal(int) { gInterrupted = 1; }

// `list --profiles`: the report's profiles, one name a line, for scripts (tests/suite_tests.cmake makes the ctest
// cases suite.<scene>.<profile> from it); no scene is read.
int listProfiles() {
  for (const std::string& p : profileNames()) std::cout << p << "\n";
  return 0;
}

// `list --cases`: "<scene> <profile>" for every pair where one of the scene's checks judges the profile (lists it
// in `profiles`, not only in `info`), in suite and report order: tests/suite_tests.cmake makes a ctest case of each,
// so no case exists that could only report Passed without judging anything.
int listCases(const std::string& scenesDir) {
  const std::vector<SceneFile> files = loadSuite({}, scenesDir);
  for (const SceneFile& f : files) {
    for (const std::string& p : profileNames()) {
      const bool judged = std::any_of(f.checks.begin(), f.checks.end(), [&](const CheckSpec& c) {
        return std::find(c.profiles.begin(), c.profiles.end(), p) != c.profiles.end();
      });
      if (judged) std::cout << f.scene.name << " " << p << "\n";
    }
  }
  return 0;
}

int listCommand(const std::string& scenesDir) {
  const std::vector<SceneFile> files = loadSuite({}, scenesDir);  // every problem of every file before any output
  std::cout << "scenes (" << scenesDir << "):\n";
  for (const SceneFile& f : files) {
    std::string engines;
    for (const std::string& p : profileNames()) {
      const std::unique_ptr<pba::Engine> e = makeEngine(p);
      if (e && e->supports(f.scene, nullptr)) engines += (engines.empty() ? "" : " ") + p;
    }
    std::cout << "  " << f.scene.name << "  " << f.scene.title << "\n      engines: " << engines << "\n";
  }
  std::cout << "profiles:\n";
  for (const std::string& p : profileNames()) {
    std::cout << "  " << p << (profileBuilt(p) ? "" : "  (not built)")
              << (profileInfo(p).informational() ? "  [informational]" : "") << "\n";
  }
  return 0;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int runCommand(const std::vector<std::string>& targets, const std::vector<std::string>& engines, const std::string& out,
               const std::string& scenesDir, RunOptions opt, int skipCode,
               const std::optional<std::string>& shardText) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<ShardSpec> shard = shardText ? std::optional<ShardSpec>(parseShard(*shardText)) : std::nullopt;
  checkOutputFolder(out);
  for (const std::string& e : engines) {
    const auto& names = profileNames();
    if (std::find(names.begin(), names.end(), e) == names.end())
      throw InputError({"(command line):1:1: --engine: unknown profile '" + e + "'; run `crosscheck list`"});
  }
  const std::vector<SceneFile> selection = loadSuite(targets, scenesDir);  // all input errors before any run
  const std::optional<ShardRun> shardRun =
      shard ? std::optional<ShardRun>(makeShardRun(*shard, selection, engines, skipCode)) : std::nullopt;
  const std::vector<SceneFile> files = shard ? shardScenes(selection, *shard) : selection;
  removeLeftovers(out);
  Progress progress(stderr, ::isatty(2) != 0);
  opt.interrupted = &gInterrupted;
  RunTimes times;
  opt.onFinished = [&](const CaseDone& d) {
    progress.update(d, files[d.index].scene.name);
    times.finished(d, files[d.index].scene.name);
  };
  opt.onInOrder = [](std::size_t, const SceneResult& r) { printFailures(r); };  // stdout the same for any -j
  RunOutcome outcome;
  times.loaded = secondsSince(started);
  const std::vector<SceneResult> results = runCases(files, engines, opt, &outcome);
  times.ran = secondsSince(started);
  times.addRuns(results);
  progress.finish();
  if (outcome.interrupted || gInterrupted) {
    std::cout << "crosscheck: interrupted; the previous report in " << out << " was left as it was\n";
    return 2;
  }
  writeReport(results, out,
              shardRun ? shardFiles(*shardRun, results, outcome.internalErrors) : std::vector<ExtraFile>{});
  times.print(std::cerr, files.size(), opt, secondsSince(started));
  return closeRun(results, outcome.internalErrors, skipCode);
}

/// The arguments of `run`: the scenes, the profiles, the report folder and how the cases run.
struct RunArgs {
  std::vector<std::string> targets, engines;
  std::string out = "reports";
  RunOptions options;
  int skipCode = 0;                  ///< the exit code of a run that judged no row (--skip-code; 0 by default)
  std::optional<std::string> shard;  ///< --shard K/N, as given
  SolverOptions solver;              ///< programs as columns (--solver, --as, --solver-seconds, --sandbox)
};

/// --skip-code's value: outside crosscheck's own codes 0 to 4 and below the shell's 126 to 255.
CLI::Validator skipCodeValidator() {
  return CLI::Validator(
      [](std::string& v) {
        const std::string allowed =
            "must be a number from 5 to 125 (0 to 4 are crosscheck's own exit codes, 126 and "
            "up the shell's), found ";
        const bool digits = !v.empty() && v.size() <= 3 && v.find_first_not_of("0123456789") == std::string::npos;
        return digits && std::stoi(v) >= 5 && std::stoi(v) <= 125 ? std::string() : allowed + v;
      },
      "5 to 125");
}

CLI::App* addRunCommand(CLI::App& app, RunArgs& a) {
  CLI::App* run = app.add_subcommand("run", "run scenes (all by default) and write the report");
  run->add_option("scenes", a.targets, "scene names or paths to .toml files");
  run->add_option("--engine", a.engines, "only these profiles (repeatable), plus the references their checks need");
  run->add_option("--out", a.out, "report folder")->capture_default_str();
  a.options.jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  run->add_option("-j,--jobs", a.options.jobs, "cases run at once, each in its own worker process")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.find_first_not_of("0123456789") == std::string::npos &&
                           v.find_first_not_of('0') != std::string::npos
                       ? std::string()
                       : "must be at least 1, found " + v;
          },
          "N >= 1"))
      ->capture_default_str();
  run->add_flag("--in-process", a.options.inProcess,
                "run the cases in this process, one after the other (for gdb; no crash isolation)");
  run->add_option("--skip-code", a.skipCode,
                  "exit with this code instead of 0 when no row was judged (every row n/a or info; for ctest)")
      ->check(skipCodeValidator());
  run->add_option("--shard", a.shard, "run only shard K of N of the scenes (K/N), for `crosscheck merge`");
  CLI::Option* solver =
      run->add_option("--solver", a.solver.solvers,
                      "NAME=COMMAND: your solver as a column of the report, run on each scene's JSON (repeatable; "
                      "docs/solver-protocol.md)");
  // What only a solver column uses, refused without one rather than silently ignored.
  run->add_option("--as", a.solver.as, "the profile whose checks judge the solvers: core or core-symplectic")
      ->capture_default_str()
      ->needs(solver);
  run->add_option("--solver-seconds", a.solver.limits.wallSeconds, "each solver run's time limit, s")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str()
      ->needs(solver);
  run->add_flag("--sandbox", a.solver.sandbox, "run the solvers in a bubblewrap sandbox (no network, no other file)")
      ->needs(solver);
  return run;
}

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* bench = app.add_subcommand(
      "bench", "cost per body per step of each engine on N spheres in a box, or N 2D boxes in a container");
  // Their values are checked by checkBenchOptions (plain messages, every problem at once), not by CLI11.
  bench->add_option("--sizes", o.sizes, "numbers of bodies, 1 to 1000000")->delimiter(',')->capture_default_str();
  bench->add_option("--engines", o.engines, "core:grid core:sap core:brute bullet ode box2d")->delimiter(',');
  bench->add_option("--steps", o.steps, "measured steps per phase, 1 to 100000")->capture_default_str();
  bench->add_option("--out", o.out, "folder for bench.md and bench.csv (bench_boxes.* for boxes)")
      ->capture_default_str();
  bench
      ->add_option("--scenario", o.scenario,
                   "spheres (3D, against Bullet), boxes (2D, against Box2D) or grading (the cost of grading solvers)")
      ->capture_default_str();
  bench->add_option("--solver", o.solvers,
                    "grading: NAME=COMMAND, a solver to time (repeatable; default: the examples)");
  bench->add_option("--scene", o.scenes, "grading: only these scenes (repeatable; default: the whole suite)");
  return bench;
}

CLI::App* addVerifyCommand(CLI::App& app, VerifyOptions& o) {
  CLI::App* verify =
      app.add_subcommand("verify", "grade a trajectory CSV written by your own solver against a scene's checks");
  verify->add_option("--scene", o.scene, "scene name or path to a .toml file")->required();
  verify->add_option("--trajectory", o.trajectory, "CSV with columns t,body,x,y (optional z,vx,vy,vz,angle,omega)")
      ->required();
  verify->add_option("--as", o.as, "the scheme your solver implements: core (F4, explicit) or core-symplectic")
      ->capture_default_str();
  verify->add_flag("--json", o.json, "print one JSON object (docs/verify.md) instead of the text");
  return verify;
}

/// The arguments of `scene`: one scene, and whether --json was given.
struct SceneArgs {
  std::string scene;
  bool json = false;
};

CLI::App* addSceneCommand(CLI::App& app, SceneArgs& a) {
  CLI::App* scene = app.add_subcommand(
      "scene", "print a scene with every default and material resolved, as JSON for your own solver");
  scene->add_option("scene", a.scene, "scene name or path to a .toml file")->required();
  scene->add_flag("--json", a.json, "print the scene as JSON (docs/solver-protocol.md); required");
  return scene;
}

// `scene S --json`. JSON is its only form: a human form would be a second format to keep in step, and the scene
// file is already the human one. Without --json it is bad input, reported with the scene's own problems if any.
int sceneCommand(const SceneArgs& a, const std::string& scenesDir) {
  std::vector<std::string> problems;
  if (!a.json)
    problems.push_back(
        "(command line):1:1: --json: is required: 'crosscheck scene' prints a scene only as JSON "
        "(docs/solver-protocol.md); run 'crosscheck scene " +
        a.scene + " --json'");
  std::vector<SceneFile> files;
  try {
    files = loadSuite({a.scene}, scenesDir);
  } catch (const InputError& e) {
    problems.insert(problems.end(), e.messages().begin(), e.messages().end());
  }
  if (!problems.empty()) throw InputError(problems);
  requireSceneJsonSize(files.front());
  errno = 0;
  writeSceneJson(files.front().scene, std::cout);
  if (!std::cout.flush())  // a full disk, a closed stdout: exit 3 with the system's reason, as for the report
    throw std::runtime_error(std::string("writing the scene to stdout: ") +
                             (errno != 0 ? std::strerror(errno) : "the write failed"));
  return 0;
}

/// "list, run, … and verify": the commands registered with `app`, in their order (the list has one place: main).
std::string commandNames(CLI::App& app) {
  const std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
  std::string names;
  for (std::size_t i = 0; i < commands.size(); ++i)
    names += (i == 0 ? "" : i + 1 == commands.size() ? " and " : ", ") + commands[i]->get_name();
  return names;
}

CLI::App* addGradeCommand(CLI::App& app, GradeArgs& a) {
  CLI::App* grade = app.add_subcommand("grade", "grade many solvers at once: a report each and one gradebook");
  grade
      ->add_option("submissions", a.submissions,
                   "folders with an executable `solve`, or NAME=COMMAND (docs/solver-protocol.md)")
      ->required();
  grade->add_option("--scene", a.scenes, "only these scenes (repeatable; default: the whole suite)");
  grade->add_option("--out", a.out, "the grade folder: a report folder per submission and the gradebook")
      ->capture_default_str();
  grade->add_option("--as", a.as, "the profile whose checks judge them: core or core-symplectic")
      ->capture_default_str();
  grade->add_option("--solver-seconds", a.seconds, "each solver run's time limit, s")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  grade->add_option("-j,--jobs", a.jobs, "scenes run at once")->check(CLI::Range(1, 1024))->capture_default_str();
  grade->add_flag("--no-sandbox", a.noSandbox, "run the submissions without bubblewrap (only code you trust)");
  grade->add_option("--shard", a.shard, "grade only shard K of N of the submissions (K/N), for `crosscheck merge`");
  return grade;
}

CLI::App* addMergeCommand(CLI::App& app, MergeArgs& a) {
  CLI::App* merge = app.add_subcommand(
      "merge",
      "combine the report folders of `run --shard K/N` into one report, or the grade folders of `grade --shard`");
  merge->add_option("shards", a.shards, "the shards' report folders, every shard once")->required();
  merge->add_option("--out", a.out, "report folder (of grade shards: the grade folder, default grades)")
      ->capture_default_str();
  return merge;
}

/// A command line CLI11 refused, as a bad input (exit 4): an unknown command by name, else CLI11's message.
int badCommandLine(CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> rest = app.remaining();
  if (app.get_subcommands().empty() && !rest.empty() && rest.front().rfind("-", 0) != 0)
    std::cerr << "(command line):1:1: unknown command '" << rest.front() << "'; the commands are " << commandNames(app)
              << "\n";
  else std::cerr << "(command line):1:1: " << e.what() << "\n";
  std::cerr << "crosscheck: bad input, nothing was run or written\n";
  return 4;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"crosscheck: runs the course's scenes in core, the analytic oracle, Bullet and ODE, and compares them"};
  app.require_subcommand(1);
  std::string scenesDir = PBA_SCENES_DIR;
  app.add_option("--scenes", scenesDir, "folder of the suite's scene files")->capture_default_str();
  CLI::App* list = app.add_subcommand("list", "scenes and engine profiles");
  bool profilesOnly = false, casesOnly = false;
  CLI::Option* profilesFlag =
      list->add_flag("--profiles", profilesOnly, "only the report's profile names, one a line (built or not)");
  list->add_flag("--cases", casesOnly, "only the judged scene x profile pairs, \"<scene> <profile>\" a line")
      ->excludes(profilesFlag);
  RunArgs runArgs;
  addRunCommand(app, runArgs);
  BenchOptions benchOptions;
  CLI::App* bench = addBenchCommand(app, benchOptions);
  VerifyOptions verifyOptions;
  CLI::App* verify = addVerifyCommand(app, verifyOptions);
  MergeArgs mergeArgs;
  CLI::App* merge = addMergeCommand(app, mergeArgs);
  GradeArgs gradeArgs;
  CLI::App* grade = addGradeCommand(app, gradeArgs);
  SceneArgs sceneArgs;
  CLI::App* scene = addSceneCommand(app, sceneArgs);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return badCommandLine(app, e);
  }
  for (int sig : kStopSignals) std::signal(sig, onStopSignal);
  std::signal(SIGXFSZ, SIG_IGN);  // a file size limit (ulimit -f) is then EFBIG from write(), reported, not a kill
  try {
    if (*list) return profilesOnly ? listProfiles() : casesOnly ? listCases(scenesDir) : listCommand(scenesDir);
    if (*bench) return runBench((benchOptions.scenesDir = scenesDir, benchOptions));
    if (*scene) return sceneCommand(sceneArgs, scenesDir);
    if (*verify) {
      verifyOptions.scenesDir = scenesDir;
      return runVerify(verifyOptions, std::cout);
    }
    if (*merge && std::any_of(mergeArgs.shards.begin(), mergeArgs.shards.end(), isGradeShard))
      return mergeGradeShards(mergeArgs.shards, merge->count("--out") ? mergeArgs.out : GradeArgs{}.out);
    if (*merge) return runMerge(mergeArgs);
    if (*grade) return runGrade(gradeArgs, scenesDir, &gInterrupted);
    configureSolverColumns(runArgs.solver, scenesDir);
    return runCommand(runArgs.targets, runArgs.engines, runArgs.out, scenesDir, runArgs.options, runArgs.skipCode,
                      runArgs.shard);
  } catch (const InputError& e) {
    for (const std::string& m : e.messages()) std::cerr << m << "\n";
    std::cerr << "crosscheck: bad input, nothing was run or written\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "crosscheck: internal error: " << e.what() << "\n";
    return 3;
  }
}
