// SPDX-License-Identifier: MIT
// What the fuzzers found once stays fixed in the builds CI tests (dev and asan), not only in the fuzz build: every
// file of tests/fuzz/regressions/ is read again and must give an InputError or load, never crash or throw anything
// else; and the deep inputs are made here at 200 000 characters, past any stack (the saved 10 kB files overflow
// only ASan's larger frames).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/scene_json.h"
#include "crosscheck/scene/trajectory_csv.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;

// As fuzz_trajectory_csv's first scene: spheres a and b, samples at t = 0, 0.5, 1.
const char* const kTwoSpheres =
    "name = \"two\"\ntitle = \"T\"\nnote = \"N\"\ndt = 0.5\nduration = 1.0\n"
    "[[bodies]]\nname = \"a\"\nshape = \"sphere\"\nradius = 0.5\nmass = 1.0\nposition = [0.0, 5.0, 0.0]\n"
    "[[bodies]]\nname = \"b\"\nshape = \"sphere\"\nradius = 0.5\nmass = 1.0\nposition = [3.0, 5.0, 0.0]\n";

// Loads or throws InputError; anything else escapes and fails the test.
template <class Read>
void readsOrRefuses(const fs::path& file, Read read) {
  SCOPED_TRACE(file.string());
  const std::string text = pba::testing::slurp(file);
  try {
    read(text);
  } catch (const InputError&) {}
}

TEST(FuzzRegressions, SceneLoaderInputsAreRefusedCleanly) {
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(PBA_FUZZ_REGRESSIONS_DIR "/scene_loader")) {
    // As fuzz_scene_loader: what loads is also written as `crosscheck scene --json` prints it (finite numbers only).
    readsOrRefuses(e.path(), [](const std::string& t) {
      std::ostringstream json;
      writeSceneJson(parseSceneText(t, "fuzz.toml").scene, json);
    });
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(FuzzRegressions, TrajectoryCsvInputsAreRefusedCleanly) {
  const pba::Scene scene = parseSceneText(kTwoSpheres, "two.toml").scene;
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(PBA_FUZZ_REGRESSIONS_DIR "/trajectory_csv")) {
    readsOrRefuses(e.path(), [&](const std::string& t) { parseTrajectoryCsv(t, "fuzz.csv", scene, "core"); });
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(FuzzRegressions, DeepExpressionsOfAnySizeAreRefused) {
  for (const std::string& open : {std::string("("), std::string("-")}) {
    std::string expr(100000, open[0]);
    expr += "1";
    if (open == "(") expr += std::string(100000, ')');
    const std::string scene = std::string(kTwoSpheres) +
                              "[[checks]]\nmetric = \"final_velocity\"\nbody = \"a\"\nprofiles = [\"core\"]\n"
                              "expected = \"0\"\ntolerance = \"" +
                              expr + "\"\nwhy = \"w\"\n";
    try {
      parseSceneText(scene, "deep.toml");
      FAIL() << "accepted an expression of " << expr.size() << " characters";
    } catch (const InputError& e) {
      EXPECT_NE(e.messages().front().find("at most 1000 are allowed"), std::string::npos) << e.messages().front();
    }
  }
}
}  // namespace
