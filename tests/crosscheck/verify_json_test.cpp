// SPDX-License-Identifier: MIT
// `crosscheck verify --json` (docs/verify.md, "JSON"): one JSON object that says what the text says, for scripts.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "shell.h"
#include "student_csv.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;
using Json = nlohmann::json;

struct Graded {
  pba::testing::Result text, json;
};

// verify of `model`'s run of `scene` (written as a student's CSV), as text and as JSON.
Graded verifyBoth(const std::string& scene, const std::string& model, const std::string& as = "core") {
  const fs::path d = pba::testing::freshDir("verify_json");
  const pba::Scene s = loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + scene + ".toml").scene;
  pba::testing::writeStudentCsv(runProfile(s, model), s, d / "mine.csv");
  const std::string command =
      std::string(PBA_CROSSCHECK_EXE) + " verify --scene " + scene + " --trajectory mine.csv --as " + as;
  Graded g{pba::testing::shell(d, command), pba::testing::shell(d, command + " --json")};
  fs::remove_all(d);
  return g;
}

// The closing line of the text output ("verify: 3 passed, 1 failed, 0 n/a...").
std::string closingLine(const std::string& text) {
  const std::size_t at = text.rfind("verify: ");
  return text.substr(at, text.find('\n', at) - at);
}

// Oracle: the text output of the same run (its closing line, its exit code, its hint and reading lines).
TEST(VerifyJson, SaysWhatTheTextSays) {
  const std::pair<const char*, const char*> runs[] = {
      {"bounce_e08", "core"}, {"bounce_e08", "core+no-correction"}, {"box_drop_flat", "core~deepest-vertex"}};
  for (const auto& [scene, model] : runs) {
    const Graded g = verifyBoth(scene, model);
    const Json j = Json::parse(g.json.out);  // throws (fails the test) unless it is one JSON document
    EXPECT_EQ(g.json.code, g.text.code) << scene << " " << model;
    EXPECT_EQ(j["exit_code"], g.text.code);
    EXPECT_EQ(j["closing"], closingLine(g.text.out));
    EXPECT_EQ(j["scene"], scene);
    EXPECT_EQ(j["schema_version"], 1);
    int passed = 0, failed = 0;
    for (const Json& c : j["checks"]) {
      if (!c["judged"] || !c["graded_from_file"]) continue;
      c["failed"] ? ++failed : ++passed;
      if (c["failed"]) {
        EXPECT_NE(g.text.out.find(c["hint"].get<std::string>()), std::string::npos);
      }
      for (const Json& r : c["rows"]) EXPECT_TRUE(r["measured"].is_number() || r["measured"].is_null());
    }
    EXPECT_EQ(j["passed"], passed);
    EXPECT_EQ(j["failed"], failed);
    EXPECT_EQ(j["reading"].is_null(), g.text.out.find("\nreading: ") == std::string::npos) << g.text.out;
  }
}

TEST(VerifyJson, NamesTheMistakeAndTheReading) {
  const Graded mistake = verifyBoth("bounce_e08", "core+no-correction");
  const Json j = Json::parse(mistake.json.out);
  EXPECT_EQ(j["exit_code"], 1);
  bool named = false;
  for (const Json& c : j["checks"])
    if (c["failed"]) named = named || c["hint"].get<std::string>().find("no position correction") != std::string::npos;
  EXPECT_TRUE(named) << mistake.json.out;
  const Json literal = Json::parse(verifyBoth("box_drop_flat", "core~deepest-vertex").json.out);
  EXPECT_EQ(literal["exit_code"], 0);
  EXPECT_EQ(literal["reading"]["follows"], "core~deepest-vertex");
}

// Bad input stays bad input: exit 4, the message on stderr, nothing on stdout.
TEST(VerifyJson, BadInputPrintsNoJson) {
  const fs::path d = pba::testing::freshDir("verify_json_bad");
  const pba::testing::Result r = pba::testing::shell(
      d, std::string(PBA_CROSSCHECK_EXE) + " verify --scene bounce_e08 --trajectory missing.csv --json");
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("missing.csv"), std::string::npos) << r.err;
  fs::remove_all(d);
}

}  // namespace
