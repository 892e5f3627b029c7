// SPDX-License-Identifier: MIT
// Shards (docs/cli.md, "Shards"): the split (every case in exactly one shard, whatever the order or -j), --shard's
// bad values, and `merge` of the shards giving the unsharded run's report byte for byte, or refusing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/cli/merge.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/workers/shard.h"
#include "shell.h"

namespace fs = std::filesystem;
using namespace pba::crosscheck;

namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

std::vector<ShardCase> suiteCases() {
  std::vector<ShardCase> cases;
  for (const SceneFile& f : loadSuite({}, PBA_SCENES_DIR)) cases.push_back({f.scene.name, sceneCost(f.scene)});
  return cases;
}

// The names of shard k of n.
std::set<std::string> shardNames(const std::vector<ShardCase>& cases, int k, int n) {
  std::set<std::string> names;
  for (std::size_t i : casesOfShard(cases, {k, n})) names.insert(cases[i].name);
  return names;
}

TEST(ShardSplit, EverySuiteSceneIsInExactlyOneShard) {
  const std::vector<ShardCase> cases = suiteCases();
  ASSERT_GE(cases.size(), 40u);
  for (int n = 1; n <= 5; ++n) {
    std::map<std::string, int> seen;
    for (int k = 1; k <= n; ++k) {
      const std::vector<std::size_t> mine = casesOfShard(cases, {k, n});
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end())) << "a shard keeps the run's order";
      for (std::size_t i : mine) ++seen[cases[i].name];
    }
    EXPECT_EQ(seen.size(), cases.size()) << n;
    for (const auto& [name, times] : seen) EXPECT_EQ(times, 1) << name << " in " << times << " shards of " << n;
  }
}

TEST(ShardSplit, DoesNotDependOnTheOrderOfTheCases) {
  const std::vector<ShardCase> cases = suiteCases();
  std::vector<ShardCase> reversed(cases.rbegin(), cases.rend()), rotated = cases;
  std::rotate(rotated.begin(), rotated.begin() + 7, rotated.end());
  for (int n = 1; n <= 5; ++n) {
    for (int k = 1; k <= n; ++k) {
      EXPECT_EQ(shardNames(reversed, k, n), shardNames(cases, k, n)) << k << "/" << n;
      EXPECT_EQ(shardNames(rotated, k, n), shardNames(cases, k, n)) << k << "/" << n;
    }
  }
}

// The two scenes that take most of the suite's time (box_settle 16 s, elastic_gas 6.5 s of 27 s) never share a
// shard; a round robin over the sorted names put them both in shard 2 of 5.
TEST(ShardSplit, TheTwoCostliestScenesAreInDifferentShards) {
  const std::vector<ShardCase> cases = suiteCases();
  for (int n = 2; n <= 5; ++n) {
    for (int k = 1; k <= n; ++k) {
      const std::set<std::string> names = shardNames(cases, k, n);
      EXPECT_FALSE(names.count("box_settle") && names.count("elastic_gas")) << k << "/" << n;
    }
  }
}

TEST(ShardSplit, EqualCostsAreARoundRobinOverTheSortedNames) {
  const std::vector<ShardCase> cases = {{"d"}, {"b"}, {"e"}, {"a"}, {"c"}};
  EXPECT_EQ(shardNames(cases, 1, 2), (std::set<std::string>{"a", "c", "e"}));
  EXPECT_EQ(shardNames(cases, 2, 2), (std::set<std::string>{"b", "d"}));
  EXPECT_TRUE(shardNames(cases, 7, 7).empty()) << "more shards than cases: the last ones are empty";
  EXPECT_THROW(casesOfShard({{"a"}, {"a", 5}}, {1, 2}), std::invalid_argument);
}

TEST(ShardSplit, ParsesKOfN) {
  EXPECT_EQ(parseShard("2/4").index, 2);
  EXPECT_EQ(parseShard("2/4").count, 4);
  EXPECT_EQ(parseShard("1000/1000").index, 1000);
  const std::map<std::string, std::string> bad = {{"0/4", "K must be 1 to N"},
                                                  {"5/4", "K must be 1 to N"},
                                                  {"1/0", "N, the number of shards, must be 1"},
                                                  {"1/1001", "must be 1 to 1000"},
                                                  {"1/99999999999", "1 to 1000"},
                                                  {"two/4", "must be K/N"},
                                                  {"1", "must be K/N"},
                                                  {"1/2/3", "must be K/N"},
                                                  {"-1/4", "must be K/N"},
                                                  {"", "must be K/N"},
                                                  {"1/4 ", "must be K/N"},
                                                  {"+1/4", "must be K/N"}};
  for (const auto& [text, message] : bad) {
    try {
      parseShard(text);
      ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.messages().front().rfind("(command line):1:1: --shard: ", 0), 0u) << e.what();
      EXPECT_NE(e.messages().front().find(message), std::string::npos) << text << ": " << e.what();
    }
  }
}

Result crosscheck(const fs::path& dir, const std::string& args) {
  return pba::testing::shell(dir, "'" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' " + args);
}

// Every file under `a` and under `b` (the marker included), relative; and those whose bytes differ.
void expectSameFolders(const fs::path& a, const fs::path& b) {
  std::set<std::string> filesA, filesB;
  for (const auto& e : fs::recursive_directory_iterator(a))
    if (e.is_regular_file()) filesA.insert(e.path().lexically_relative(a).string());
  for (const auto& e : fs::recursive_directory_iterator(b))
    if (e.is_regular_file()) filesB.insert(e.path().lexically_relative(b).string());
  EXPECT_EQ(filesA, filesB);
  EXPECT_GT(filesA.size(), 10u);
  for (const std::string& f : filesA) {
    if (!filesB.count(f)) continue;
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs";
  }
}

// A scene whose one check fails (as in cli_test): the merged run must exit 1 as the unsharded one does.
void writeFailingScene(const fs::path& dir) {
  std::ofstream(dir / "wrong.toml")
      << "name = \"wrong\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.01\nduration = 1.0\n"
         "[[bodies]]\nname = \"b\"\nshape = \"particle\"\nmass = 1.0\nposition = [0, 10, 0]\n"
         "[[checks]]\nmetric = \"trajectory\"\nbody = \"b\"\nprofiles = [\"core\"]\n"
         "reference = \"analytic\"\ntolerance = \"1e-6\"\nwhy = \"F4 is not exact: must fail\"\n";
}

const char* const kSelection = "free_fall head_on spring_pair torque wrong.toml";
const char* const kReversed = "wrong.toml torque spring_pair head_on free_fall";

// Issue 15's acceptance: --shard 1/3, 2/3, 3/3 and merge give the unsharded report, every file byte for byte, and
// the same stdout and exit code.
TEST(Shards, MergeGivesTheUnshardedReportByteForByte) {
  const fs::path d = freshDir("shards_merge");
  writeFailingScene(d);
  const Result whole = crosscheck(d, std::string("run ") + kSelection + " --out whole -j 2");
  ASSERT_EQ(whole.code, 1) << whole.out << whole.err;
  for (int k = 1; k <= 3; ++k) {
    const std::string jobs = k == 2 ? " -j 1 --in-process" : " -j 2";
    const Result r = crosscheck(d, std::string("run ") + kSelection + " --shard " + std::to_string(k) + "/3 --out s" +
                                       std::to_string(k) + jobs);
    EXPECT_TRUE(r.code == 0 || r.code == 1) << r.out << r.err;
    EXPECT_TRUE(fs::exists(d / ("s" + std::to_string(k)) / "shard.json"));
  }
  const Result merged = crosscheck(d, "merge s3 s1 s2 --out merged");
  EXPECT_EQ(merged.code, whole.code) << merged.out << merged.err;
  EXPECT_EQ(merged.out, whole.out);
  expectSameFolders(d / "whole", d / "merged");
  fs::remove_all(d);
}

// The shard sets do not depend on -j or on the order the scenes were given in.
TEST(Shards, ShardSetsDoNotDependOnJobsOrArgumentOrder) {
  const fs::path d = freshDir("shards_order");
  writeFailingScene(d);
  for (int k = 1; k <= 3; ++k) {
    const std::string shard = " --shard " + std::to_string(k) + "/3";
    crosscheck(d, std::string("run ") + kSelection + shard + " --out a -j 1");
    crosscheck(d, std::string("run ") + kReversed + shard + " --out b -j 2");
    const ShardRecord a = parseShardRecord(slurp(d / "a" / "shard.json"));
    const ShardRecord b = parseShardRecord(slurp(d / "b" / "shard.json"));
    EXPECT_EQ(std::set<std::string>(a.scenes.begin(), a.scenes.end()),
              std::set<std::string>(b.scenes.begin(), b.scenes.end()))
        << k;
  }
  fs::remove_all(d);
}

// merge refuses (exit 4, naming the folder, writing nothing) shards that are not every shard of one run once, and
// folders that are not a shard's; a shard's files that were changed; and an --out it may not write.
TEST(Shards, MergeRefusesWhatIsNotEveryShardOfOneRun) {
  const fs::path d = freshDir("shards_refuse");
  const std::string selection = "run free_fall head_on torque";
  for (const char* k : {"1", "2", "3"}) crosscheck(d, selection + " --shard " + k + "/3 --out s" + k);
  crosscheck(d, "run free_fall head_on --shard 1/3 --out other_selection");
  crosscheck(d, "run torque head_on free_fall --shard 1/3 --out other_order");
  crosscheck(d, selection + " --shard 1/3 --engine core --out other_engines");
  crosscheck(d, selection + " --shard 1/2 --out other_count");
  crosscheck(d, selection + " --out unsharded");
  fs::create_directories(d / "user");
  std::ofstream(d / "user" / "notes.txt") << "mine\n";
  fs::copy(d / "s3", d / "changed_scene", fs::copy_options::recursive);
  const std::string scene = parseShardRecord(slurp(d / "s3" / "shard.json")).scenes.front();
  std::ofstream(d / "changed_scene" / "shard" / (scene + ".toml"), std::ios::app) << "# changed\n";
  fs::copy(d / "s3", d / "cut_result", fs::copy_options::recursive);
  fs::resize_file(d / "cut_result" / "shard" / (scene + ".cbor"), 10);
  fs::copy(d / "s3", d / "swapped_result", fs::copy_options::recursive);  // a valid result, of another scene
  const std::string otherScene = parseShardRecord(slurp(d / "s1" / "shard.json")).scenes.front();
  fs::copy_file(d / "s1" / "shard" / (otherScene + ".cbor"), d / "swapped_result" / "shard" / (scene + ".cbor"),
                fs::copy_options::overwrite_existing);
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"s1 s2 s2 s3", "'s2' and 's2' are both shard 2 of 3"},
      {"s1 s3", "shard 2 of 3 is missing"},
      {"s1 s2 s3 other_selection", "'other_selection' comes from another selection"},
      {"other_order s2 s3", "'s2' comes from another selection (other scenes, another order"},
      {"s2 s3 other_engines", "'other_engines' was run with other --engine options than 's2'"},
      {"s1 s2 s3 other_count", "'other_count' is a shard of 2, not of 3"},
      {"s1 s2 s3 unsharded", "'unsharded' is a report, not a shard's: it holds no shard.json"},
      {"s1 s2 s3 user", "'user' is not a report folder crosscheck wrote"},
      {"s1 s2 s3 no_such_folder", "'no_such_folder' does not exist"},
      {"s1 s2 changed_scene",
       "changed_scene/shard/" + scene + ".toml:1:1: (file): is not the scene file the shard ran"},
      {"s1 s2 cut_result", "cut_result/shard/" + scene + ".cbor:1:1: (file): is not a result crosscheck wrote"},
      {"s1 s2 swapped_result", "swapped_result/shard/" + scene +
                                   ".cbor:1:1: (file): is not a result crosscheck wrote: it "
                                   "was changed since the shard ran"}};
  for (const auto& [folders, message] : refused) {
    const Result r = crosscheck(d, "merge " + folders + " --out merged");
    EXPECT_EQ(r.code, 4) << folders << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << folders << ": expected\n" << message << "\ngot\n" << r.err;
    EXPECT_FALSE(fs::exists(d / "merged")) << folders;
  }
  const Result intoShard = crosscheck(d, "merge s1 s2 s3 --out s1");
  EXPECT_EQ(intoShard.code, 4);
  EXPECT_NE(intoShard.err.find("'s1' is also the --out folder"), std::string::npos) << intoShard.err;
  const Result intoUser = crosscheck(d, "merge s1 s2 s3 --out user");
  EXPECT_EQ(intoUser.code, 4);
  EXPECT_NE(intoUser.err.find("(command line):1:1: --out: cannot write the report in 'user'"), std::string::npos);
  EXPECT_EQ(slurp(d / "user" / "notes.txt"), "mine\n");
  EXPECT_TRUE(fs::exists(d / "s1" / "shard.json"));
  EXPECT_EQ(crosscheck(d, "merge s1 s2 s3 --out merged").code, 0) << "the same shards, all of them, do merge";
  fs::remove_all(d);
}

// A shard's internal error (its worker killed outside any engine run, the test hook of runner.h) makes the merge
// exit 3 as the unsharded run does, with the same rows; a shard with no scene (3 shards of 2 scenes) merges too.
TEST(Shards, AnInternalErrorAndAnEmptyShardMergeAsTheUnshardedRun) {
  const fs::path d = freshDir("shards_internal");
  const std::string crash = "CROSSCHECK_TEST_CRASH=free_fall:harness:abort ";
  const std::string exe = "'" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' ";
  const Result whole = pba::testing::shell(d, crash + exe + "run free_fall head_on --out whole -j 2");
  ASSERT_EQ(whole.code, 3) << whole.out << whole.err;
  for (const char* k : {"1", "2", "3"})
    pba::testing::shell(d, crash + exe + "run free_fall head_on --shard " + k + "/3 --out s" + k + " -j 2");
  const Result merged = crosscheck(d, "merge s1 s2 s3 --out merged");
  EXPECT_EQ(merged.code, 3) << merged.out << merged.err;
  EXPECT_EQ(merged.out, whole.out);
  EXPECT_NE(merged.err.find("crosscheck: internal error in 1 scene(s)"), std::string::npos) << merged.err;
  const int empty = parseShardRecord(slurp(d / "s1" / "shard.json")).scenes.empty() +
                    parseShardRecord(slurp(d / "s2" / "shard.json")).scenes.empty() +
                    parseShardRecord(slurp(d / "s3" / "shard.json")).scenes.empty();
  EXPECT_EQ(empty, 1);
  expectSameFolders(d / "whole", d / "merged");
  fs::remove_all(d);
}
}  // namespace
