// SPDX-License-Identifier: MIT
// The scene loader: every key read back, every problem reported with file:line:col and its key (docs/bad-inputs.md).
#include "crosscheck/scene/loader.h"
#include "crosscheck/profiles/profile_registry.h"

#include <gtest/gtest.h>

#include "loader_messages.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace pba::crosscheck {
namespace {

namespace fs = std::filesystem;

// Exact binary fractions and simple decimals are read back exactly; the normalised normal is a division.
constexpr double kRoundoff = 1e-15;

// Lines 1-5 of every small scene below; a body appended to it starts on line 6.
const std::string kHeader =
    "name = \"t\"\n"
    "title = \"T\"\n"
    "note = \"N\"\n"
    "dt = 0.01\n"
    "duration = 1.0\n";

const std::string kBall =
    "[[bodies]]\n"
    "name = \"ball\"\n"
    "shape = \"sphere\"\n"
    "radius = 0.5\n"
    "mass = 1.0\n"
    "position = [0.0, 10.5, 0.0]\n";

const std::string kGround =
    "[[planes]]\n"
    "name = \"ground\"\n"
    "point = [0.0, 0.0, 0.0]\n"
    "normal = [0.0, 1.0, 0.0]\n";

using pba::testing::errorsOf;
using pba::testing::hasMessage;
using pba::testing::hasMessageContaining;

std::string joined(const std::vector<std::string>& messages) {
  std::string out;
  for (const std::string& m : messages) out += m + "\n";
  return out;
}

const std::string kFullScene = R"(name = "full"
title = "Every key"
note = "Round trip of every key the loader knows."
dimension = 3
gravity = [0.0, -9.5, 0.25]
dt = 0.002
duration = 3
sample_every = 5

[[bodies]]
name = "ball"
shape = "sphere"
radius = 0.5
mass = 2
position = [1.0, 10.5, -2.0]
velocity = [0.5, 0.0, -1.5]
angle = 0.25
angular_velocity = -3.0

[[bodies]]
name = "dot"
shape = "particle"
mass = 0.125
position = [0.0, 1.0, 0.0]

[[planes]]
name = "ground"
point = [0.0, -1.0, 0.0]
normal = [3.0, 4.0, 0.0]

[[materials]]
pair = ["ball", "ground"]
restitution = 0.8
friction = 0.25

[[damping]]
body = "dot"
k = 0.5

[[checks]]
metric = "trajectory"
body = "ball"
count = 4
profiles = ["core-symplectic", "bullet"]
info = ["bullet-defaults"]
reference = "analytic"
offset = "-0.5 * g * dt * t"
tolerance = 1e-3
why = "the engines are semi-implicit"
mode = "differ"

[[checks]]
metric = "convergence_order"
body = "dot"
profiles = ["core"]
reference = "analytic"
expected = 1.0
tolerance = "g * dt + 0.002"
why = "F4 is first order"
dts = [0.004, 0.002, 0.001]
)";

// Oracle: the literal values written in kFullScene; the normal (3, 4, 0) has length 5; 3 s / 0.002 s = 1500.
TEST(Loader, ValidSceneRoundTripsEveryKey) {
  const SceneFile f = parseSceneText(kFullScene, "t.toml");
  const Scene& s = f.scene;
  EXPECT_EQ(f.path, "t.toml");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.title, "Every key");
  EXPECT_EQ(s.note, "Round trip of every key the loader knows.");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.gravity, Vec3(0.0, -9.5, 0.25));
  EXPECT_EQ(s.timeStep, 0.002);
  EXPECT_EQ(s.stepCount, 1500);
  EXPECT_EQ(s.sampleEvery, 5);
  ASSERT_EQ(s.bodies.size(), 2u);
  const Body& ball = s.bodies[0];
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.shape, Shape::Sphere);
  EXPECT_EQ(ball.radius, 0.5);
  EXPECT_EQ(ball.mass, 2.0);
  EXPECT_EQ(ball.position, Vec3(1.0, 10.5, -2.0));
  EXPECT_EQ(ball.velocity, Vec3(0.5, 0.0, -1.5));
  EXPECT_EQ(ball.angle, 0.25);
  EXPECT_EQ(ball.angularVelocity, -3.0);
  const Body& dot = s.bodies[1];
  EXPECT_EQ(dot.shape, Shape::Particle);
  EXPECT_EQ(dot.radius, 0.0);
  EXPECT_EQ(dot.mass, 0.125);
  EXPECT_EQ(dot.velocity, Vec3::Zero());
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_EQ(s.planes[0].name, "ground");
  EXPECT_EQ(s.planes[0].point, Vec3(0.0, -1.0, 0.0));
  EXPECT_LE((s.planes[0].normal - Vec3(0.6, 0.8, 0.0)).norm(), kRoundoff);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].first, "ball");
  EXPECT_EQ(s.materials[0].second, "ground");
  EXPECT_EQ(s.materials[0].restitution, 0.8);
  EXPECT_EQ(s.materials[0].friction, 0.25);
  ASSERT_EQ(s.dampings.size(), 1u);
  EXPECT_EQ(s.dampings[0].body, "dot");
  EXPECT_EQ(s.dampings[0].k, 0.5);
}

// Oracle: the literal values of the two [[checks]] tables of kFullScene (headers on lines 40 and 52).
TEST(Loader, ValidSceneRoundTripsEveryCheckKey) {
  const SceneFile f = parseSceneText(kFullScene, "t.toml");
  ASSERT_EQ(f.checks.size(), 2u);
  const CheckSpec& a = f.checks[0];
  EXPECT_EQ(a.metric, "trajectory");
  EXPECT_EQ(a.body, "ball");
  EXPECT_EQ(a.count, 4);
  EXPECT_EQ(a.profiles, (std::vector<std::string>{"core-symplectic", "bullet"}));
  EXPECT_EQ(a.info, (std::vector<std::string>{"bullet-defaults"}));
  EXPECT_EQ(a.reference, "analytic");
  EXPECT_EQ(a.expected, "");
  EXPECT_EQ(a.offset, "-0.5 * g * dt * t");
  EXPECT_EQ(a.tolerance, "0.001");  // a number is stored as its shortest text
  EXPECT_EQ(a.why, "the engines are semi-implicit");
  EXPECT_EQ(a.mode, CheckMode::Differ);
  EXPECT_TRUE(a.dts.empty());
  EXPECT_EQ(a.pos.line, 40);
  EXPECT_EQ(a.pos.column, 1);
  const CheckSpec& b = f.checks[1];
  EXPECT_EQ(b.metric, "convergence_order");
  EXPECT_EQ(b.count, 0);
  EXPECT_EQ(b.reference, "analytic");
  EXPECT_EQ(b.expected, "1");
  EXPECT_EQ(b.tolerance, "g * dt + 0.002");
  EXPECT_EQ(b.mode, CheckMode::Agree);
  EXPECT_EQ(b.dts, (std::vector<double>{0.004, 0.002, 0.001}));
  EXPECT_EQ(b.pos.line, 52);
}

// Oracle: the defaults documented for the format (dimension 3, g = -9.81 y, sample_every 10, v = 0).
TEST(Loader, AbsentOptionalKeysTakeTheirDefaults) {
  const Scene s = parseSceneText(kHeader + kBall, "t.toml").scene;
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.gravity, Vec3(0.0, -9.81, 0.0));
  EXPECT_EQ(s.sampleEvery, 10);
  EXPECT_EQ(s.stepCount, 100);
  EXPECT_EQ(s.bodies.at(0).velocity, Vec3::Zero());
  EXPECT_EQ(s.bodies.at(0).angle, 0.0);
  EXPECT_EQ(s.core.collisionPasses, 1);
  EXPECT_EQ(s.core.broadPhase, BroadPhaseKind::Grid);
}

const std::string kStaticScene = R"(name = "statics"
title = "Static spheres, triangles, core settings"
note = "Round trip of the keys for static objects and [core]."
dt = 0.01
duration = 1.0

[core]
collision_passes = 4
broad_phase = "sweep_and_prune"

[[bodies]]
name = "ball"
shape = "sphere"
radius = 0.5
mass = 1.0
position = [0.0, 10.5, 0.0]

[[static_spheres]]
name = "rock"
center = [1.0, 2.0, -3.0]
radius = 0.25

[[triangles]]
name = "ramp"
vertices = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, -1.5]]

[[materials]]
pair = ["rock", "ball"]
restitution = 0.5

[[materials]]
pair = ["ramp", "ball"]
restitution = 0.25

[[checks]]
metric = "total_energy_change"
profiles = ["core", "core-printed"]
expected = 0
tolerance = 1e-9
why = "F16 passes conserve energy for elastic contacts"
passes = [1, 2, 8]

[[checks]]
metric = "final_velocity"
body = "ball"
profiles = ["core-printed"]
reference = "analytic"
tolerance = 0.1
why = "one step of travel"
)";

// Oracle: the literal values of kStaticScene; (2, 0, 0) × (0, 0, -1.5) = (0, 3, 0), so the ramp's normal is +y.
TEST(Loader, StaticObjectsAndCoreSettingsRoundTrip) {
  const SceneFile f = parseSceneText(kStaticScene, "t.toml");
  const Scene& s = f.scene;
  EXPECT_EQ(s.core.collisionPasses, 4);
  EXPECT_EQ(s.core.broadPhase, BroadPhaseKind::SweepAndPrune);
  ASSERT_EQ(s.staticSpheres.size(), 1u);
  EXPECT_EQ(s.staticSpheres[0].name, "rock");
  EXPECT_EQ(s.staticSpheres[0].center, Vec3(1.0, 2.0, -3.0));
  EXPECT_EQ(s.staticSpheres[0].radius, 0.25);
  ASSERT_EQ(s.triangles.size(), 1u);
  const Triangle& t = s.triangles[0];
  EXPECT_EQ(t.name, "ramp");
  EXPECT_EQ(t.a, Vec3(0.0, 0.0, 0.0));
  EXPECT_EQ(t.b, Vec3(2.0, 0.0, 0.0));
  EXPECT_EQ(t.c, Vec3(0.0, 0.0, -1.5));
  EXPECT_LE((t.normal() - Vec3::UnitY()).norm(), kRoundoff);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].first, "ball");  // pairs are stored sorted
  EXPECT_EQ(s.materials[0].second, "rock");
  EXPECT_EQ(s.materials[1].second, "ramp");
  EXPECT_EQ(s.materials[1].restitution, 0.25);
  ASSERT_EQ(f.checks.size(), 2u);
  EXPECT_EQ(f.checks[0].metric, "total_energy_change");
  EXPECT_EQ(f.checks[0].body, "");
  EXPECT_EQ(f.checks[0].profiles, (std::vector<std::string>{"core", "core-printed"}));
  EXPECT_EQ(f.checks[0].passes, (std::vector<int>{1, 2, 8}));
  EXPECT_EQ(f.checks[1].body, "ball");
  EXPECT_TRUE(f.checks[1].passes.empty());
}

// kStaticScene with its first occurrence of `from` replaced by `to`.
std::string staticSceneWith(const std::string& from, const std::string& to) {
  std::string text = kStaticScene;
  text.replace(text.find(from), from.size(), to);
  return text;
}

// Oracle: the three vertices are collinear on x, so the area ½ |(b − a) × (c − a)| is 0; for the tiny one
// ½ |(1e-6, 0, 0) × (0, 0, 1e-6)| = 5e-13 m², under the 1e-12 m² floor. `vertices` is line 25, column 12.
TEST(Loader, DegenerateTriangleIsRejected) {
  const std::vector<std::string> e = errorsOf(staticSceneWith("[0.0, 0.0, -1.5]", "[5.0, 0.0, 0.0]"));
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_EQ(e[0].rfind("t.toml:25:12: triangles[0].vertices: degenerate triangle: area 0 m² is below 1e-12 m²", 0), 0u)
      << e[0];
  EXPECT_NE(e[0].find("the free side is the one (b − a) × (c − a) points to"), std::string::npos) << e[0];
  const std::vector<std::string> tiny = errorsOf(staticSceneWith("[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, -1.5]]",
                                                                 "[[0, 0, 0], [1e-6, 0, 0], [0, 0, 1e-6]]"));
  ASSERT_EQ(tiny.size(), 1u) << joined(tiny);
  EXPECT_NE(tiny[0].find("area 5e-13 m²"), std::string::npos) << tiny[0];
}

// Oracle: a triangle has exactly three vertices; a vertex is itself 3 numbers (the second one is at column 30).
TEST(Loader, TriangleNeedsThreeVerticesOfThreeNumbers) {
  EXPECT_EQ(errorsOf(staticSceneWith(", [0.0, 0.0, -1.5]]", "]")),
            (std::vector<std::string>{"t.toml:25:12: triangles[0].vertices: expected 3 points, found 2"}));
  EXPECT_EQ(errorsOf(staticSceneWith("[2.0, 0.0, 0.0]", "[2.0, 0.0]")),
            (std::vector<std::string>{"t.toml:25:30: triangles[0].vertices[1]: expected 3 numbers, found 2"}));
}

// kStaticScene with its ball (r 0.5, line 16) at `position`, and `extra` lines after it (a velocity).
std::vector<std::string> rampErrors(const std::string& position, const std::string& extra = "") {
  return errorsOf(staticSceneWith("[0.0, 10.5, 0.0]\n", position + "\n" + extra));
}

// Oracle: the ramp is the triangle (0,0), (2,0), (0,-1.5) in xz at y = 0, free side +y; core sees it from there
// only. (0.5, -1, -0.5) is inside its outline 1 m below it, (0.5, 0.3, -0.5) 0.3 m above it with r 0.5 (touching
// from the front, which core cannot see either); (5, -1, 0) is outside the outline and falls away: it loads.
TEST(Loader, BodyStartingBehindOrOnAOneSidedTriangleIsRejected) {
  const std::vector<std::string> behind = rampErrors("[0.5, -1.0, -0.5]");
  ASSERT_EQ(behind.size(), 1u) << joined(behind);
  EXPECT_EQ(behind[0].rfind("t.toml:16:12: bodies[0].position: 'ball' starts 1 m behind the one-sided triangle "
                            "'ramp', within its outline: core and analytic see a triangle only from its free side",
                            0),
            0u)
      << behind[0];
  const std::vector<std::string> touching = rampErrors("[0.5, 0.3, -0.5]");
  ASSERT_EQ(touching.size(), 1u) << joined(touching);
  EXPECT_NE(touching[0].find("'ball' starts overlapping the one-sided triangle 'ramp' (its centre 0.3 m over its "
                             "plane, radius 0.5 m), within its outline"),
            std::string::npos)
      << touching[0];
  EXPECT_EQ(rampErrors("[5.0, -1.0, 0.0]"), std::vector<std::string>{});
  EXPECT_EQ(rampErrors("[0.5, 0.5, -0.5]"), std::vector<std::string>{});  // resting on its free side
}

// Oracle: ballistic heights h(t) = h0 + v t - g t²/2 over the ramp's plane, r = 0.5. From (3, -3, -0.2) at
// (-5, 10) m/s, h = -0.5 at t = (10 - sqrt(100 - 49.05))/9.81 = 0.2918 s, at x = 1.541 (inside the outline:
// 1.541/2 + 0.2/1.5 < 1); a ceiling y = -1 (facing down) is met first, at t = 0.163 s, so that scene loads. From
// (-1, 0, -0.5) at 5 m/s along x the ball enters the outline's prism through the edge x = 0 at t = 0.2 s with its
// centre 0.196 m below the plane, straddling it.
TEST(Loader, BodyReachingAOneSidedTriangleFromBehindIsRejected) {
  const std::vector<std::string> behind = rampErrors("[3.0, -3.0, -0.2]", "velocity = [-5.0, 10.0, 0.0]\n");
  ASSERT_EQ(behind.size(), 1u) << joined(behind);
  EXPECT_EQ(behind[0].rfind("t.toml:16:12: bodies[0].position: 'ball' would reach the one-sided triangle 'ramp' "
                            "from behind at t = 0.291",
                            0),
            0u)
      << behind[0];
  const std::string ceiling = "\n[[planes]]\nname = \"ceiling\"\npoint = [0, -1, 0]\nnormal = [0, -1, 0]\n";
  EXPECT_EQ(rampErrors("[3.0, -3.0, -0.2]", "velocity = [-5.0, 10.0, 0.0]\n" + ceiling), std::vector<std::string>{});
  const std::vector<std::string> edge = rampErrors("[-1.0, 0.0, -0.5]", "velocity = [5.0, 0.0, 0.0]\n");
  ASSERT_EQ(edge.size(), 1u) << joined(edge);
  EXPECT_NE(edge[0].find("'ball' would reach the one-sided triangle 'ramp' through an edge, straddling its plane, at "
                         "t = 0.2 s"),
            std::string::npos)
      << edge[0];
}

// Oracle: all objects share one namespace, so a static sphere may not reuse the plane's name (line 13, col 8);
// damping acts on a body, and a static sphere is none.
TEST(Loader, DuplicateNamesAcrossKindsAreRejected) {
  const std::string rock = "[[static_spheres]]\nname = \"ground\"\ncenter = [0, 0, 0]\nradius = 1\n";
  EXPECT_EQ(errorsOf(kHeader + kGround + rock),
            (std::vector<std::string>{
                "t.toml:11:8: static_spheres[0].name: duplicate name 'ground' (already used by planes[0])"}));
  const std::string damping = "[[damping]]\nbody = \"rock\"\nk = 0.1\n";
  EXPECT_EQ(errorsOf(kStaticScene + damping),
            (std::vector<std::string>{
                "t.toml:51:8: damping[0].body: 'rock' is a static sphere (static_spheres[0]), not a body"}));
}

// Oracle: only bodies move, so a plane and a static sphere never touch and their material is meaningless.
TEST(Loader, MaterialPairOfTwoStaticObjectsIsRejected) {
  const std::string rock = "[[static_spheres]]\nname = \"rock\"\ncenter = [0, 3, 0]\nradius = 1\n";
  const std::string material = "[[materials]]\npair = [\"ground\", \"rock\"]\nrestitution = 0.5\n";
  EXPECT_EQ(errorsOf(kHeader + kBall + kGround + rock + material),
            (std::vector<std::string>{"t.toml:21:8: materials[0].pair: both are static: they never collide "
                                      "('ground' is a plane, 'rock' a static sphere)"}));
}

// Oracle: the brief: integrator and formula variant come from the profile (the profile registry:
// crosscheck/profiles/profile_registry.cpp).
TEST(Loader, IntegratorInCoreTableNamesTheProfiles) {
  const std::vector<std::string> e =
      errorsOf(staticSceneWith("collision_passes = 4", "integrator = \"symplectic\"\nformulas = \"printed\""));
  EXPECT_EQ(e, (std::vector<std::string>{
                   "t.toml:8:14: core.integrator: set by the profile (core, core-symplectic, core-printed, "
                   "core-midpoint, core-rk4), not by the scene; remove it",
                   "t.toml:9:12: core.formulas: set by the profile (core, core-symplectic, core-printed, "
                   "core-midpoint, core-rk4), not by the scene; remove it"}));
}

// Oracle: 'collision_pases' is one edit from 'collision_passes'; 'sweep' shares the prefix with 'sweep_and_prune'.
TEST(Loader, UnknownCoreKeySuggestsTheClosest) {
  std::string text = staticSceneWith("collision_passes = 4", "collision_pases = 4");
  text.replace(text.find("\"sweep_and_prune\""), 17, "\"sweep\"");
  EXPECT_EQ(errorsOf(text),
            (std::vector<std::string>{
                "t.toml:8:1: core.collision_pases: unknown key; did you mean 'collision_passes'?",
                "t.toml:9:15: core.broad_phase: unknown broad phase 'sweep'; did you mean 'sweep_and_prune'?"}));
  EXPECT_EQ(errorsOf(staticSceneWith("collision_passes = 4", "collision_passes = 0")),
            (std::vector<std::string>{"t.toml:8:20: core.collision_passes: must be in [1, 1000], found 0; each pass "
                                      "sweeps every contact pair once more per step; stacks settle within a few tens, "
                                      "and more passes only multiply the run time"}));
}

// Oracle: a missing key is reported at its enclosing table ([[bodies]] on line 6), a top-level one at 1:1.
TEST(Loader, MissingKeyIsReportedAtItsTable) {
  std::string noMass = kHeader + kBall;
  noMass.replace(noMass.find("mass = 1.0\n"), 11, "");
  const std::vector<std::string> e = errorsOf("title = \"T\"\n" + noMass.substr(noMass.find("note")));
  EXPECT_TRUE(hasMessage(e, "t.toml:1:1: name: missing required key")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:5:1: bodies[0].mass: missing required key")) << joined(e);
  EXPECT_EQ(e.size(), 2u) << joined(e);
}

// Oracle: the type of each literal as TOML defines it (a quoted number is a string, 3.0 is a float).
TEST(Loader, WrongTypeNamesExpectedAndFound) {
  std::string text = kHeader + "dimension = 3.0\ngravity = [0.0, true, 0.0]\n" + kBall;
  text.replace(text.find("mass = 1.0"), 10, "mass = \"1.0\"");
  const std::vector<std::string> e = errorsOf(text);
  EXPECT_TRUE(hasMessage(e, "t.toml:6:13: dimension: expected an integer, found a float")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:7:17: gravity[1]: expected a number, found a boolean")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:12:8: bodies[0].mass: expected a number, found a string")) << joined(e);
  EXPECT_EQ(e.size(), 3u) << joined(e);
}

// Oracle: 'radus' is one edit from 'radius' (line 9, column 1); '[[body]]' shares the prefix 'bod' with 'bodies'.
TEST(Loader, UnknownKeySuggestsTheClosestKnownKey) {
  std::string text = kHeader + kBall + "[[body]]\nname = \"x\"\n";
  text.replace(text.find("radius"), 6, "radus");
  const std::vector<std::string> e = errorsOf(text);
  ASSERT_TRUE(hasMessageContaining(e, "t.toml:9:1: bodies[0].radus: unknown key")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:9:1: bodies[0].radus: unknown key; did you mean 'radius'?")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:12:3: body: unknown key; did you mean 'bodies'?")) << joined(e);
  // The sphere now lacks its radius too: reported at its [[bodies]] header.
  EXPECT_TRUE(hasMessage(e, "t.toml:6:1: bodies[0].radius: missing required key")) << joined(e);
}

// Oracle: mass must be > 0 (F4 divides by it).
TEST(Loader, NegativeMassIsRejected) {
  std::string text = kHeader + kBall;
  text.replace(text.find("mass = 1.0"), 10, "mass = -2");
  EXPECT_EQ(errorsOf(text), (std::vector<std::string>{"t.toml:10:8: bodies[0].mass: must be > 0, found -2"}));
}

// Oracle: dt must be > 0; zero and negative steps are both rejected at the value (line 4, column 6).
TEST(Loader, NonPositiveDtIsRejected) {
  for (const std::string dt : {"0", "-0.01", "0.0"}) {
    std::string text = kHeader;
    text.replace(text.find("0.01"), 4, dt);
    EXPECT_EQ(errorsOf(text), (std::vector<std::string>{"t.toml:4:6: dt: must be > 0, found " +
                                                        std::string(dt == "-0.01" ? "-0.01" : "0")}));
  }
}

// Oracle: 1.004 s / 0.01 s = 100.4 steps, nearest whole number 100, i.e. 1 s; 0.3 / 0.1 is 3 up to round-off.
TEST(Loader, DurationNotAMultipleOfDtNamesTheNearestValidDuration) {
  std::string text = kHeader;
  text.replace(text.find("1.0"), 3, "1.004");
  const std::vector<std::string> e = errorsOf(text);
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_EQ(e[0].rfind("t.toml:5:12: duration: ", 0), 0u) << e[0];
  EXPECT_NE(e[0].find("nearest valid duration is 1 s (100 steps)"), std::string::npos) << e[0];
  std::string roundoff = kHeader;
  roundoff.replace(roundoff.find("dt = 0.01\nduration = 1.0"), 24, "dt = 0.1\nduration = 0.3");
  EXPECT_EQ(parseSceneText(roundoff, "t.toml").scene.stepCount, 3);
}

// Oracle: toml++ 3.3 itself reports "= =" at line 6, column 8 (checked with toml::parse once).
TEST(Loader, MalformedTomlReportsTheSyntaxErrorPosition) {
  const std::vector<std::string> e = errorsOf(kHeader + "mass = = 1\n");
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_EQ(e[0].rfind("t.toml:6:8: (syntax): ", 0), 0u) << e[0];
}

// Oracle: four independent mistakes, counted by hand; the messages come back sorted by line.
TEST(Loader, SeveralErrorsAreCollectedInOneThrow) {
  std::string text = "name = \"t\"\ntitle = \"T\"\nnote = \"\"\ndt = -1\nduration = 1.0\n" + kBall;
  text.replace(text.find("mass = 1.0"), 10, "mass = 0");
  text.replace(text.find("[0.0, 10.5, 0.0]"), 16, "[0.0, 10.5]");
  try {
    parseSceneText(text, "t.toml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.messages().size(), 4u) << e.what();
    EXPECT_TRUE(std::is_sorted(
        e.messages().begin(), e.messages().end(),
        [](const std::string& a, const std::string& b) { return std::stoi(a.substr(7)) < std::stoi(b.substr(7)); }));
    EXPECT_EQ(std::string(e.what()), joined(e.messages()).substr(0, joined(e.messages()).size() - 1));
    EXPECT_EQ(e.messages()[0], "t.toml:3:8: note: must not be empty");
    EXPECT_EQ(e.messages()[3], "t.toml:11:12: bodies[0].position: expected 3 numbers, found 2");
  }
}

// A check on the ball against the ground ([[checks]] on line 16); the lines given start on line 20.
std::string sceneWithCheck(const std::string& checkLines) {
  return kHeader + kBall + kGround +
         "[[checks]]\n"
         "metric = \"apex_heights\"\n"
         "body = \"ball\"\n"
         "why = \"one step of travel\"\n" +
         checkLines;
}

// Oracle: Expr::parse stops at the second '*' of "dt * * 2", column 6 of the text.
TEST(Loader, BadToleranceExpressionReportsItsColumn) {
  const std::vector<std::string> e =
      errorsOf(sceneWithCheck("profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = \"dt * * 2\"\n"));
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_EQ(e[0].rfind("t.toml:22:13: checks[0].tolerance: bad expression: column 6", 0), 0u) << e[0];
  const std::vector<std::string> unknown =
      errorsOf(sceneWithCheck("profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = \"vimpact * dt\"\n"));
  EXPECT_TRUE(hasMessageContaining(unknown, "unknown quantity 'vimpact'")) << joined(unknown);
  EXPECT_TRUE(hasMessageContaining(unknown, "did you mean 'v_impact'?")) << joined(unknown);
}

// Oracle: profileNames() has 'bullet', not 'bulet'; the element is reported at its own column.
TEST(Loader, UnknownProfileNameIsRejected) {
  const std::vector<std::string> e =
      errorsOf(sceneWithCheck("profiles = [\"core\", \"bulet\"]\nreference = \"analytic\"\ntolerance = 0.01\n"));
  EXPECT_EQ(e, (std::vector<std::string>{
                   "t.toml:20:21: checks[0].profiles[1]: unknown profile 'bulet'; did you mean 'bullet'?"}));
}

// Oracle: the format requires exactly one of reference and expected.
TEST(Loader, ReferenceAndExpectedAreExclusive) {
  const std::vector<std::string> both =
      errorsOf(sceneWithCheck("profiles = [\"core\"]\nreference = \"analytic\"\nexpected = 1.5\ntolerance = 0.01\n"));
  ASSERT_EQ(both.size(), 1u) << joined(both);
  EXPECT_EQ(both[0].rfind("t.toml:22:12: checks[0].expected: give either 'reference'", 0), 0u) << both[0];
  const std::vector<std::string> neither = errorsOf(sceneWithCheck("profiles = [\"core\"]\ntolerance = 0.01\n"));
  ASSERT_EQ(neither.size(), 1u) << joined(neither);
  EXPECT_EQ(neither[0].rfind("t.toml:16:1: checks[0].reference: missing required key", 0), 0u) << neither[0];
}

// Oracle: a sweep (dt_sweep.toml, checks.cpp sweepErrors) measures its error against `reference` and compares the
// fitted order with `expected`, so it needs both.
TEST(Loader, SweepMetricsNeedReferenceAndExpected) {
  std::string both = sceneWithCheck(
      "profiles = [\"core\"]\nreference = \"analytic\"\nexpected = 1\ntolerance = 0.1\n"
      "dts = [0.01, 0.005, 0.0025]\n");
  both.replace(both.find("apex_heights"), 12, "convergence_order");
  EXPECT_TRUE(errorsOf(both).empty()) << joined(errorsOf(both));
  std::string neither = sceneWithCheck("profiles = [\"core\"]\ntolerance = 0.1\ndts = [0.01, 0.005]\n");
  neither.replace(neither.find("apex_heights"), 12, "error_sign");
  const std::vector<std::string> e = errorsOf(neither);
  ASSERT_EQ(e.size(), 2u) << joined(e);
  EXPECT_EQ(e[0].rfind("t.toml:16:1: checks[0].reference: missing required key: metric 'error_sign'", 0), 0u) << e[0];
  EXPECT_EQ(e[1].rfind("t.toml:16:1: checks[0].expected: missing required key: metric 'error_sign'", 0), 0u) << e[1];
}

// Oracle: isSceneWideMetric("max_speed") (the metric registry): taken over all bodies, so `body` (line 18) is an error.
TEST(Loader, SceneWideMetricRejectsBody) {
  std::string text = sceneWithCheck("profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = 0.01\n");
  text.replace(text.find("apex_heights"), 12, "max_speed");
  EXPECT_EQ(errorsOf(text), (std::vector<std::string>{"t.toml:18:8: checks[0].body: metric 'max_speed' is taken over "
                                                      "all bodies; remove 'body'"}));
}

// Oracle: final_velocity is not in isSceneWideMetric() (the registry): it is taken on one body, so `body` is required.
TEST(Loader, PerBodyMetricNeedsBody) {
  std::string text = sceneWithCheck("profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = 0.01\n");
  text.replace(text.find("apex_heights"), 12, "final_velocity");
  text.replace(text.find("body = \"ball\"\n"), 14, "");
  EXPECT_EQ(errorsOf(text), (std::vector<std::string>{"t.toml:16:1: checks[0].body: missing required key: metric "
                                                      "'final_velocity' is taken on one body"}));
}

// Oracle: a pass count is >= 1 (F16: at least one sweep over the contacts); an empty list runs nothing.
TEST(Loader, PassesMustBePositiveIntegers) {
  const std::string check = "profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = 0.01\n";
  EXPECT_EQ(errorsOf(sceneWithCheck(check + "passes = [0]\n")),
            (std::vector<std::string>{"t.toml:23:11: checks[0].passes[0]: must be in [1, 1000], found 0; each pass "
                                      "sweeps every contact pair once more per step; stacks settle within a few tens, "
                                      "and more passes only multiply the run time"}));
  EXPECT_EQ(errorsOf(sceneWithCheck(check + "passes = []\n")),
            (std::vector<std::string>{"t.toml:23:10: checks[0].passes: must not be empty"}));
  EXPECT_EQ(errorsOf(sceneWithCheck(check + "passes = [1, 2.5, 1]\n")),
            (std::vector<std::string>{"t.toml:23:14: checks[0].passes[1]: expected an integer, found a float"}));
}

// Oracle: bodies and planes share one namespace; the second use is reported at its name (line 13, col 8).
TEST(Loader, DuplicateBodyNamesAreRejected) {
  const std::vector<std::string> e = errorsOf(kHeader + kBall + kBall);
  EXPECT_EQ(
      e, (std::vector<std::string>{"t.toml:13:8: bodies[1].name: duplicate name 'ball' (already used by bodies[0])"}));
  std::string plane = kGround;
  plane.replace(plane.find("ground"), 6, "ball");
  EXPECT_EQ(
      errorsOf(kHeader + kBall + plane),
      (std::vector<std::string>{"t.toml:13:8: planes[0].name: duplicate name 'ball' (already used by bodies[0])"}));
}

// Oracle: the scene defines 'ball' and 'ground' only; 'gound' is one edit from 'ground'.
TEST(Loader, MaterialPairNamingAnUnknownObjectIsRejected) {
  const std::string material = "[[materials]]\npair = [\"ball\", \"gound\"]\nrestitution = 0.8\n";
  EXPECT_EQ(
      errorsOf(kHeader + kBall + kGround + material),
      (std::vector<std::string>{"t.toml:17:17: materials[0].pair[1]: unknown object 'gound'; did you mean 'ground'?"}));
}

// Oracle: a pair is unordered, so (ground, ball) repeats (ball, ground).
TEST(Loader, MaterialPairGivenTwiceIsRejected) {
  const std::string first = "[[materials]]\npair = [\"ball\", \"ground\"]\nrestitution = 0.8\n";
  const std::string second = "[[materials]]\npair = [\"ground\", \"ball\"]\nrestitution = 0.5\n";
  EXPECT_EQ(errorsOf(kHeader + kBall + kGround + first + second),
            (std::vector<std::string>{
                "t.toml:20:8: materials[1].pair: the pair ('ball', 'ground') is already given in materials[0]"}));
}

// Oracle: NaN and infinities are valid TOML floats but no physical quantity; a zero normal has no direction.
TEST(Loader, NonFiniteNumbersAndZeroNormalAreRejected) {
  std::string plane = kGround;
  plane.replace(plane.find("[0.0, 1.0, 0.0]"), 15, "[0, 0, 0]");
  const std::vector<std::string> e = errorsOf(kHeader + "gravity = [0.0, nan, -inf]\n" + kBall + plane);
  EXPECT_TRUE(hasMessage(e, "t.toml:6:17: gravity[1]: must be finite, found nan")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:6:22: gravity[2]: must be finite, found -inf")) << joined(e);
  EXPECT_TRUE(hasMessage(e, "t.toml:16:10: planes[0].normal: must be non-zero")) << joined(e);
  EXPECT_EQ(e.size(), 3u) << joined(e);
}

// Oracle: the format's rules for dts (≥ 3 for convergence_order, only for sweeps) and offset (trajectory only).
TEST(Loader, SweepAndOffsetKeysFollowTheMetric) {
  const std::vector<std::string> e = errorsOf(sceneWithCheck(
      "profiles = [\"core\"]\nreference = \"analytic\"\ntolerance = 0.01\noffset = 0.5\ndts = [0.01, 0.005]\n"));
  EXPECT_TRUE(hasMessage(
      e, "t.toml:23:10: checks[0].offset: only allowed with metrics 'trajectory' and 'angle', not 'apex_heights'"))
      << joined(e);
  EXPECT_TRUE(hasMessageContaining(e, "t.toml:24:7: checks[0].dts: only allowed with metrics")) << joined(e);
  std::string sweep = sceneWithCheck(
      "profiles = [\"core\"]\nreference = \"analytic\"\nexpected = 1\ntolerance = 0.01\n"
      "dts = [0.01, 0.005]\n");
  sweep.replace(sweep.find("apex_heights"), 12, "convergence_order");
  EXPECT_EQ(errorsOf(sweep),
            (std::vector<std::string>{"t.toml:24:7: checks[0].dts: needs at least 3 time steps, found 2"}));
}

// Oracle: an empty file is a valid TOML document that lacks the five required top-level keys.
TEST(Loader, EmptyFileReportsTheMissingRequiredKeys) {
  EXPECT_EQ(errorsOf(""), (std::vector<std::string>{
                              "t.toml:1:1: name: missing required key", "t.toml:1:1: title: missing required key",
                              "t.toml:1:1: note: missing required key", "t.toml:1:1: dt: missing required key",
                              "t.toml:1:1: duration: missing required key"}));
}

// A scratch directory for files this test writes, removed at the end.
class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("pba_loader_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()))) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Oracle: the format says name must equal the file stem; kHeader names the scene "t".
TEST(Loader, FileNameMustMatchTheSceneName) {
  const TempDir dir;
  EXPECT_EQ(loadSceneFile(dir.write("t.toml", kHeader)).scene.name, "t");
  const std::string other = dir.write("other.toml", kHeader);
  try {
    loadSceneFile(other);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.messages(),
              (std::vector<std::string>{other + ":1:8: name: is 't' but the file is 'other.toml'; they must match"}));
  }
}

// Oracle: the file does not exist, so fopen fails with ENOENT.
TEST(Loader, UnreadableFileIsReported) {
  const TempDir dir;
  const std::string missing = (dir.path() / "missing.toml").string();
  try {
    loadSceneFile(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.messages(),
              (std::vector<std::string>{missing + ":1:1: (file): cannot read: No such file or directory"}));
  }
}

#ifdef PBA_SCENES_DIR
// Oracle: the suite's scenes are meant to be valid; any InputError message is printed as the failure.
TEST(Loader, EverySuiteSceneLoads) {
  const fs::path dir(PBA_SCENES_DIR);
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".toml") files.push_back(entry.path());
  if (files.empty()) GTEST_SKIP() << "no *.toml under " << dir;
  for (const fs::path& file : files) {
    try {
      const SceneFile scene = loadSceneFile(file.string());
      EXPECT_FALSE(scene.scene.bodies.empty()) << file;
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}
#endif

namespace {
const std::string kRigidScene = R"(name = "rigid"
title = "Boxes and polygons"
note = "Every 2D rigid-body key."
dimension = 2
gravity = [0.0, -9.81, 0.0]
dt = 0.01
duration = 1
sample_every = 1

[[bodies]]
name = "box"
shape = "box"
size = [2.0, 0.5]
mass = 3
position = [1.0, 2.0, 0.0]
velocity = [0.5, -1.0, 0.0]
angle = 0.25
angular_velocity = -3.0

[[bodies]]
name = "tri"
shape = "polygon"
vertices = [[0.0, 0.0], [0.0, 3.0], [3.0, 0.0]]
mass = 1
position = [5.0, 2.0, 0.0]

[[point_forces]]
body = "box"
force = [0.0, 2.0]
point = [1.0, 0.25]
frame = "body"
until = 0.5

[[point_forces]]
body = "tri"
force = [1.0, 0.0]

[[checks]]
metric = "rebound_velocity"
body = "box"
profiles = ["core"]
reference = "analytic"
quantities = ["vy", "omega"]
until = 0.75
tolerance = 1e-3
why = "window and quantities"
)";

std::string rigidWith(const std::string& from, const std::string& to) {
  std::string s = kRigidScene;
  const std::size_t at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in kRigidScene");
  return s.replace(at, from.size(), to);
}
}  // namespace

// Oracle: the keys as written, and the documented normalisation of a polygon (counter-clockwise, centroid at 0).
TEST(Loader, RigidSceneRoundTripsEveryKey) {
  const SceneFile f = parseSceneText(kRigidScene, "t.toml");
  const Scene& s = f.scene;
  ASSERT_EQ(s.bodies.size(), 2u);
  const Body& box = s.bodies[0];
  EXPECT_EQ(box.shape, Shape::Box);
  EXPECT_EQ(box.size, Vec2(2.0, 0.5));
  EXPECT_EQ(box.angle, 0.25);
  EXPECT_EQ(box.angularVelocity, -3.0);
  EXPECT_TRUE(box.vertices.empty());
  EXPECT_EQ(outline(box).size(), 4u);
  const Body& tri = s.bodies[1];
  EXPECT_EQ(tri.shape, Shape::Polygon);
  // Given clockwise (0,0), (0,3), (3,0): reversed to counter-clockwise, then shifted by the centroid (1, 1).
  ASSERT_EQ(tri.vertices.size(), 3u);
  EXPECT_EQ(tri.vertices[0], Vec2(2.0, -1.0));
  EXPECT_EQ(tri.vertices[1], Vec2(-1.0, 2.0));
  EXPECT_EQ(tri.vertices[2], Vec2(-1.0, -1.0));
  ASSERT_EQ(s.pointForces.size(), 2u);
  EXPECT_EQ(s.pointForces[0].body, "box");
  EXPECT_EQ(s.pointForces[0].force, Vec2(0.0, 2.0));
  EXPECT_EQ(s.pointForces[0].point, Vec2(1.0, 0.25));
  EXPECT_EQ(s.pointForces[0].frame, ForceFrame::Body);
  EXPECT_EQ(s.pointForces[0].until, 0.5);
  EXPECT_EQ(s.pointForces[1].point, Vec2::Zero());  // defaults: at G, world axes, for the whole run
  EXPECT_EQ(s.pointForces[1].frame, ForceFrame::World);
  EXPECT_GT(s.pointForces[1].until, 1e299);
  ASSERT_EQ(f.checks.size(), 1u);
  EXPECT_EQ(f.checks[0].quantities, (std::vector<std::string>{"vy", "omega"}));
  EXPECT_EQ(f.checks[0].until, 0.75);
}

// Oracle: the rules of the format for 2D rigid bodies, each reported at its key.
TEST(Loader, RigidBodyMistakesAreReportedAtTheirKey) {
  EXPECT_TRUE(hasMessage(errorsOf(rigidWith("dimension = 2", "dimension = 3")),
                         "t.toml:12:9: bodies[0].shape: boxes and polygons are 2D rigid bodies (F17-F28): the scene "
                         "needs dimension = 2"));
  EXPECT_TRUE(hasMessage(errorsOf(rigidWith("position = [1.0, 2.0, 0.0]", "position = [1.0, 2.0, 0.5]")),
                         "t.toml:15:12: bodies[0].position: has z = 0.5 in a 2D scene (dimension = 2): z must be 0"));
  EXPECT_TRUE(hasMessage(errorsOf(rigidWith("size = [2.0, 0.5]", "size = [2.0, 0.0]")),
                         "t.toml:13:8: bodies[0].size: both sides must be > 0, found [2, 0]"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(rigidWith("size = [2.0, 0.5]", "size = [2.0, 0.5]\nradius = 1.0")),
                                   "bodies[0].radius: is for spheres; a box is given by its size"));
  EXPECT_TRUE(hasMessageContaining(
      errorsOf(rigidWith("vertices = [[0.0, 0.0], [0.0, 3.0], [3.0, 0.0]]",
                         "vertices = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.2], [2.0, 2.0], [0.0, 2.0]]")),
      "bodies[1].vertices: must outline a convex polygon"));
  EXPECT_TRUE(hasMessageContaining(
      errorsOf(rigidWith("vertices = [[0.0, 0.0], [0.0, 3.0], [3.0, 0.0]]", "vertices = [[0.0, 0.0], [1.0, 0.0]]")),
      "bodies[1].vertices: expected at least 3 points, found 2"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(rigidWith("frame = \"body\"", "frame = \"bodies\"")),
                                   "point_forces[0].frame: unknown frame 'bodies'"));
  const std::string sphere = rigidWith("shape = \"box\"\nsize = [2.0, 0.5]", "shape = \"sphere\"\nradius = 0.5");
  EXPECT_TRUE(hasMessageContaining(errorsOf(sphere), "point_forces[0].body: 'box' is not a box or polygon"));
  EXPECT_TRUE(hasMessageContaining(errorsOf(rigidWith("shape = \"box\"\nsize", "shape = \"sphere\"\nsize")),
                                   "bodies[0].size: is for shape = \"box\" only; remove it"));
}

}  // namespace
}  // namespace pba::crosscheck
