// SPDX-License-Identifier: MIT
// `crosscheck bench`: the cost of each engine on N spheres falling into a box (active) and on a settled pile, or
// on N 2D boxes falling into a container and stacked in it.
#pragma once
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba::crosscheck {

/// The engines bench times when --engines is not given: core with each broad phase, and the registry's
/// kBenchDefault profiles.
std::vector<std::string> defaultBenchEngines();

struct BenchOptions {
  std::vector<int> sizes = {1000, 10000, 100000, 1000000};
  /// core:grid, core:sap, core:brute (core-symplectic with that broad phase), and profiles bench may compare
  std::vector<std::string> engines = defaultBenchEngines();
  int steps = 20;          ///< measured steps per phase
  int bruteMax = 10000;    ///< brute force is O(N²): not run above this N
  int othersMax = 100000;  ///< every engine but core:grid: not run above this N (Bullet at 10⁶: ~100 GB)
  int maxPasses = 64;      ///< the equal-quality search tries core:grid with 1 to this many collision passes
  /// The equal-quality search runs at N up to this; -1: the scenario's (spheres 100000, boxes 1000, the sizes of
  /// the targets: the boxes' search costs up to 64 runs of 200 steps).
  int equalMax = -1;
  std::string out = "reports";
  std::string scenario = "spheres";  ///< "spheres" (3D, vs Bullet), "boxes" (2D rigid boxes, vs Box2D) or "grading"
  std::vector<std::string> solvers = {};  ///< grading: NAME=COMMAND (none: the example solvers)
  std::vector<std::string> scenes = {};   ///< grading: these scenes (none: the whole suite)
  std::string scenesDir = {};             ///< grading: the suite
};

/// The 2D benchmark scene: N boxes 0.2 × 0.2 m (m = 0.1 kg) in a container (a floor and two walls), either
/// falling from a loose lattice with random tilts and speeds (active) or standing in touching columns
/// (settled), ε = 0.3, μ = 0, dt = 1/240 s.
Scene benchBoxScene(int n, bool settled);

/// The benchmark scene: N spheres (r = 0.05 m) in a box of planes, either falling from a loose lattice
/// (active) or resting as a touching simple-cubic pile (settled), ε = 0.3, μ = 0, dt = 1/240 s.
Scene benchScene(int n, bool settled);

/// Bad input (InputError, exit 4: nothing is run or written) unless every option is one bench can run: the engines
/// known, sizes and steps in their ranges, a known scenario, and an --out a report may be written in (as for run).
void checkBenchOptions(const BenchOptions& options);

/// Checks the options (checkBenchOptions), runs every (engine, N) in its own child process (for its peak memory),
/// measures each pile's quality at the end of each phase, searches the collision passes at which core:grid is as
/// deep in overlap as the baseline (Bullet, Box2D: the equal-quality row), prints the tables, adds `bench.md` and
/// `bench.csv` (`bench_boxes.*` for boxes) to the report folder `out`. Returns the exit code; a write that fails
/// throws std::runtime_error (exit 3) and leaves the folder as it was.
int runBench(const BenchOptions& options);

}  // namespace pba::crosscheck
