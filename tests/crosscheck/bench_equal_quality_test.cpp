// SPDX-License-Identifier: MIT
// `crosscheck bench` (docs/bench.md): both wall variants of the baseline in one table, the quality of every row, and
// the equal-quality row, core:grid at the fewest collision passes that is no deeper in overlap than the baseline.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "crosscheck/cli/bench.h"
#include "crosscheck/cli/bench_measure.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

// The CSV row whose first two fields are (engine, n), split; empty if none.
std::vector<std::string> row(const std::string& csv, const std::string& engine, int n) {
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    const auto f = fields(line);
    if (f.size() > 2 && f[0] == engine && f[1] == std::to_string(n)) return f;
  }
  return {};
}

TEST(BenchEqualQuality, TheRowIsNoDeeperThanTheStricterBulletAndItsPassesAreTheFewest) {
  const auto walls = pba::crosscheck::boxWallEngines();
  if (std::find(walls.begin(), walls.end(), "bullet") == walls.end()) GTEST_SKIP() << "Bullet not built";
  const fs::path d = pba::testing::freshDir("bench_equal");
  pba::crosscheck::BenchOptions o;
  o.sizes = {300, 600};
  o.othersMax = 300;  // Bullet at 300 only, core:grid at both
  o.steps = 10;
  o.engines = {"core:grid", "bullet", "bullet:boxwalls"};
  o.out = (d / "rep").string();
  ASSERT_EQ(pba::crosscheck::runBench(o), 0);
  const std::string md = pba::testing::slurp(d / "rep" / "bench.md"),
                    csv = pba::testing::slurp(d / "rep" / "bench.csv");
  const auto head = fields(csv.substr(0, csv.find('\n')));
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t passes = column("collision_passes"), active = column("active_deepest_overlap_m"),
                    settled = column("settled_deepest_overlap_m");
  ASSERT_LT(settled, head.size()) << csv;
  EXPECT_NE(md.find("| bullet | 300 | planes |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bullet:boxwalls | 300 | boxes |"), std::string::npos) << md;
  EXPECT_TRUE(row(csv, "bullet", 600).empty());  // above othersMax
  EXPECT_FALSE(row(csv, "core:grid", 600).empty());
  const auto eq = row(csv, "core:grid (equal quality)", 300), b = row(csv, "bullet", 300),
             bw = row(csv, "bullet:boxwalls", 300), plain = row(csv, "core:grid", 300);
  ASSERT_FALSE(eq.empty() || b.empty() || bw.empty() || plain.empty()) << csv;
  const int k = std::stoi(eq[passes]);
  EXPECT_GE(k, 1);
  for (std::size_t c : {active, settled}) {
    EXPECT_LE(std::stod(eq[c]), std::min(std::stod(b[c]), std::stod(bw[c]))) << csv;
    if (k == 1) {
      EXPECT_EQ(eq[c], plain[c]);  // one pass is the plain row's run again
    }
  }
  // The fewest: at every k' < k passes core is deeper than the stricter Bullet in some phase (a pile's overlap need
  // not fall steadily with k, so each is rerun, not only k - 1).
  const pba::crosscheck::PhaseScene scene = [](bool s) { return pba::crosscheck::benchScene(300, s); };
  for (int fewer = 1; fewer < k; ++fewer) {
    const auto f = pba::crosscheck::measureInChild("core:grid", scene, 300, o.steps, fewer, 0);
    const bool deeper = f.active.quality.deepestOverlap > std::min(std::stod(b[active]), std::stod(bw[active])) ||
                        f.settled.quality.deepestOverlap > std::min(std::stod(b[settled]), std::stod(bw[settled]));
    EXPECT_TRUE(deeper) << fewer << " passes already reach Bullet's overlap";
  }
  EXPECT_NE(md.find("Equal quality"), std::string::npos) << md;
  fs::remove_all(d);
}

}  // namespace
