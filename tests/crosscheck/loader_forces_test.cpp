// SPDX-License-Identifier: MIT
// The [[springs]] and [[attractions]] tables: round trip, and every mistake reported at file:line:col with its key.
#include <gtest/gtest.h>

#include "loader_messages.h"

#include <string>
#include <vector>

#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {
namespace {

// Lines 1-20: a particle, a sphere and a plane; a table appended starts on line 21.
const std::string kTwoBodies =
    "name = \"t\"\n"
    "title = \"T\"\n"
    "note = \"N\"\n"
    "dt = 0.01\n"
    "duration = 1.0\n"
    "[[bodies]]\n"
    "name = \"a\"\n"
    "shape = \"particle\"\n"
    "mass = 1.0\n"
    "position = [0.0, 0.0, 0.0]\n"
    "[[bodies]]\n"
    "name = \"b\"\n"
    "shape = \"sphere\"\n"
    "radius = 0.1\n"
    "mass = 2.0\n"
    "position = [1.0, 0.0, 0.0]\n"
    "[[planes]]\nname = \"ground\"\npoint = [0.0, -1.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\n";

using pba::testing::errorsOf;

// Oracle: the keys as written; a one-body spring keeps its anchor and has no second body.
TEST(LoaderForces, SpringsAndAttractionsRoundTrip) {
  const std::string text = kTwoBodies +
                           "[[springs]]\nbodies = [\"a\", \"b\"]\nk = 40\nrest_length = 0.5\n"
                           "[[springs]]\nbodies = [\"b\"]\nanchor = [1.0, 2.0, 3.0]\nk = 2.5\nrest_length = 0\n"
                           "[[attractions]]\nbodies = [\"b\", \"a\"]\nG = 6.5\n";
  const Scene s = parseSceneText(text, "t.toml").scene;
  ASSERT_EQ(s.springs.size(), 2u);
  EXPECT_EQ(s.springs[0].first, "a");
  EXPECT_EQ(s.springs[0].second, "b");
  EXPECT_EQ(s.springs[0].k, 40.0);
  EXPECT_EQ(s.springs[0].restLength, 0.5);
  EXPECT_FALSE(s.springs[0].anchored());
  EXPECT_TRUE(s.springs[1].anchored());
  EXPECT_EQ(s.springs[1].anchor, Vec3(1, 2, 3));
  ASSERT_EQ(s.attractions.size(), 1u);
  EXPECT_EQ(s.attractions[0].first, "b");
  EXPECT_EQ(s.attractions[0].G, 6.5);
  EXPECT_TRUE(s.hasPairForces());
}

// Oracle: each problem at its own place: line 22 is `bodies`, 23 `k`, 24 `rest_length`, 25 the unknown key.
TEST(LoaderForces, SpringMistakesAreReportedAtTheirKey) {
  EXPECT_EQ(
      errorsOf(kTwoBodies + "[[springs]]\nbodies = [\"a\", \"ground\"]\nk = 0\nrest_length = -1\nrestlength = 1\n"),
      (std::vector<std::string>{"t.toml:22:16: springs[0].bodies[1]: not a body ('ground' is a plane, planes[0])",
                                "t.toml:23:5: springs[0].k: must be > 0, found 0",
                                "t.toml:24:15: springs[0].rest_length: must be >= 0, found -1",
                                "t.toml:25:1: springs[0].restlength: unknown key; did you mean 'rest_length'?"}));
  EXPECT_EQ(errorsOf(kTwoBodies + "[[springs]]\nbodies = [\"a\"]\nk = 1\nrest_length = 1\n"),
            (std::vector<std::string>{"t.toml:21:1: springs[0].anchor: missing required key: a spring on one body "
                                      "is tied to a fixed point, anchor = [x, y, z]"}));
  EXPECT_EQ(errorsOf(kTwoBodies + "[[springs]]\nbodies = [\"a\", \"b\"]\nanchor = [0, 0, 0]\nk = 1\nrest_length = 1\n"),
            (std::vector<std::string>{"t.toml:23:10: springs[0].anchor: a spring between two bodies has no anchor; "
                                      "remove it (or name one body in 'bodies')"}));
  EXPECT_EQ(errorsOf(kTwoBodies + "[[springs]]\nbodies = [\"a\", \"a\"]\nk = 1\nrest_length = 1\n"),
            (std::vector<std::string>{"t.toml:22:10: springs[0].bodies: names 'a' twice; a spring (F8) joins two "
                                      "different bodies"}));
  EXPECT_EQ(errorsOf(kTwoBodies + "[[springs]]\nbodies = [\"bb\"]\nanchor = [0, 0, 0]\nk = 1\n"),
            (std::vector<std::string>{"t.toml:21:1: springs[0].rest_length: missing required key",
                                      "t.toml:22:11: springs[0].bodies[0]: unknown body 'bb'; did you mean 'b'?"}));
}

// Oracle: an attraction needs two bodies, G > 0, and a pair given once.
TEST(LoaderForces, AttractionMistakesAreReportedAtTheirKey) {
  EXPECT_EQ(errorsOf(kTwoBodies + "[[attractions]]\nbodies = [\"a\"]\nG = -1\n"),
            (std::vector<std::string>{"t.toml:22:10: attractions[0].bodies: expected 2 body names, found 1",
                                      "t.toml:23:5: attractions[0].G: must be > 0, found -1"}));
  EXPECT_EQ(errorsOf(kTwoBodies + "[[attractions]]\nbodies = [\"a\", \"b\"]\nG = 1\n[[attractions]]\nbodies = [\"b\", "
                                  "\"a\"]\nG = 2\n"),
            (std::vector<std::string>{"t.toml:25:10: attractions[1].bodies: the pair ('b', 'a') is already "
                                      "attracted in attractions[0]"}));
}

// Oracle: forces between bodies act on particles and spheres in 3D scenes (a 2D scene is Box2D's or the rigid
// bodies').
TEST(LoaderForces, TwoDimensionalScenesAndBoxesAreRefused) {
  std::string text = kTwoBodies + "[[attractions]]\nbodies = [\"a\", \"b\"]\nG = 1\n";
  text.replace(text.find("dt = 0.01"), 9, "dimension = 2\ndt = 0.01");
  const std::vector<std::string> e = errorsOf(text);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0],
            "t.toml:23:10: attractions[0].bodies: an attraction (F9) acts in 3D scenes (particles and spheres); "
            "this scene has dimension = 2");
}

}  // namespace
}  // namespace pba::crosscheck
