// SPDX-License-Identifier: MIT
// The benchmark: timings in one run, memory from each child's peak resident set (getrusage).
#include "crosscheck/cli/bench.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include "crosscheck/cli/bench_grading.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {
namespace {
constexpr double kRadius = 0.05;
// Core with each broad phase: what bench always can run.
const std::vector<std::string> kCoreBenchNames = {"core:grid", "core:sap", "core:brute"};

// What bench can run: core with each broad phase, then the profiles the registry lets bench compare core with.
std::vector<std::string> benchNames(ProfileUse use) {
  std::vector<std::string> names = kCoreBenchNames;
  for (const std::string& p : profilesFor(use)) names.push_back(p);
  return names;
}
const std::vector<std::string> kBenchEngines = benchNames(kBenchCompared);
const std::vector<std::string> kScenarios = {"spheres", "boxes", "grading"};
// Bounds of the command line: far above the runs of docs/bench.md (100000 bodies, 200 steps), below a run of days or of
// more memory than a machine has (about 1 kB per body).
constexpr long kMaxBodies = 1000000, kMaxSteps = 100000;

struct Figures {
  double activeNs = NAN, settledNs = NAN, bytesPerBody = NAN;  // ns per body per step; peak RSS per body
};

// The engine of a bench name: "core:grid" → core-symplectic with a grid broad phase; others by profile.
std::unique_ptr<Engine> benchEngine(const std::string& name, Scene& scene) {
  if (name.rfind("core:", 0) == 0) {
    const std::string kind = name.substr(5);
    scene.core.broadPhase = kind == "grid"  ? BroadPhaseKind::Grid
                            : kind == "sap" ? BroadPhaseKind::SweepAndPrune
                                            : BroadPhaseKind::BruteForce;
    return makeEngine(coreProfileName({Integrator::SymplecticEuler}));
  }
  return makeEngine(name);
}

double nsPerBodyStep(const std::string& name, Scene scene, int steps) {
  if (scene.hasRigid2D() && name.rfind("core:", 0) != 0) {
    std::string why;
    std::unique_ptr<Engine> probe = makeEngine(name);
    if (!probe || !probe->supports(scene, &why)) return NAN;
  }
  std::unique_ptr<Engine> engine = benchEngine(name, scene);
  if (!engine) return NAN;
  engine->load(scene);
  engine->step();  // warm-up: first contacts, buffers
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) engine->step();
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  return ns / (static_cast<double>(steps) * static_cast<double>(scene.bodies.size()));
}

long peakKb(const rusage& u) { return u.ru_maxrss; }  // Linux: kilobytes

// Runs `work` in a child; returns its two numbers and its peak resident set in kB.
bool inChild(const std::function<void(double*)>& work, double out[2], long* kb) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    double r[2] = {NAN, NAN};
    work(r);
    const ssize_t w = write(fd[1], r, sizeof r);
    _exit(w == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  close(fd[1]);
  const ssize_t got = read(fd[0], out, 2 * sizeof(double));
  close(fd[0]);
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  *kb = peakKb(u);
  return got == static_cast<ssize_t>(2 * sizeof(double)) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}  // namespace

std::vector<std::string> defaultBenchEngines() { return benchNames(kBenchDefault); }

Scene benchScene(int n, bool settled) {
  Scene s;
  s.name = settled ? "bench_settled" : "bench_active";
  s.timeStep = 1.0 / 240.0;
  s.stepCount = 1;
  s.defaultMaterial.restitution = 0.3;
  const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(n / 10.0))));  // about 10 layers
  const double spacing = settled ? 2.0 * kRadius : 2.2 * kRadius, half = side * spacing / 2.0;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto jitter = [&] { return unit(rng); };  // m/s
  s.planes = {{"floor", Vec3::Zero(), Vec3::UnitY()},
              {"x0", Vec3(-half, 0, 0), Vec3::UnitX()},
              {"x1", Vec3(half, 0, 0), -Vec3::UnitX()},
              {"z0", Vec3(0, 0, -half), Vec3::UnitZ()},
              {"z1", Vec3(0, 0, half), -Vec3::UnitZ()}};
  for (int k = 0; k < n; ++k) {
    const int i = k % side, j = (k / side) % side, layer = k / (side * side);
    Body b;
    b.name = "s" + std::to_string(k);
    b.radius = kRadius;
    b.mass = 0.1;
    b.position = Vec3(-half + (i + 0.5) * spacing, kRadius + layer * spacing, -half + (j + 0.5) * spacing);
    if (!settled) b.velocity = Vec3(jitter(), jitter(), jitter());  // agitated: contacts from the first steps
    s.bodies.push_back(b);
  }
  return s;
}

Scene benchBoxScene(int n, bool settled) {
  constexpr double kSide = 0.2;
  Scene s;
  s.name = settled ? "bench_boxes_settled" : "bench_boxes_active";
  s.dimension = 2;
  s.timeStep = 1.0 / 240.0;
  s.stepCount = 1;
  s.defaultMaterial.restitution = 0.3;
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const double spacing = settled ? kSide : 1.5 * kSide, half = columns * spacing / 2.0;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  s.planes = {{"floor", Vec3::Zero(), Vec3::UnitY()},
              {"x0", Vec3(-half, 0, 0), Vec3::UnitX()},
              {"x1", Vec3(half, 0, 0), -Vec3::UnitX()}};
  for (int k = 0; k < n; ++k) {
    const int i = k % columns, layer = k / columns;
    Body b;
    b.name = "b" + std::to_string(k);
    b.shape = Shape::Box;
    b.size = Vec2(kSide, kSide);
    b.mass = 0.1;
    b.position = Vec3(-half + (i + 0.5) * spacing, 0.5 * kSide + layer * spacing + (settled ? 0.0 : kSide), 0.0);
    if (!settled) {  // agitated: tilted, moving and turning, so contacts come from the first steps
      b.angle = 0.3 * unit(rng);
      b.velocity = Vec3(unit(rng), unit(rng), 0.0);
      b.angularVelocity = unit(rng);
    }
    s.bodies.push_back(b);
  }
  return s;
}

namespace {
// Least-squares slope of log(total cost per step) against log N: 1 is linear, 2 is brute force.
double exponent(const std::vector<int>& sizes, const std::vector<double>& nsPerBody) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, k = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (std::isnan(nsPerBody[i])) continue;
    const double x = std::log(sizes[i]), y = std::log(nsPerBody[i] * sizes[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++k;
  }
  return k < 2 ? NAN : (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

std::string cell(double v, const char* fmt) {
  if (std::isnan(v)) return "-";
  char b[40];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}
}  // namespace

void checkBenchOptions(const BenchOptions& o) {
  std::vector<std::string> problems;
  auto join = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  const std::string at = "(command line):1:1: ";
  if (o.engines.empty()) problems.push_back(at + "--engines: no engine given; the engines are " + join(kBenchEngines));
  for (const std::string& e : o.engines) {
    if (std::find(kBenchEngines.begin(), kBenchEngines.end(), e) == kBenchEngines.end())
      problems.push_back(at + "--engines: unknown engine '" + e + "'; the engines are " + join(kBenchEngines));
  }
  if (o.sizes.empty()) problems.push_back(at + "--sizes: no size given; give numbers of bodies, e.g. 1000,10000");
  for (int n : o.sizes) {
    if (n < 1 || n > kMaxBodies)
      problems.push_back(at + "--sizes: must be a number of bodies from 1 to " + std::to_string(kMaxBodies) +
                         ", found " + std::to_string(n));
  }
  if (o.steps < 1 || o.steps > kMaxSteps)
    problems.push_back(at + "--steps: must be from 1 to " + std::to_string(kMaxSteps) + " measured steps, found " +
                       std::to_string(o.steps));
  if (std::find(kScenarios.begin(), kScenarios.end(), o.scenario) == kScenarios.end())
    problems.push_back(at + "--scenario: expected one of " + join(kScenarios) + ", found '" + o.scenario + "'");
  const std::string out = outputFolderProblem(o.out);
  if (!out.empty()) problems.push_back(out);
  if (!problems.empty()) throw InputError(problems);
}

namespace {
using FiguresByRun = std::map<std::pair<std::string, int>, Figures>;  // by (engine, N)

// Each engine at each size, measured in a child process of its own; the memory is net of building the scenes.
FiguresByRun measureAll(const BenchOptions& o) {
  FiguresByRun fig;
  for (int n : o.sizes) {
    double none[2];
    long baseKb = 0;
    const bool boxes = o.scenario == "boxes";
    auto scene = [&](bool settled) { return boxes ? benchBoxScene(n, settled) : benchScene(n, settled); };
    inChild(
        [&](double*) {
          const Scene a = scene(false), b = scene(true);
          (void)a, (void)b;
        },
        none, &baseKb);
    for (const std::string& e : o.engines) {
      if (e == "core:brute" && n > o.bruteMax) continue;
      double r[2];
      long kb = 0;
      const bool ok = inChild(
          [&](double* out) {
            out[0] = nsPerBodyStep(e, scene(false), o.steps);
            out[1] = nsPerBodyStep(e, scene(true), o.steps);
          },
          r, &kb);
      Figures& f = fig[{e, n}];
      if (ok) f = {r[0], r[1], static_cast<double>(kb - baseKb) * 1024.0 / n};
      std::fprintf(stderr, "bench: %-10s N=%-7d active %10.1f  settled %10.1f ns/body/step  %8.0f B/body\n", e.c_str(),
                   n, f.activeNs, f.settledNs, f.bytesPerBody);
    }
  }
  return fig;
}

// The figures as bench.md's tables (`md`) and bench.csv (`csv`), with the ratios to the scenario's baseline.
void writeTables(const BenchOptions& o, FiguresByRun& fig, std::string& md, std::string& csv) {
  // The ratios are against the engine the issue names for the scenario: Bullet for spheres, Box2D for boxes.
  const std::string baseline = profilesFor(o.scenario == "boxes" ? kBenchBoxesBase : kBenchSpheresBase).front();
  const std::string Baseline = o.scenario == "boxes" ? "Box2D" : "Bullet";
  md = "| engine | N | active ns/body/step | settled ns/body/step | active: " + Baseline +
       " / engine | settled: " + Baseline + " / engine | peak memory B/body |\n|---|---|---|---|---|---|---|\n";
  csv = "engine,n,active_ns_per_body_step,settled_ns_per_body_step," + baseline + "_ratio_active," + baseline +
        "_ratio_settled,peak_bytes_per_body\n";
  for (const std::string& e : o.engines) {
    for (int n : o.sizes) {
      if (!fig.count({e, n})) continue;
      const Figures& f = fig[{e, n}];
      const bool base = fig.count({baseline, n}) > 0;
      const double ratioActive = base ? fig[{baseline, n}].activeNs / f.activeNs : NAN;
      const double ratio = base ? fig[{baseline, n}].settledNs / f.settledNs : NAN;
      md += "| " + e + " | " + std::to_string(n) + " | " + cell(f.activeNs, "%.0f") + " | " +
            cell(f.settledNs, "%.0f") + " | " + cell(ratioActive, "%.1f") + " | " + cell(ratio, "%.1f") + " | " +
            cell(f.bytesPerBody, "%.0f") + " |\n";
      csv += e + "," + std::to_string(n) + "," + cell(f.activeNs, "%.1f") + "," + cell(f.settledNs, "%.1f") + "," +
             cell(ratioActive, "%.2f") + "," + cell(ratio, "%.2f") + "," + cell(f.bytesPerBody, "%.0f") + "\n";
    }
  }
  md += "\n| engine | fitted exponent of the cost per step against N (active) | (settled) |\n|---|---|---|\n";
  for (const std::string& e : o.engines) {
    std::vector<int> ns;
    std::vector<double> active, settled;
    for (int n : o.sizes)
      if (fig.count({e, n}))
        ns.push_back(n), active.push_back(fig[{e, n}].activeNs), settled.push_back(fig[{e, n}].settledNs);
    md += "| " + e + " | " + cell(exponent(ns, active), "%.2f") + " | " + cell(exponent(ns, settled), "%.2f") + " |\n";
  }
}
}  // namespace

int runBench(const BenchOptions& o) {
  checkBenchOptions(o);
  if (o.scenario == "grading") return runGradingBench(o.solvers, o.scenes, o.out, o.scenesDir);
  removeLeftovers(o.out);
  FiguresByRun fig = measureAll(o);
  std::string md, csv;
  writeTables(o, fig, md, csv);
  std::printf("%s", md.c_str());
  const std::string stem = o.scenario == "boxes" ? "bench_boxes" : "bench";
  StagedReport staged(o.out);
  staged.write(stem + ".md", md);
  staged.write(stem + ".csv", csv);
  staged.add();
  return 0;
}

}  // namespace pba::crosscheck
