// SPDX-License-Identifier: MIT
// The grid's kept pairs (core/broadphase/uniform_grid.h, a Verlet list used for bench's speed) change no result: core
// with the grid steps bit for bit as with brute force, over steps and passes where the kept pairs are filtered and
// where bodies move far enough to need a fresh search; and the grid returns the brute-force pairs call after call.
#include <gtest/gtest.h>

#include <random>

#include "core/broadphase/broadphase.h"
#include "crosscheck/cli/bench.h"
#include "crosscheck/cli/bench_measure.h"

namespace {
using namespace pba;

std::vector<BodyState> run(const std::string& engine, Scene scene, int passes, int steps) {
  auto e = pba::crosscheck::benchEngine(engine, scene, passes);
  e->load(scene);
  for (int i = 0; i < steps; ++i) e->step();
  return e->state();
}

TEST(BenchGridReuse, CoreWithTheGridStepsBitForBitAsWithBruteForce) {
  for (const bool settled : {false, true})
    for (const int passes : {1, 4}) {
      const Scene s = pba::crosscheck::benchScene(500, settled);
      const auto grid = run("core:grid", s, passes, 60), brute = run("core:brute", s, passes, 60);
      ASSERT_EQ(grid.size(), brute.size());
      for (std::size_t i = 0; i < grid.size(); ++i) {
        ASSERT_EQ(grid[i].position, brute[i].position)
            << "body " << i << " settled " << settled << " passes " << passes;
        ASSERT_EQ(grid[i].velocity, brute[i].velocity) << "body " << i;
      }
    }
}

TEST(BenchGridReuse, TheGridReturnsTheBruteForcePairsAsBodiesMoveAndRadiiChange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 600;
  std::vector<double> x(n), y(n), z(n), r(n, 0.05);
  for (std::size_t k = 0; k < n; ++k) x[k] = unit(rng), y[k] = unit(rng), z[k] = unit(rng);
  auto grid = makeBroadPhase(BroadPhaseKind::Grid), brute = makeBroadPhase(BroadPhaseKind::BruteForce);
  std::vector<BodyPair> a, b;
  for (int call = 0; call < 200; ++call) {
    const double step = call % 50 == 49 ? 0.05 : 0.002;  // small moves (kept pairs) and, now and then, a big one
    for (std::size_t k = 0; k < n; ++k) x[k] += step * unit(rng), y[k] += step * unit(rng), z[k] += step * unit(rng);
    if (call == 120) r[7] = 0.3;                     // a radius changes: a fresh search
    const double margin = call >= 150 ? 0.01 : 0.0;  // the margin changes: a fresh search
    grid->findPairs(x.data(), y.data(), z.data(), r.data(), n, margin, a);
    brute->findPairs(x.data(), y.data(), z.data(), r.data(), n, margin, b);
    ASSERT_EQ(a, b) << "call " << call;
  }
}

}  // namespace
