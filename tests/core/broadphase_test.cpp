// SPDX-License-Identifier: MIT
// Broad phase (F29): sweep and prune and the uniform grid return exactly the brute-force pair set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/broadphase/broadphase.h"

namespace pba {
namespace {

/// Centres (m) and radii (m) of a scene of spheres, in the layout findPairs reads.
struct Cloud {
  std::vector<double> x, y, z, r;
  std::size_t size() const { return x.size(); }
  void add(double px, double py, double pz, double pr) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    r.push_back(pr);
  }
};

std::vector<BodyPair> pairsOf(BroadPhase& phase, const Cloud& c, double margin) {
  std::vector<BodyPair> pairs = {{7, 3}};  // findPairs must clear what it is given
  phase.findPairs(c.x.data(), c.y.data(), c.z.data(), c.r.data(), c.size(), margin, pairs);
  return pairs;
}

std::vector<BodyPair> allKindsAgree(const Cloud& c, double margin) {
  const std::vector<BodyPair> reference = pairsOf(*makeBroadPhase(BroadPhaseKind::BruteForce), c, margin);
  EXPECT_EQ(pairsOf(*makeBroadPhase(BroadPhaseKind::SweepAndPrune), c, margin), reference);
  EXPECT_EQ(pairsOf(*makeBroadPhase(BroadPhaseKind::Grid), c, margin), reference);
  return reference;
}

// --- Scene generators; each body is placed by a fixed-seed mt19937. ---
using Rng = std::mt19937;
double uniform(Rng& g, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }

double radiusFrom(Rng& g, int law) {
  switch (law) {
    case 0: return 0.5;                                                  // equal spheres
    case 1: return uniform(g, 0.05, 1.0);                                // spread of sizes
    case 2: return std::exp(uniform(g, std::log(0.01), std::log(3.0)));  // heavy tail (log-uniform)
    case 3: return 0.0;                                                  // particles
    default: return std::ldexp(std::floor(uniform(g, 1.0, 33.0)), -5);   // dyadic: exact arithmetic
  }
}

// Uniform in a box of side `side` at `offset` (negative offsets give negative coordinates).
void addUniform(Rng& g, Cloud& c, std::size_t n, double side, double offset, int law) {
  for (std::size_t k = 0; k < n; ++k) {
    c.add(offset + uniform(g, 0.0, side), offset + uniform(g, 0.0, side), offset + uniform(g, 0.0, side),
          radiusFrom(g, law));
  }
}

// A cubic lattice of spacing 2r: every face neighbour touches exactly; `jitter` (m) blurs it.
void addLattice(Rng& g, Cloud& c, std::size_t n, double r, double jitter, double offset) {
  std::size_t side = static_cast<std::size_t>(std::round(std::cbrt(static_cast<double>(n))));
  while (side * side * side < n) ++side;  // cbrt(27) may round above 3
  for (std::size_t k = 0; k < n; ++k) {
    const double i = double(k % side), j = double(k / side % side), l = double(k / side / side);
    c.add(offset + 2.0 * r * i + uniform(g, -jitter, jitter), offset + 2.0 * r * j + uniform(g, -jitter, jitter),
          offset + 2.0 * r * l + uniform(g, -jitter, jitter), r);
  }
}

// Moves some bodies to touch another one: along an axis (exact when the data are dyadic), or along (1,2,2)/3
// or (1,1,1)/√3, where rounding lands the pair within an ulp or so on either side of the boundary.
void makeTouching(Rng& g, Cloud& c, std::size_t count) {
  if (c.size() < 2) return;
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t i = pick(g), j = pick(g);
    if (i == j) continue;
    const double s = c.r[i] + c.r[j], sign = (g() % 2) ? 1.0 : -1.0;
    double d[3] = {0.0, 0.0, 0.0};
    switch (g() % 3) {
      case 0: d[g() % 3] = sign * s; break;
      case 1:
        d[0] = sign * s / 3.0;
        d[1] = 2.0 * s / 3.0;
        d[2] = -2.0 * s / 3.0;
        break;
      default: d[0] = d[1] = d[2] = sign * s / std::sqrt(3.0); break;
    }
    c.x[j] = c.x[i] + d[0];
    c.y[j] = c.y[i] + d[1];
    c.z[j] = c.z[i] + d[2];
  }
}

Cloud randomScene(unsigned seed, std::size_t n) {
  Rng g(seed);
  Cloud c;
  const int law = static_cast<int>(g() % 5);
  const double offset = (seed % 3 == 0) ? -uniform(g, 0.0, 1000.0) : (seed % 7 == 0 ? 1e6 : 0.0);
  const double side = std::cbrt(static_cast<double>(n) + 1.0) * uniform(g, 0.5, 4.0);  // dense to sparse
  switch (seed % 8) {
    case 0: addLattice(g, c, n, 0.5, 0.0, offset); break;
    case 1: addLattice(g, c, n, 0.5, uniform(g, 0.0, 0.1), offset); break;
    case 2:  // all x equal
      addUniform(g, c, n, side, offset, law);
      std::fill(c.x.begin(), c.x.end(), offset);
      break;
    case 3:  // all at one point: every pair touches, so n stays small
      addUniform(g, c, std::min<std::size_t>(n, 60), 0.0, offset, law);
      break;
    case 4:  // one huge sphere among small ones, or a few big ones that also touch each other
      addUniform(g, c, n, side, offset, 1);
      if (n > 0 && seed % 16 == 4) c.r[g() % n] = side * uniform(g, 0.2, 2.0);
      for (std::size_t k = 0; k < n && seed % 16 == 12; ++k) c.r[k] *= (g() % 30 == 0) ? 12.0 : 1.0;
      break;
    case 5:  // integer points, many coincident or exactly touching
      for (std::size_t k = 0; k < n; ++k) {
        c.add(offset + double(g() % 4), offset + double(g() % 4), offset + double(g() % 3), 0.5 * double(g() % 3));
      }
      break;
    default: addUniform(g, c, n, side, offset, law); break;
  }
  makeTouching(g, c, n / 4);
  return c;
}

std::size_t sceneSize(unsigned seed) {
  Rng g(seed + 100000u);
  if (seed == 8 || seed == 100) return 2000 + g() % 500;  // a few thousand: a lattice, a huge sphere
  if (seed % 10 == 0) return g() % 6;                     // 0 .. 5
  return seed % 5 == 1 ? 80 + g() % 200 : 2 + g() % 80;   // up to a few hundred
}

// Oracle: definition. An empty scene has no pairs, whatever the kind.
TEST(BroadPhase, EmptySceneHasNoPairs) { EXPECT_TRUE(allKindsAgree(Cloud{}, 0.1).empty()); }

// Oracle: definition. One body cannot form a pair.
TEST(BroadPhase, SingleBodyHasNoPairs) {
  Cloud c;
  c.add(1.0, 2.0, 3.0, 5.0);
  EXPECT_TRUE(allKindsAgree(c, 0.5).empty());
}

// Oracle: hand distance. Reach 0.5 + 0.25 + margin 0.25 = 1 m: 1.5 m apart is separated, so is 1 m + 1 ulp.
TEST(BroadPhase, SeparatedPairIsNotReported) {
  Cloud c;
  c.add(0.0, 0.0, 0.0, 0.5);
  c.add(1.5, 0.0, 0.0, 0.25);
  EXPECT_TRUE(allKindsAgree(c, 0.25).empty());
  c.x[1] = std::nextafter(1.0, 2.0);
  EXPECT_TRUE(allKindsAgree(c, 0.25).empty());
}

// Oracle: hand distance, exact in binary. Touching counts: d = r_i + r_j (+ margin), on an axis and on (1,2,2).
TEST(BroadPhase, TouchingPairIsReported) {
  const std::vector<BodyPair> one = {{0, 1}};
  Cloud c;
  c.add(0.75, 0.0, 0.0, 0.25);  // body 0 right of body 1: pairs are still (i < j)
  c.add(0.0, 0.0, 0.0, 0.5);
  EXPECT_EQ(allKindsAgree(c, 0.0), one);
  c.x[0] = 1.25;
  EXPECT_EQ(allKindsAgree(c, 0.5), one);  // 1.25 = 0.5 + 0.25 + 0.5
  c.x[0] = -0.25;                         // |(1, 2, 2)| · 0.25 = 0.75
  c.y[0] = -0.5;
  c.z[0] = 0.5;
  EXPECT_EQ(allKindsAgree(c, 0.0), one);
}

// Oracle: hand count. A 3×3×3 lattice of spacing 1 and r = 0.5 has 54 face contacts; margin 0.5 adds the
// 72 face diagonals (√2 ≤ 1.5) but not the body diagonals (√3 > 1.5).
TEST(BroadPhase, LatticeContactsMatchHandCount) {
  Rng g(1);
  Cloud c;
  addLattice(g, c, 27, 0.5, 0.0, -1.0);
  EXPECT_EQ(allKindsAgree(c, 0.0).size(), 54u);
  EXPECT_EQ(allKindsAgree(c, 0.5).size(), 126u);
}

// Oracle: hand count, exact in binary. 64 rows of 40 spheres, each touching the next at exactly
// s = r_i + r_j + margin = 1 m, rows 1.5 m apart and shifted by 1/64 m from each other, so touching pairs sit at
// every offset to the grid's cells: cells even 0.1 % narrower than s would drop some.
TEST(BroadPhase, TouchingChainsAtEveryOffset) {
  const int rows = 64, length = 40;
  for (const double margin : {0.0, 0.25}) {
    Cloud c;
    for (int j = 0; j < rows; ++j) {
      for (int k = 0; k < length; ++k) c.add(j / 64.0 + k, 1.5 * (j % 8), 1.5 * (j / 8), 0.5 - 0.5 * margin);
    }
    std::vector<BodyPair> expected;
    for (int j = 0; j < rows; ++j) {
      for (int k = 0; k + 1 < length; ++k) expected.emplace_back(j * length + k, j * length + k + 1);
    }
    EXPECT_EQ(pairsOf(*makeBroadPhase(BroadPhaseKind::SweepAndPrune), c, margin), expected);
    EXPECT_EQ(pairsOf(*makeBroadPhase(BroadPhaseKind::Grid), c, margin), expected);
  }
}

// Oracle: brute force on 1200 mt19937 scenes (fixed seeds); one instance of each kind is reused throughout.
TEST(BroadPhase, RandomScenesMatchBruteForce) {
  auto brute = makeBroadPhase(BroadPhaseKind::BruteForce);
  auto sap = makeBroadPhase(BroadPhaseKind::SweepAndPrune);
  auto grid = makeBroadPhase(BroadPhaseKind::Grid);
  const double margins[4] = {0.0, 0.0, 0.01, 0.3};
  std::size_t nonEmpty = 0;
  for (unsigned seed = 1; seed <= 1200; ++seed) {
    const Cloud c = randomScene(seed, sceneSize(seed));
    const double margin = margins[seed % 4];
    const std::vector<BodyPair> reference = pairsOf(*brute, c, margin);
    ASSERT_EQ(pairsOf(*sap, c, margin), reference) << "seed " << seed << " n " << c.size();
    ASSERT_EQ(pairsOf(*grid, c, margin), reference) << "seed " << seed << " n " << c.size();
    ASSERT_TRUE(std::is_sorted(reference.begin(), reference.end()));
    ASSERT_TRUE(std::adjacent_find(reference.begin(), reference.end()) == reference.end());
    for (const BodyPair& p : reference) ASSERT_LT(p.first, p.second);
    nonEmpty += reference.empty() ? 0 : 1;
  }
  EXPECT_GT(nonEmpty, 900u);  // the scenes do exercise contacts
}

// Oracle: brute force while bodies drift: SAP's kept order and the grid's buffers must not go stale.
TEST(BroadPhase, MovingBodiesMatchBruteForce) {
  Rng g(42);
  Cloud c;
  addUniform(g, c, 400, 8.0, -4.0, 1);
  auto sap = makeBroadPhase(BroadPhaseKind::SweepAndPrune);
  auto grid = makeBroadPhase(BroadPhaseKind::Grid);
  for (int step = 0; step < 30; ++step) {
    const std::vector<BodyPair> reference = pairsOf(*makeBroadPhase(BroadPhaseKind::BruteForce), c, 0.05);
    ASSERT_EQ(pairsOf(*sap, c, 0.05), reference) << "step " << step;
    ASSERT_EQ(pairsOf(*grid, c, 0.05), reference) << "step " << step;
    const double reach = step % 10 == 9 ? 8.0 : 0.05;  // now and then a shuffle that defeats insertion sort
    for (std::size_t k = 0; k < c.size(); ++k) c.x[k] += uniform(g, -reach, reach);
  }
}

// Oracle: brute force, whose exact test simply fails on NaN; infinite radii reach every finite body.
TEST(BroadPhase, NonFiniteBodiesMatchBruteForce) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Rng g(7);
  Cloud c;
  addUniform(g, c, 60, 3.0, -1.5, 1);
  c.x[3] = nan;
  c.y[5] = nan;
  c.r[8] = nan;
  c.x[11] = inf;
  c.z[13] = -inf;
  c.r[17] = inf;
  c.x[19] = 1e308;  // with x[23] the extent overflows
  c.x[23] = -1e308;
  allKindsAgree(c, 0.1);
  for (std::size_t k = 0; k < c.size(); ++k) c.x[k] = nan;
  EXPECT_TRUE(allKindsAgree(c, 0.1).empty());
}

// Oracle: the grid's own report. Identical calls, or a smaller scene after a larger one, allocate nothing.
TEST(BroadPhase, GridReusesBuffers) {
  Rng g(3);
  Cloud big, small;
  addLattice(g, big, 1000, 0.5, 0.05, 0.0);
  addLattice(g, small, 300, 0.5, 0.05, 0.0);
  auto grid = makeBroadPhase(BroadPhaseKind::Grid);
  std::vector<BodyPair> pairs;
  grid->findPairs(big.x.data(), big.y.data(), big.z.data(), big.r.data(), big.size(), 0.0, pairs);
  const std::size_t bytes = grid->memoryBytes();
  EXPECT_GT(bytes, 1000u * (4 * sizeof(double) + sizeof(std::int32_t)));
  for (int call = 0; call < 3; ++call) {
    grid->findPairs(big.x.data(), big.y.data(), big.z.data(), big.r.data(), big.size(), 0.0, pairs);
    EXPECT_EQ(grid->memoryBytes(), bytes);
  }
  grid->findPairs(small.x.data(), small.y.data(), small.z.data(), small.r.data(), small.size(), 0.0, pairs);
  EXPECT_EQ(grid->memoryBytes(), bytes);
}

}  // namespace
}  // namespace pba
