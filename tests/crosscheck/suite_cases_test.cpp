// SPDX-License-Identifier: MIT
// The suite's ctest cases (tests/suite_tests.cmake, docs/tests.md): one per scene x profile that a check judges, and
// a case whose rows were all n/a is skipped (run --skip-code, ctest's SKIP_RETURN_CODE), never Passed.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "crosscheck/scene/suite.h"
#include "shell.h"

namespace fs = std::filesystem;

namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::shell;

// What the issue asks for, computed from the scene files: every (scene, profile) some check lists in `profiles`.
std::set<std::string> judgedPairsOfTheScenes() {
  std::set<std::string> cases;
  for (const pba::crosscheck::SceneFile& f : pba::crosscheck::loadSuite({}, PBA_SCENES_DIR)) {
    for (const pba::crosscheck::CheckSpec& c : f.checks) {
      for (const std::string& p : c.profiles) cases.insert("suite." + f.scene.name + "." + p);
    }
  }
  return cases;
}

std::string property(const nlohmann::json& test, const std::string& name) {
  for (const nlohmann::json& p : test.value("properties", nlohmann::json::array())) {
    if (p.at("name") == name)
      return p.at("value").is_string() ? p.at("value").get<std::string>() : p.at("value").dump();
  }
  return "";
}

// Oracle: issue 14 item 5: ctest's suite.<scene>.<profile> cases are exactly the judged pairs of the scenes (the old
// registration made every scene x profile a case: 385, of which 171 judged nothing), and each turns "nothing judged"
// into a skip: SKIP_RETURN_CODE 77, and the command passes --skip-code 77.
TEST(SuiteCases, CtestRegistersExactlyTheJudgedPairsAndSkipsWhatJudgesNothing) {
  const fs::path d = freshDir("suite_cases");
  const Result r = shell(d, "'" PBA_CTEST_EXE "' --test-dir '" PBA_TESTS_BINARY_DIR "' -N --show-only=json-v1");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json listing = nlohmann::json::parse(r.out);  // kept: the loop below refers into it
  std::set<std::string> registered;
  for (const nlohmann::json& test : listing.at("tests")) {
    const std::string name = test.at("name");
    if (name.rfind("suite.", 0) != 0 || name == "suite.deterministic") continue;
    registered.insert(name);
    EXPECT_EQ(property(test, "SKIP_RETURN_CODE"), "77") << name;
    const std::string command = test.at("command").dump();
    EXPECT_NE(command.find("\"--skip-code\",\"77\""), std::string::npos) << name << ": " << command;
  }
  const std::set<std::string> judged = judgedPairsOfTheScenes();
  EXPECT_FALSE(judged.empty());
  EXPECT_EQ(registered, judged);
}

const char* const kNotApplicableScene =
    "name = \"na_only\"\ntitle = \"t\"\nnote = \"n\"\ndimension = 3\ndt = 0.01\nduration = 0.1\n"
    "[[bodies]]\nname = \"b\"\nshape = \"sphere\"\nradius = 0.5\nmass = 1.0\nposition = [0, 10, 0]\n"
    "[[checks]]\nmetric = \"trajectory\"\nbody = \"b\"\nprofiles = [\"box2d\"]\n"
    "reference = \"analytic\"\ntolerance = \"1e-6\"\nwhy = \"box2d is 2D: n/a\"\n";

// Oracle: issue 14 item 5, end to end through tests/suite_tests.cmake and ctest: over a scene folder holding a scene
// whose only check judges box2d on a 3D scene (every row n/a) and one whose only check informs, ctest makes one case,
// suite.na_only.box2d, and reports it skipped, not passed.
TEST(SuiteCases, AllNotApplicableCaseIsReportedSkipped) {
  const fs::path d = freshDir("suite_skip");
  fs::create_directories(d / "scenes");
  std::ofstream(d / "scenes" / "na_only.toml") << kNotApplicableScene;
  std::ofstream(d / "scenes" / "info_only.toml")
      << "name = \"info_only\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.01\nduration = 0.1\n"
         "[[bodies]]\nname = \"b\"\nshape = \"particle\"\nmass = 1.0\nposition = [0, 10, 0]\n"
         "[[checks]]\nmetric = \"trajectory\"\nbody = \"b\"\nprofiles = []\ninfo = [\"core\"]\n"
         "reference = \"analytic\"\ntolerance = \"1e-6\"\nwhy = \"informs only\"\n";
  std::ofstream(d / "crosscheck.sh") << "#!/bin/sh\nexec '" PBA_CROSSCHECK_EXE "' --scenes '" << (d / "scenes").string()
                                     << "' \"$@\"\n";
  fs::permissions(d / "crosscheck.sh", fs::perms::owner_all);
  std::ofstream(d / "CTestTestfile.cmake")
      << "set(PBA_CROSSCHECK \"" << (d / "crosscheck.sh").string() << "\")\nset(PBA_SUITE_OUT \""
      << (d / "out").string() << "\")\ninclude(\"" PBA_SOURCE_DIR "/tests/suite_tests.cmake\")\n";
  const Result listed = shell(d, "'" PBA_CTEST_EXE "' --test-dir '" + d.string() + "' -N");
  EXPECT_NE(listed.out.find("suite.na_only.box2d"), std::string::npos) << listed.out;
  EXPECT_NE(listed.out.find("Total Tests: 1\n"), std::string::npos) << listed.out;  // info_only is no case
  const Result r = shell(d, "'" PBA_CTEST_EXE "' --test-dir '" + d.string() + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("suite.na_only.box2d (Skipped)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Passed"), std::string::npos) << r.out;
}

// Oracle: docs/cli.md: a run that judged no row (here the only check names box2d, which cannot run a 3D scene, or is
// not built: n/a either way) exits 0 and says "0 passed", or the --skip-code value; a run that judged a row never
// takes it.
TEST(SuiteCases, NothingJudgedExitsTheSkipCode) {
  const fs::path d = freshDir("nothing_judged");
  std::ofstream(d / "na_only.toml") << kNotApplicableScene;
  const std::string exe = "'" PBA_CROSSCHECK_EXE "' ";
  Result r = shell(d, exe + "run na_only.toml --out rep");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("crosscheck: 0 passed, 0 failed, 1 skipped"), std::string::npos) << r.out;
  r = shell(d, exe + "run na_only.toml --out rep --skip-code 77");
  EXPECT_EQ(r.code, 77) << r.out << r.err;
  EXPECT_EQ(shell(d, exe + "run free_fall --engine core --out rep2 --skip-code 77").code, 0);
}
}  // namespace
