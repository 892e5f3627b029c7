// SPDX-License-Identifier: MIT
// The benchmark's quality measures (crosscheck/cli/bench_quality.h, docs/bench.md): deepest overlap of spheres and
// boxes against a brute-force search, kinetic energy and heights on hand-made states.
#include "crosscheck/cli/bench_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "crosscheck/cli/bench.h"

namespace {
using namespace pba;
using pba::crosscheck::boxBoxDepth;
using pba::crosscheck::pileQuality;

Scene spheres(const std::vector<Vec3>& at, double r) {
  Scene s;
  s.planes = {{"floor", Vec3::Zero(), Vec3::UnitY()}};
  for (std::size_t i = 0; i < at.size(); ++i) {
    Body b;
    b.name = "s" + std::to_string(i);
    b.radius = r, b.mass = 2.0, b.position = at[i];
    s.bodies.push_back(b);
  }
  return s;
}

std::vector<BodyState> statesOf(const Scene& s) {
  std::vector<BodyState> out;
  for (const Body& b : s.bodies) out.push_back({b.position, b.velocity, b.angle, b.angularVelocity});
  return out;
}

TEST(BenchQuality, DeepestOverlapOfTwoSpheresAndOfASphereInTheFloor) {
  Scene s = spheres({Vec3(0, 1, 0), Vec3(0.19, 1, 0), Vec3(3, 0.07, 0)}, 0.1);
  s.bodies[0].velocity = Vec3(3, 0, 4);  // 5 m/s: m v²/2 = 25 J
  const auto q = pileQuality(s, statesOf(s));
  EXPECT_NEAR(q.deepestOverlap, 0.03, 1e-12);  // the floor (0.1 - 0.07) is deeper than the pair (0.01)
  EXPECT_NEAR(q.kineticEnergyPerBody, 25.0 / 3.0, 1e-12);
  EXPECT_NEAR(q.meanHeight, (1 + 1 + 0.07) / 3.0, 1e-12);
  EXPECT_NEAR(q.topHeight, 1.1, 1e-12);
  s.bodies[2].position.y() = 0.5;
  EXPECT_NEAR(pileQuality(s, statesOf(s)).deepestOverlap, 0.01, 1e-12);
  s.bodies[1].position.x() = 0.25;  // apart: no overlap is 0, not a negative depth
  EXPECT_EQ(pileQuality(s, statesOf(s)).deepestOverlap, 0.0);
}

TEST(BenchQuality, TheGridFindsWhatABruteForceSearchFinds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  std::vector<Vec3> x;
  for (int i = 0; i < 400; ++i) x.push_back(Vec3(at(rng), 1.5 + at(rng), at(rng)));
  const Scene s = spheres(x, 0.05);
  double brute = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) brute = std::max(brute, 0.1 - (x[i] - x[j]).norm());
  ASSERT_GT(brute, 0.0);  // 400 spheres in 8 m³ overlap somewhere
  EXPECT_DOUBLE_EQ(pileQuality(s, statesOf(s)).deepestOverlap, brute);
}

TEST(BenchQuality, BoxDepthIsTheLeastOverlapOfTheProjections) {
  const Vec2 half(0.1, 0.1);
  EXPECT_NEAR(boxBoxDepth(Vec2(0, 0), half, 0.0, Vec2(0.17, 0.05), half, 0.0), 0.03, 1e-12);
  EXPECT_EQ(boxBoxDepth(Vec2(0, 0), half, 0.0, Vec2(0.21, 0.0), half, 0.0), 0.0);
  // A box turned 45° whose corner reaches 0.02 m into the face of the other: its centre at 0.1 + 0.1√2 - 0.02.
  const double x = 0.1 + 0.1 * std::sqrt(2.0) - 0.02;
  EXPECT_NEAR(boxBoxDepth(Vec2(0, 0), half, 0.0, Vec2(x, 0.0), half, M_PI / 4), 0.02, 1e-12);
  // Both axes of the turned box separate it from a box beside its corner, though their bounding boxes overlap.
  EXPECT_EQ(boxBoxDepth(Vec2(0, 0), half, 0.0, Vec2(0.23, 0.23), half, M_PI / 4), 0.0);
}

TEST(BenchQuality, BoxesAgainstTheFloorAndEachOther) {
  Scene s = pba::crosscheck::benchBoxScene(4, true);  // two columns of two, touching: nothing overlaps
  auto state = statesOf(s);
  const auto touching = pileQuality(s, state);
  EXPECT_LT(touching.deepestOverlap, 1e-12);
  EXPECT_NEAR(touching.topHeight, 0.4, 1e-12);
  EXPECT_NEAR(touching.meanHeight, 0.2, 1e-12);
  state[0].position.y() -= 0.004;  // into the floor; also 0.004 m apart from the box above it
  state[2].angularVelocity = 6.0;  // I = m (l² + h²)/12 = 0.1 · 0.08/12: I ω²/2 = 0.012 J
  const auto q = pileQuality(s, state);
  EXPECT_NEAR(q.deepestOverlap, 0.004, 1e-12);
  EXPECT_NEAR(q.kineticEnergyPerBody, 0.012 / 4, 1e-12);
}

}  // namespace
