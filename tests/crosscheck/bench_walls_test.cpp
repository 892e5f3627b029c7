// SPDX-License-Identifier: MIT
// bench's wall variants (crosscheck/cli/bench_measure.h): "bullet:boxwalls", "ode:boxwalls" and "box2d:boxwalls"
// build the scene's planes as static boxes whose inner faces are the planes, so a body meets them where it would
// meet the planes; and the plain names keep the suite's engines.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "crosscheck/cli/bench.h"
#include "crosscheck/cli/bench_measure.h"

namespace {
using namespace pba;
using pba::crosscheck::benchEngine;

// One body thrown at a wall and the floor: where it is after a second, with the engine `name`.
BodyState afterOneSecond(const std::string& name, Scene scene) {
  std::unique_ptr<Engine> engine = benchEngine(name, scene, 1);
  EXPECT_TRUE(engine) << name;
  if (!engine) return {};
  engine->load(scene);
  for (int i = 0; i < 240; ++i) engine->step();
  return engine->state().front();
}

constexpr double kHalf = 0.3;  // m: the walls at x, z = ±0.3

Scene oneSphere() {
  Scene s = pba::crosscheck::benchScene(1, false);  // one sphere in a box of five planes
  for (Plane& p : s.planes)
    if (p.name != "floor") p.point = -kHalf * p.normal;
  s.bodies.front().position = Vec3(0.1, 0.3, 0.0);
  s.bodies.front().velocity = Vec3(0.7, -1.0, -0.4);  // into the wall x1 and the floor within the second
  return s;
}

TEST(BenchWalls, ASphereMeetsBoxWallsWhereItMeetsPlanes) {
  for (const std::string& e : pba::crosscheck::boxWallEngines()) {
    if (e == "box2d") continue;  // 2D only
    const BodyState planes = afterOneSecond(e, oneSphere()), boxes = afterOneSecond(e + ":boxwalls", oneSphere());
    // Bullet's sphere–box pair may take a wall's bounce one step apart from its sphere–plane pair: 0.4 m/s · dt
    // = 1.7 mm along that wall, the same motion otherwise.
    EXPECT_LT((planes.position - boxes.position).norm(), 2e-3)
        << e << " " << planes.position.transpose() << " / " << boxes.position.transpose() << " v "
        << planes.velocity.transpose() << " / " << boxes.velocity.transpose();
    EXPECT_LT((planes.velocity - boxes.velocity).norm(), 1e-2) << e;
    EXPECT_LT(std::abs(boxes.position.x()), kHalf) << e;
    EXPECT_LT(boxes.velocity.x(), 0.0) << e;  // back from the wall x1
    EXPECT_GT(boxes.position.y(), 0.0) << e;
  }
}

TEST(BenchWalls, ABoxMeetsBoxWallsWhereItMeetsEdges) {
  const auto walls = pba::crosscheck::boxWallEngines();
  if (std::find(walls.begin(), walls.end(), "box2d") == walls.end()) GTEST_SKIP() << "Box2D not built";
  Scene s = pba::crosscheck::benchBoxScene(1, false);
  s.bodies.front().velocity = Vec3(2.0, 1.0, 0.0);  // into the right wall, then the floor
  const BodyState edges = afterOneSecond("box2d", s), boxes = afterOneSecond("box2d:boxwalls", s);
  EXPECT_LT((edges.position - boxes.position).norm(), 5e-3);
  EXPECT_LT(std::abs(edges.angle - boxes.angle), 5e-2);
}

TEST(BenchWalls, SettingsSayTheWallsAreBoxes) {
  for (const std::string& e : pba::crosscheck::boxWallEngines()) {
    Scene s = e == "box2d" ? pba::crosscheck::benchBoxScene(4, true) : pba::crosscheck::benchScene(8, true);
    const auto boxes = benchEngine(e + ":boxwalls", s, 1), planes = benchEngine(e, s, 1);
    ASSERT_TRUE(boxes && planes) << e;
    EXPECT_EQ(boxes->name(), e + ":boxwalls");
    EXPECT_NE(boxes->settings().find("walls as users build them"), std::string::npos) << e;
    EXPECT_EQ(planes->settings().find("walls as users build them"), std::string::npos) << e;
  }
}

TEST(BenchWalls, TheWallVariantsAreBenchEngines) {
  pba::crosscheck::BenchOptions o;
  o.engines = {"core:grid"};
  for (const std::string& e : pba::crosscheck::boxWallEngines()) o.engines.push_back(e + ":boxwalls");
  EXPECT_NO_THROW(pba::crosscheck::checkBenchOptions(o));
  o.engines = {"core:grid:boxwalls"};
  EXPECT_THROW(pba::crosscheck::checkBenchOptions(o), std::exception);
}

}  // namespace
