// SPDX-License-Identifier: MIT
// The benchmark: timings in one run, memory from each child's peak resident set (getrusage).
#include "crosscheck/cli/bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "crosscheck/cli/bench_grading.h"
#include "crosscheck/cli/bench_measure.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {
namespace {
constexpr double kRadius = 0.05;
// Core with each broad phase: what bench always can run.
const std::vector<std::string> kCoreBenchNames = {"core:grid", "core:sap", "core:brute"};

// What bench can run: core with each broad phase, then the profiles the registry lets bench compare core with.
// Each adapter that can build its walls as boxes comes twice: "bullet" (planes) and "bullet:boxwalls".
std::vector<std::string> benchNames(ProfileUse use) {
  std::vector<std::string> names = kCoreBenchNames;
  const std::vector<std::string> walls = boxWallEngines();
  for (const std::string& p : profilesFor(use)) {
    names.push_back(p);
    if (std::find(walls.begin(), walls.end(), p) != walls.end()) names.push_back(p + kBoxWallsSuffix);
  }
  return names;
}
const std::vector<std::string> kBenchEngines = benchNames(kBenchCompared);
const std::vector<std::string> kScenarios = {"spheres", "boxes", "grading"};
// Bounds of the command line: far above the runs of docs/bench.md (100000 bodies, 200 steps), below a run of days or of
// more memory than a machine has (about 1 kB per body).
constexpr long kMaxBodies = 1000000, kMaxSteps = 100000;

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
  s.bodies.reserve(static_cast<std::size_t>(n));  // exactly n: the memory figures are net of the scenes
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
  s.bodies.reserve(static_cast<std::size_t>(n));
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
  // The engines, then their wall variants apart: "core:grid, ..., box2d; with walls as boxes: bullet:boxwalls, ..."
  std::vector<std::string> plain, boxWalls;
  for (const std::string& e : kBenchEngines)
    (e.find(kBoxWallsSuffix) == std::string::npos ? plain : boxWalls).push_back(e);
  const std::string engines = join(plain) + (boxWalls.empty() ? "" : "; with walls as boxes: " + join(boxWalls));
  if (o.engines.empty()) problems.push_back(at + "--engines: no engine given; the engines are " + engines);
  for (const std::string& e : o.engines) {
    if (std::find(kBenchEngines.begin(), kBenchEngines.end(), e) == kBenchEngines.end())
      problems.push_back(at + "--engines: unknown engine '" + e + "'; the engines are " + engines);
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
using FiguresByRun = std::map<std::pair<std::string, int>, RunFigures>;  // by (engine, N)

// core:grid at the fewest collision passes (F16) whose deepest overlap, at the end of both phases, is no deeper than
// the stricter (shallower) baseline variant's in that phase: the equal-quality row.
struct EqualQuality {
  RunFigures figures;
  bool reached = false;                            ///< false: not within maxPasses (the figures are at maxPasses)
  std::string matchedActive, matchedSettled;       ///< the baseline variant whose overlap each phase matches
  double targetActive = NAN, targetSettled = NAN;  ///< m
};
using EqualByN = std::map<int, EqualQuality>;

struct Baseline {
  std::string name;   ///< the engine the ratios are against: bullet (spheres), box2d (boxes)
  std::string label;  ///< Bullet, Box2D
};
Baseline baselineOf(const BenchOptions& o) {
  const bool boxes = o.scenario == "boxes";
  return {profilesFor(boxes ? kBenchBoxesBase : kBenchSpheresBase).front(), boxes ? "Box2D" : "Bullet"};
}
// The baseline's variants in this run: its planes, then its boxes if asked.
std::vector<std::string> baselineVariants(const BenchOptions& o) {
  std::vector<std::string> out;
  const std::string base = baselineOf(o).name;
  for (const std::string& v : {base, base + kBoxWallsSuffix})
    if (std::find(o.engines.begin(), o.engines.end(), v) != o.engines.end()) out.push_back(v);
  return out;
}

bool runsAt(const BenchOptions& o, const std::string& e, int n) {
  if (e == "core:brute" && n > o.bruteMax) return false;
  return e == "core:grid" || n <= o.othersMax;
}

void logRun(const std::string& e, int n, const RunFigures& f) {
  std::fprintf(stderr,
               "bench: %-16s N=%-7d passes %2d  active %9.1f  settled %9.1f ns/body/step  %8.0f B/body  deepest "
               "overlap %.3g / %.3g m\n",
               e.c_str(), n, f.passes, f.active.nsPerBodyStep, f.settled.nsPerBodyStep, f.bytesPerBody,
               f.active.quality.deepestOverlap, f.settled.quality.deepestOverlap);
}

// The smallest k in 1..maxPasses that reaches the targets, every k tried in turn from 1, each in its own timed
// child. Not a bisection: a pile's deepest overlap does not fall steadily with k (10^3 boxes, active phase: 17.6 mm
// at 32 passes, 19.0 mm at 48), so a bisection can step over the fewest k.
EqualQuality searchPasses(const BenchOptions& o, const PhaseScene& scene, int n, long baseKb, EqualQuality eq) {
  for (int k = 1; k <= o.maxPasses; ++k) {
    eq.figures = measureInChild("core:grid", scene, n, o.steps, k, baseKb);
    logRun("core:grid (search)", n, eq.figures);
    eq.reached = eq.figures.measured && eq.figures.active.quality.deepestOverlap <= eq.targetActive &&
                 eq.figures.settled.quality.deepestOverlap <= eq.targetSettled;
    if (eq.reached) break;
  }
  return eq;
}

// The equal-quality row at size n, if core:grid and a baseline variant ran there.
void equalQualityAt(const BenchOptions& o, const PhaseScene& scene, int n, long baseKb, const FiguresByRun& fig,
                    EqualByN& equal) {
  if (std::find(o.engines.begin(), o.engines.end(), "core:grid") == o.engines.end()) return;
  const int equalMax = o.equalMax >= 0 ? o.equalMax : o.scenario == "boxes" ? 1000 : 100000;
  if (n > equalMax) return;
  EqualQuality eq;
  eq.targetActive = eq.targetSettled = INFINITY;
  for (const std::string& v : baselineVariants(o)) {
    const auto it = fig.find({v, n});
    if (it == fig.end() || !it->second.measured) continue;
    const RunFigures& f = it->second;
    if (f.active.quality.deepestOverlap < eq.targetActive)
      eq.targetActive = f.active.quality.deepestOverlap, eq.matchedActive = v;
    if (f.settled.quality.deepestOverlap < eq.targetSettled)
      eq.targetSettled = f.settled.quality.deepestOverlap, eq.matchedSettled = v;
  }
  if (eq.matchedActive.empty()) return;
  equal[n] = searchPasses(o, scene, n, baseKb, eq);
}

// Each engine at each size, measured in a child process of its own; the memory is net of building the scenes.
FiguresByRun measureAll(const BenchOptions& o, EqualByN& equal) {
  FiguresByRun fig;
  for (int n : o.sizes) {
    const bool boxes = o.scenario == "boxes";
    const PhaseScene scene = [&](bool settled) { return boxes ? benchBoxScene(n, settled) : benchScene(n, settled); };
    const long baseKb = sceneOnlyPeakKb(scene);
    for (const std::string& e : o.engines) {
      if (!runsAt(o, e, n)) continue;
      fig[{e, n}] = measureInChild(e, scene, n, o.steps, 1, baseKb);
      logRun(e, n, fig[{e, n}]);
    }
    equalQualityAt(o, scene, n, baseKb, fig, equal);
  }
  return fig;
}

// The typical size of a body, for overlaps in per cent: a sphere's radius, half a box's side.
double bodySize(const BenchOptions& o) { return o.scenario == "boxes" ? 0.1 : kRadius; }

std::string qualityCsv(const PhaseFigures& f) {
  return cell(f.quality.deepestOverlap, "%.4g") + "," + cell(f.quality.kineticEnergyPerBody, "%.4g") + "," +
         cell(f.quality.meanHeight, "%.4g") + "," + cell(f.quality.topHeight, "%.4g");
}

struct Tables {
  std::string md, csv;
};

// One row of the cost table and of the CSV: `label` is the engine column, `walls` and the ratios to each variant of
// the baseline (`ratioTo`) at that size.
void addCostRow(const BenchOptions& o, const FiguresByRun& fig, const std::string& label, const std::string& engine,
                int n, const RunFigures& f, const std::string& matched, Tables& t) {
  const std::string walls = engine.find(kBoxWallsSuffix) != std::string::npos ? "boxes" : "planes";
  std::string mdRatios, csvRatios;
  for (const std::string phase : {"active", "settled"})
    for (const std::string& v : baselineVariants(o)) {
      const auto it = fig.find({v, n});
      double ratio = NAN;
      if (it != fig.end()) {
        ratio = phase == "active" ? it->second.active.nsPerBodyStep / f.active.nsPerBodyStep
                                  : it->second.settled.nsPerBodyStep / f.settled.nsPerBodyStep;
      }
      mdRatios += " " + cell(ratio, "%.1f") + " |";
      csvRatios += "," + cell(ratio, "%.2f");
    }
  t.md += "| " + label + " | " + std::to_string(n) + " | " + walls + " | " + std::to_string(f.passes) + " | " +
          cell(f.active.nsPerBodyStep, "%.0f") + " | " + cell(f.settled.nsPerBodyStep, "%.0f") + " |" + mdRatios + " " +
          cell(f.bytesPerBody, "%.0f") + " |\n";
  t.csv += label + "," + std::to_string(n) + "," + walls + "," + std::to_string(f.passes) + "," +
           cell(f.active.nsPerBodyStep, "%.1f") + "," + cell(f.settled.nsPerBodyStep, "%.1f") + csvRatios + "," +
           cell(f.bytesPerBody, "%.0f") + "," + qualityCsv(f.active) + "," + qualityCsv(f.settled) + "," + matched +
           "\n";
}

void costTable(const BenchOptions& o, const FiguresByRun& fig, const EqualByN& equal, Tables& t) {
  const Baseline base = baselineOf(o);
  t.md = "| engine | N | walls | collision passes | active ns/body/step | settled ns/body/step |";
  std::string rule = "|---|---|---|---|---|---|";
  t.csv = "engine,n,walls,collision_passes,active_ns_per_body_step,settled_ns_per_body_step";
  for (const std::string phase : {"active", "settled"})
    for (const std::string& v : baselineVariants(o)) {
      t.md += " " + phase + ": " + v + " / engine |", rule += "---|";
      t.csv += "," + v + "_ratio_" + phase;
    }
  t.md += " peak memory B/body |\n" + rule + "---|\n";
  t.csv += ",peak_bytes_per_body";
  for (const std::string phase : {"active", "settled"})
    t.csv += "," + phase + "_deepest_overlap_m," + phase + "_kinetic_energy_j_per_body," + phase + "_mean_height_m," +
             phase + "_top_m";
  t.csv += ",equal_quality_to\n";
  for (const std::string& e : o.engines)
    for (int n : o.sizes)
      if (fig.count({e, n})) addCostRow(o, fig, e, e, n, fig.at({e, n}), "", t);
  for (const auto& [n, eq] : equal)
    addCostRow(o, fig, "core:grid (equal quality)", "core:grid", n, eq.figures,
               eq.reached ? eq.matchedActive + " (active) " + eq.matchedSettled + " (settled)" : "not reached", t);
  (void)base;
}

void qualityRow(const BenchOptions& o, const std::string& label, int n, const RunFigures& f, Tables& t) {
  for (const std::string phase : {"active", "settled"}) {
    const PileQuality& q = phase == "active" ? f.active.quality : f.settled.quality;
    t.md += "| " + label + " | " + std::to_string(n) + " | " + std::to_string(f.passes) + " | " + phase + " | " +
            cell(q.deepestOverlap, "%.3g") + " | " + cell(100.0 * q.deepestOverlap / bodySize(o), "%.2f") + " | " +
            cell(q.kineticEnergyPerBody, "%.3g") + " | " + cell(q.meanHeight, "%.4f") + " | " +
            cell(q.topHeight, "%.4f") + " |\n";
  }
}

void qualityTable(const BenchOptions& o, const FiguresByRun& fig, const EqualByN& equal, Tables& t) {
  const std::string size = o.scenario == "boxes" ? "% of half a side" : "% of r";
  t.md +=
      "\nQuality at the end of each phase (the same measure for every engine, docs/bench.md):\n\n| engine | N | "
      "collision passes | phase | deepest overlap m | " +
      size + " | kinetic energy J/body | mean height m | top m |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& e : o.engines)
    for (int n : o.sizes)
      if (fig.count({e, n})) qualityRow(o, e, n, fig.at({e, n}), t);
  for (const auto& [n, eq] : equal) qualityRow(o, "core:grid (equal quality)", n, eq.figures, t);
}

void equalTable(const BenchOptions& o, const EqualByN& equal, Tables& t) {
  if (equal.empty()) return;
  const Baseline base = baselineOf(o);
  t.md += "\nEqual quality: core:grid at the fewest collision passes k (1 to " + std::to_string(o.maxPasses) +
          ", each tried in turn) whose deepest overlap at the end of both phases is at most the shallower of " +
          base.label +
          "'s wall variants in that phase:\n\n| N | k | matches (active) | target active m | core active "
          "m | matches (settled) | target settled m | core settled m |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [n, eq] : equal)
    t.md += "| " + std::to_string(n) + " | " +
            (eq.reached ? std::to_string(eq.figures.passes) : "not reached at " + std::to_string(o.maxPasses)) + " | " +
            eq.matchedActive + " | " + cell(eq.targetActive, "%.3g") + " | " +
            cell(eq.figures.active.quality.deepestOverlap, "%.3g") + " | " + eq.matchedSettled + " | " +
            cell(eq.targetSettled, "%.3g") + " | " + cell(eq.figures.settled.quality.deepestOverlap, "%.3g") + " |\n";
}

void exponentTable(const BenchOptions& o, const FiguresByRun& fig, Tables& t) {
  t.md += "\n| engine | fitted exponent of the cost per step against N (active) | (settled) |\n|---|---|---|\n";
  for (const std::string& e : o.engines) {
    std::vector<int> ns;
    std::vector<double> active, settled;
    for (int n : o.sizes)
      if (fig.count({e, n}))
        ns.push_back(n), active.push_back(fig.at({e, n}).active.nsPerBodyStep),
            settled.push_back(fig.at({e, n}).settled.nsPerBodyStep);
    t.md +=
        "| " + e + " | " + cell(exponent(ns, active), "%.2f") + " | " + cell(exponent(ns, settled), "%.2f") + " |\n";
  }
}
}  // namespace

int runBench(const BenchOptions& o) {
  checkBenchOptions(o);
  if (o.scenario == "grading") return runGradingBench(o.solvers, o.scenes, o.out, o.scenesDir);
  removeLeftovers(o.out);
  EqualByN equal;
  const FiguresByRun fig = measureAll(o, equal);
  Tables t;
  costTable(o, fig, equal, t);
  qualityTable(o, fig, equal, t);
  equalTable(o, equal, t);
  exponentTable(o, fig, t);
  const std::string& md = t.md;
  const std::string& csv = t.csv;
  std::printf("%s", md.c_str());
  const std::string stem = o.scenario == "boxes" ? "bench_boxes" : "bench";
  StagedReport staged(o.out);
  staged.write(stem + ".md", md);
  staged.write(stem + ".csv", csv);
  staged.add();
  return 0;
}

}  // namespace pba::crosscheck
