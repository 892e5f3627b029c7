// SPDX-License-Identifier: MIT
// Issue 12, items 6 and 7: expressions that are not finite numbers (a tolerance >= 0), or that name a quantity their
// check does not define, are refused at load; at run time such a value is an error row, never a pass. Values an
// engine cannot take are refused at load with the range, or by that engine's supports().
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/metrics/metrics.h"
#include "crosscheck/metrics/metrics_scene.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "loader_messages.h"

namespace pba::crosscheck {
namespace {
using pba::testing::errorsOf;
using pba::testing::hasMessage;
using pba::testing::hasMessageContaining;

// Lines 1-14 (the body: shape 11, radius or size or vertices 12, mass 13); a check appended starts on line 16, its
// `tolerance` on line 21.
std::string scene(const std::string& body = "shape = \"sphere\"\nradius = 0.5\nmass = 1.0\n",
                  const std::string& top = "gravity = [0.0, -9.81, 0.0]\n") {
  return "name = \"t\"\ntitle = \"T\"\nnote = \"N\"\ndimension = 2\n" + top + "dt = 0.01\nduration = 1.0\n\n" +
         "[[bodies]]\nname = \"b\"\n" + body + "position = [0.0, 2.0, 0.0]\n";
}

std::string check(const std::string& metric, const std::string& tolerance, const std::string& more = "") {
  return "\n[[checks]]\nmetric = \"" + metric + "\"\nbody = \"b\"\nprofiles = [\"core\"]\nreference = \"analytic\"\n" +
         "tolerance = " + tolerance + "\nwhy = \"w\"\n" + more;
}

std::string joined(const std::vector<std::string>& messages) {
  std::string out;
  for (const std::string& m : messages) out += m + "\n";
  return out;
}

// Oracle: the cases, each of which passed every check before (inf and nan are never exceeded in differ
// mode, inf never in agree mode); the value and its place (line 21, column 13: after `tolerance = `).
TEST(ExprChecks, NonFiniteOrNegativeConstantTolerancesAreRefusedAtLoad) {
  const std::string rule = "; a tolerance must be a finite number >= 0";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"\"1/0\"", "evaluates to inf (\"1/0\")"},
      {"\"1e309\"", "evaluates to inf (\"1e309\")"},
      {"\"2^2^2^2^2^2^2^2\"", "evaluates to inf (\"2^2^2^2^2^2^2^2\")"},
      {"\"0/0\"", "evaluates to nan (\"0/0\")"},
      {"\"-1\"", "evaluates to -1 (\"-1\")"},
      {"\"sqrt(-1)\"", "evaluates to nan (\"sqrt(-1)\")"}};
  for (const auto& [tolerance, what] : cases) {
    for (const char* mode : {"", "mode = \"differ\"\n"}) {
      const std::vector<std::string> e = errorsOf(scene() + check("apex_heights", tolerance, mode));
      EXPECT_TRUE(hasMessage(e, "t.toml:21:13: checks[0].tolerance: " + what + rule)) << tolerance << "\n" << joined(e);
    }
  }
  EXPECT_TRUE(hasMessage(errorsOf(scene() + check("apex_heights", "-1")),
                         "t.toml:21:13: checks[0].tolerance: must be >= 0, found -1"));
}

// Oracle: expected and offset must be finite as well (any sign).
TEST(ExprChecks, NonFiniteExpectedAndOffsetAreRefused) {
  const std::string expected = scene() +
                               "\n[[checks]]\nmetric = \"rest_height\"\nbody = \"b\"\nprofiles = [\"core\"]\n"
                               "expected = \"1/0\"\ntolerance = 0.1\nwhy = \"w\"\n";
  EXPECT_TRUE(hasMessage(errorsOf(expected),
                         "t.toml:20:12: checks[0].expected: evaluates to inf (\"1/0\"); an "
                         "expected value must be a finite number"));
  const std::vector<std::string> offset = errorsOf(scene() + check("trajectory", "0.1", "offset = \"0/0\"\n"));
  EXPECT_TRUE(hasMessage(offset,
                         "t.toml:23:10: checks[0].offset: evaluates to nan (\"0/0\"); an offset must be a "
                         "finite number"))
      << joined(offset);
  EXPECT_TRUE(errorsOf(scene() + check("trajectory", "0.1", "offset = \"-0.5 * g * dt * t\"\n")).empty());
  EXPECT_TRUE(errorsOf(expected.substr(0, expected.find("1/0")) + "-1\"\ntolerance = 0.1\nwhy = \"w\"\n").empty());
}

// Oracle: a sphere has no alpha (a box does); rest_height's items carry no v_impact (apex_heights' do); an
// expected value cannot use itself.
TEST(ExprChecks, QuantitiesMustBeDefinedByTheChecksMetricAndBody) {
  const std::vector<std::string> alpha = errorsOf(scene() + check("rest_height", "\"alpha * dt\""));
  EXPECT_TRUE(hasMessageContaining(alpha,
                                   "t.toml:21:13: checks[0].tolerance: \"alpha * dt\" uses alpha (box or "
                                   "polygon"))
      << joined(alpha);
  EXPECT_TRUE(hasMessageContaining(alpha,
                                   "which the tolerance of metric 'rest_height' on 'b' does not define; it "
                                   "defines dt, duration, e, expected, g, h0, k, m, pi, t, v_rest"));
  const std::string box = "shape = \"box\"\nsize = [1.0, 1.0]\nmass = 1.0\n";
  EXPECT_TRUE(errorsOf(scene(box) + check("rest_height", "\"abs(alpha) * dt + omega0\"")).empty());
  EXPECT_TRUE(hasMessageContaining(errorsOf(scene() + check("rest_height", "\"v_impact * dt\"")),
                                   "\"v_impact * dt\" uses v_impact"));
  EXPECT_TRUE(errorsOf(scene() + check("apex_heights", "\"v_impact * dt\"")).empty());
  EXPECT_TRUE(hasMessageContaining(errorsOf(scene() + check("trajectory", "0.1", "offset = \"v_impact * t\"\n")),
                                   "checks[0].offset: \"v_impact * t\" uses v_impact"));
  const std::string self = scene() +
                           "\n[[checks]]\nmetric = \"rest_height\"\nbody = \"b\"\nprofiles = [\"core\"]\n"
                           "expected = \"2 * expected\"\ntolerance = 0.1\nwhy = \"w\"\n";
  EXPECT_TRUE(hasMessageContaining(errorsOf(self), "checks[0].expected: \"2 * expected\" uses expected"));
}

// Oracle: an expression of the scene's quantities alone is known at load: dt / g is inf without gravity.
TEST(ExprChecks, ExpressionsOfSceneQuantitiesAreEvaluatedAtLoad) {
  const std::string noGravity = "gravity = [0.0, 0.0, 0.0]\n";
  EXPECT_TRUE(hasMessage(errorsOf(scene("shape = \"sphere\"\nradius = 0.5\nmass = 1.0\n", noGravity) +
                                  check("displacement", "\"dt / g\"")),
                         "t.toml:21:13: checks[0].tolerance: evaluates to inf (\"dt / g\" with dt = 0.01, g = 0); a "
                         "tolerance must be a finite number >= 0"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(scene() + check("apex_heights", "\"-dt\"")), "evaluates to -0.01"));
  EXPECT_TRUE(errorsOf(scene() + check("apex_heights", "\"dt / g\"")).empty());
}

// A particle falling 1 s with one trajectory check against analytic (as metrics_test's fallScene).
SceneFile fall(const std::string& tolerance, CheckMode mode, const std::string& metric = "trajectory") {
  SceneFile f;
  f.scene.name = "fall";
  f.scene.timeStep = 0.01;
  f.scene.stepCount = 100;
  Body b;
  b.name = "p";
  b.shape = Shape::Particle;
  b.position = Vec3(0, 10, 0);
  f.scene.bodies = {b};
  CheckSpec c;
  c.metric = metric;
  c.body = "p";
  c.profiles = {"core"};
  c.reference = "analytic";
  c.tolerance = tolerance;
  c.mode = mode;
  f.checks = {c};
  return f;
}

// Oracle: 1/(t - t) is inf and (t - t)/(t - t) nan at every item: never a pass, in either mode (before: inf
// passed in agree mode, nan in differ mode); the row says why.
TEST(ExprChecks, RunTimeNonFiniteToleranceIsAnErrorRow) {
  for (CheckMode mode : {CheckMode::Agree, CheckMode::Differ}) {
    for (const std::string tol : {"1 / (t - t)", "(t - t) / (t - t)", "-t - 1"}) {
      const SceneFile f = fall(tol, mode);
      RunCache runs(f.scene);
      const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core"});
      ASSERT_FALSE(rows.empty());
      for (const Row& r : rows) {
        EXPECT_EQ(r.verdict, Verdict::Error) << tol;
        EXPECT_NE(r.note.find("tolerance: evaluates to "), std::string::npos) << r.note;
      }
    }
  }
}

// Oracle: 1 / t is inf at the first sample (t = 0): known only at run time (t is each sample's), an error row.
TEST(ExprChecks, RunTimeNonFiniteOffsetIsAnErrorRow) {
  SceneFile f = fall("0.1", CheckMode::Differ);
  f.checks[0].offset = "1 / t";
  RunCache runs(f.scene);
  const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core"});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].verdict, Verdict::Error);
  EXPECT_NE(rows[0].note.find("offset: evaluates to inf (\"1 / t\" with t = 0)"), std::string::npos) << rows[0].note;
}

// Oracle: a particle in free fall never hits anything: impact 1 does not exist, nor its v_impact. Before, the
// tolerance threw and the whole scene ended as an internal error (exit 3).
TEST(ExprChecks, UndefinedItemQuantityIsAnErrorRowThatSaysWhy) {
  SceneFile f = fall("0.01 * v_impact", CheckMode::Agree, "impact_times");
  f.checks[0].count = 1;
  RunCache runs(f.scene);
  const std::vector<Row> rows = evaluateCheck(f, 0, runs, {"core"});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].verdict, Verdict::Error);
  EXPECT_NE(rows[0].note.find("uses v_impact"), std::string::npos) << rows[0].note;
  EXPECT_NE(rows[0].note.find("no impact happened"), std::string::npos) << rows[0].note;
}

// A bounce: 50 steps of a ball thrown up from the ground at 2 m/s and back, with a reversal at step 41.
Trajectory bounce() {
  Trajectory tr;
  tr.dt = 0.01;
  tr.bodyCount = 1;
  for (int i = 0; i <= 60; ++i) {
    const double t = (i % 41) * 0.01;
    BodyState s;
    s.position = Vec3(0.0, 2.0 * t - 4.905 * t * t, 0.0);
    s.velocity = Vec3(0.0, 2.0 - 9.81 * t, 0.0);
    tr.states.push_back(s);
  }
  return tr;
}

std::set<std::string> keys(const std::vector<Item>& items) {
  std::set<std::string> out;
  for (const Item& it : items)
    for (const auto& [k, v] : it.vars) out.insert(k);
  return out;
}

std::set<std::string> registered(const std::string& metric) {
  const std::vector<std::string>& q = metricItemQuantities(metric);
  return {q.begin(), q.end()};
}

// Oracle: the catalog's list of each metric's item quantities is what its items carry (the loader checks names
// against the list, the run evaluates with the items: they must agree).
TEST(ExprChecks, CatalogListsTheQuantitiesTheMetricsItemsCarry) {
  const Trajectory tr = bounce();
  Scene s;
  s.timeStep = tr.dt;
  s.stepCount = 60;
  s.bodies = {Body{}};
  const HeightFrame f{};
  EXPECT_EQ(keys(apexHeights(tr, f, 0)), registered("apex_heights"));
  EXPECT_EQ(keys(impactTimes(tr, f, 0)), registered("impact_times"));
  EXPECT_EQ(keys(restHeight(tr, f, 0)), registered("rest_height"));
  EXPECT_EQ(keys(maxDepth(tr, f, 0)), registered("max_depth"));
  EXPECT_EQ(keys(timeToRest(tr, 0, 100.0)), registered("time_to_rest"));
  EXPECT_EQ(keys(trajectoryDeviation(tr, tr, 0, Vec3(0, -1, 0), {})), registered("trajectory"));
  EXPECT_EQ(keys(angleDeviation(tr, tr, 0, {})), registered("angle"));
  EXPECT_EQ(keys(energyDrift(tr, s, 0)), registered("energy_drift"));
  EXPECT_EQ(keys(finalVelocity(tr, 0, false)), registered("final_velocity"));
  EXPECT_EQ(keys(displacement(tr, 0, false)), registered("displacement"));
  EXPECT_EQ(keys(reboundVelocity(tr, Vec3(0, -9.81, 0), 0, false)), registered("rebound_velocity"));
  EXPECT_EQ(keys(maxSpeed(tr)), registered("max_speed"));
  EXPECT_FALSE(apexHeights(tr, f, 0).empty());
  EXPECT_FALSE(reboundVelocity(tr, Vec3(0, -9.81, 0), 0, false).empty());
}

// Oracle: the values abort an engine (ODE, Box2D, core); textbook values (1e-3..1e3 kg, 1e-2..1e2 m) load.
TEST(ValueRanges, ExtremeMassesAndLengthsAreRefusedWithTheRange) {
  auto sphere = [](const std::string& radius, const std::string& mass) {
    return scene("shape = \"sphere\"\nradius = " + radius + "\nmass = " + mass + "\n");
  };
  EXPECT_TRUE(hasMessageContaining(errorsOf(sphere("0.5", "1e300")),
                                   "t.toml:13:8: bodies[0].mass: must be in [1e-9, 1e9] kg, found 1e+300: "));
  EXPECT_TRUE(hasMessageContaining(errorsOf(sphere("1e-300", "1.0")),
                                   "t.toml:12:10: bodies[0].radius: must be in [1e-4, 1e4] m, found 1e-300: "));
  EXPECT_TRUE(hasMessageContaining(errorsOf(scene("shape = \"box\"\nsize = [1e-300, 1e-300]\nmass = 1.0\n")),
                                   "bodies[0].size: must be in [1e-4, 1e4] m, found 1e-300"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(scene("shape = \"box\"\nsize = [1.0, 1e5]\nmass = 1.0\n")),
                                   "bodies[0].size: must be in [1e-4, 1e4] m, found 100000"));
  for (const char* mass : {"1e-3", "1e3", "1e-9", "1e9"}) EXPECT_TRUE(errorsOf(sphere("0.5", mass)).empty()) << mass;
  for (const char* radius : {"1e-2", "1e2"}) EXPECT_TRUE(errorsOf(sphere(radius, "1.0")).empty()) << radius;
  const std::string plank = "shape = \"box\"\nsize = [100.0, 0.01]\nmass = 1000.0\n";
  EXPECT_TRUE(errorsOf(scene(plank, "gravity = [0.0, 0.0, 0.0]\n")).empty());
}

// Oracle: the sliver of the issue (area 5e-201 m² over 1 m) and a 0.03 degree corner are refused; a 0.1 degree
// corner (measured: every engine runs it) and the suite's triangle load.
TEST(ValueRanges, SliversAndNeedlesAreRefused) {
  auto polygon = [](const std::string& vertices) {
    return errorsOf(scene("shape = \"polygon\"\nvertices = " + vertices + "\nmass = 1.0\n"));
  };
  EXPECT_TRUE(hasMessageContaining(polygon("[[0.0, 0.0], [1.0, 0.0], [0.5, 1e-200]]"),
                                   "t.toml:12:12: bodies[0].vertices: a sliver: its area 5e-201 m^2 is below 1e-4"));
  EXPECT_TRUE(hasMessageContaining(polygon("[[0.0, 0.0], [1.0, 0.0], [1.0, 1e-5], [0.0, 1e-5]]"), "a sliver"));
  EXPECT_TRUE(hasMessageContaining(polygon("[[0.0, 0.0], [1.0, 0.0], [0.5, 0.00026]]"), "a needle: its corner at"));
  EXPECT_TRUE(polygon("[[0.0, 0.0], [1.0, 0.0], [0.5, 0.000873]]").empty());
  EXPECT_TRUE(polygon("[[0.0, 0.0], [1.0, 0.0], [0.4, 0.8]]").empty());
}

Scene oneBody(const Body& b, double dt) {
  Scene s;
  s.dimension = 2;
  s.timeStep = dt;
  s.stepCount = 10;
  s.bodies = {b};
  return s;
}

// Oracle: Box2D asserts area > b2_epsilon (1.19e-7 m²) in float: a box of 1e-4 m (1e-8 m²) is its profile's n/a
// with the reason, as is a ball of 1e5 kg on a plane for ODE at dt = 1e-3 (world CFM 1e-10: m CFM/dt = 1e-2 > 1e-4;
// alone in flight it has no contact to give way, and runs).
TEST(ValueRanges, AnEngineThatCannotTakeAValueRefusesTheScene) {
  Body box;
  box.name = "b";
  box.shape = Shape::Box;
  box.size = Vec2(1e-4, 1e-4);
  std::string why;
  if (const auto e = makeEngine("box2d")) {
    EXPECT_FALSE(e->supports(oneBody(box, 1e-3), &why));
    EXPECT_NE(why.find("b2_epsilon"), std::string::npos) << why;
    box.size = Vec2(0.1, 0.1);
    EXPECT_TRUE(e->supports(oneBody(box, 1e-3), &why)) << why;
  }
  Body ball;
  ball.name = "ball";
  ball.radius = 0.5;
  ball.mass = 1e5;
  if (const auto e = makeEngine("ode")) {
    Scene s = oneBody(ball, 1e-3);
    s.dimension = 3;
    EXPECT_TRUE(e->supports(s, &why)) << "nothing to touch, no contact to give way: " << why;
    Plane ground;
    ground.name = "ground";
    ground.normal = Vec3(0, 1, 0);
    s.planes = {ground};
    EXPECT_FALSE(e->supports(s, &why));
    EXPECT_NE(why.find("too heavy for ODE's world CFM"), std::string::npos) << why;
    s.bodies[0].mass = 10.0;
    EXPECT_TRUE(e->supports(s, &why)) << why;
  }
}
}  // namespace
}  // namespace pba::crosscheck
