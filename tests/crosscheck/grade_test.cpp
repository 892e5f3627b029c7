// SPDX-License-Identifier: MIT
// `crosscheck grade` (docs/solver-protocol.md, "grade"): submissions as folders with an executable `solve`, a report
// folder each and one gradebook; here the submissions replay trajectories written beforehand (core's, and core with
// a classic mistake), so the gradebook's verdicts are known.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/workers/solver_process.h"
#include "shell.h"
#include "student_csv.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;

// A submission that prints, for the scene whose JSON it is given, the run of `model` written beforehand; exit 3
// (not supported) for any other scene.
void replayingSubmission(const fs::path& folder, const std::string& model, const std::vector<std::string>& scenes) {
  fs::create_directories(folder);
  std::ofstream(folder / "solve") << "#!/bin/sh\n"
                                     "d=$(dirname \"$0\")\n"
                                     "name=$(sed -n 's/^  \"name\": \"\\([^\"]*\\)\",$/\\1/p' \"$1\" | head -n 1)\n"
                                     "[ -f \"$d/$name.csv\" ] || { echo \"no trajectory for $name\" >&2; exit 3; }\n"
                                     "cat \"$d/$name.csv\"\n";
  fs::permissions(folder / "solve", fs::perms::owner_all);
  for (const std::string& scene : scenes) {
    const pba::Scene s = loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + scene + ".toml").scene;
    pba::testing::writeStudentCsv(runProfile(s, model), s, folder / (scene + ".csv"));
  }
}

// Where bubblewrap cannot make a sandbox, grade would refuse: the tests then run the submissions unsandboxed.
pba::testing::Result grade(const fs::path& d, const std::string& args) {
  return pba::testing::shell(
      d, std::string(PBA_CROSSCHECK_EXE) + " grade " + args + (sandboxAvailable() ? "" : " --no-sandbox"));
}

// Oracle: the submissions' own models: core passes every check it is judged by, core+angular-sign fails
// box_drop_tilted and is named.
TEST(Grade, AGradebookOfACorrectAndAMistakenSubmission) {
  const fs::path d = pba::testing::freshDir("grade");
  replayingSubmission(d / "alice", "core", {"box_drop_tilted", "bounce_e08"});
  replayingSubmission(d / "bob", "core+angular-sign", {"box_drop_tilted"});
  const auto r = grade(d, "alice bob --scene box_drop_tilted --scene bounce_e08 --scene head_on --out grades -j 2");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const std::string book = pba::testing::slurp(d / "grades" / "gradebook.csv");
  const std::size_t alice = book.find("\nalice,2,");
  ASSERT_NE(alice, std::string::npos) << book;
  const std::string aliceLine = book.substr(alice + 1, book.find('\n', alice + 1) - alice - 1);
  EXPECT_NE(aliceLine.find(",0,0,"), std::string::npos) << aliceLine;  // scenes, passed, then no failure, no error
  EXPECT_NE(book.find("\nbob,1,"), std::string::npos) << book;
  EXPECT_NE(book.find("core+angular-sign"), std::string::npos) << book;
  EXPECT_TRUE(fs::exists(d / "grades" / "alice" / "summary.md"));
  EXPECT_TRUE(fs::exists(d / "grades" / "bob" / "checks.csv"));
  EXPECT_TRUE(fs::exists(d / "grades" / "gradebook.json"));
  // Again into the same folder: what grade wrote may be replaced.
  EXPECT_EQ(grade(d, "alice --scene bounce_e08 --out grades").code, 0);
  fs::remove_all(d);
}

// Oracle: a run of the other scheme (x += v_new dt) claimed as core fails the scheme row, and the gradebook names the
// scheme it is, as verify's scheme line does.
TEST(Grade, TheOtherSchemeIsNamed) {
  const fs::path d = pba::testing::freshDir("grade_scheme");
  replayingSubmission(d / "carol", "core-symplectic", {"bounce_e08"});
  const auto r = grade(d, "carol --scene bounce_e08 --out grades");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const std::string book = pba::testing::slurp(d / "grades" / "gradebook.csv");
  EXPECT_NE(book.find("\ncarol,1,"), std::string::npos) << book;
  EXPECT_NE(book.find(",core-symplectic\n"), std::string::npos) << book;
  fs::remove_all(d);
}

// Oracle: the unsharded grade of the same submissions; merge must give its folder byte for byte, whatever order the
// shards are given in, and refuse a missing shard.
TEST(Grade, ShardsMergeIntoTheUnshardedGrade) {
  const fs::path d = pba::testing::freshDir("grade_shards");
  replayingSubmission(d / "alice", "core", {"bounce_e08"});
  replayingSubmission(d / "bob", "core+no-correction", {"bounce_e08"});
  replayingSubmission(d / "carol", "core-symplectic", {"bounce_e08"});
  const std::string subs = "alice bob carol dave='exit 3' --scene bounce_e08";
  EXPECT_EQ(grade(d, subs + " --out whole").code, 1);
  for (int k = 1; k <= 3; ++k) grade(d, subs + " --shard " + std::to_string(k) + "/3 --out part" + std::to_string(k));
  const std::string merge = std::string(PBA_CROSSCHECK_EXE) + " merge ";
  const auto missing = pba::testing::shell(d, merge + "part1 part3 --out merged");
  EXPECT_EQ(missing.code, 4) << missing.out << missing.err;
  EXPECT_NE(missing.err.find("shard 2/3 is missing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(d / "merged"));
  const auto merged = pba::testing::shell(d, merge + "part3 part1 part2 --out merged");
  EXPECT_EQ(merged.code, 1) << merged.out << merged.err;
  const auto diff = pba::testing::shell(d, "diff -r whole merged");
  EXPECT_EQ(diff.code, 0) << diff.out << diff.err;
  fs::remove_all(d);
}

TEST(Grade, BadInputRunsNothingAndKeepsTheTeachersFiles) {
  const fs::path d = pba::testing::freshDir("grade_bad");
  replayingSubmission(d / "alice", "core", {"bounce_e08"});
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "notes.txt") << "mine\n";
  const auto foreign = grade(d, "alice --scene bounce_e08 --out mine");
  EXPECT_EQ(foreign.code, 4);
  EXPECT_NE(foreign.err.find("'mine' holds 'notes.txt', which grade did not write"), std::string::npos) << foreign.err;
  EXPECT_EQ(pba::testing::slurp(d / "mine" / "notes.txt"), "mine\n");
  fs::create_directories(d / "empty");
  const auto noEntry = grade(d, "empty --scene bounce_e08 --out g");
  EXPECT_EQ(noEntry.code, 4);
  EXPECT_NE(noEntry.err.find("has no executable 'solve'"), std::string::npos) << noEntry.err;
  EXPECT_EQ(grade(d, "alice alice --scene bounce_e08 --out g").code, 4);
  EXPECT_FALSE(fs::exists(d / "g"));
  fs::remove_all(d);
}

}  // namespace
