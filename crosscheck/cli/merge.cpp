// SPDX-License-Identifier: MIT
// Shards and their merge (merge.h).
#include "crosscheck/cli/merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "crosscheck/cli/run_end.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/scene/input_file.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/workers/result_message.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {

namespace {
const char* const kRecordFile = "shard.json";
constexpr std::uintmax_t kMaxRecordBytes = 16u << 20;  // a selection of 10^5 scenes takes about 10 MB

std::string sceneFileOf(const std::string& scene) { return "shard/" + scene + ".toml"; }
std::string resultFileOf(const std::string& scene) { return "shard/" + scene + ".cbor"; }

std::vector<std::string> builtProfiles() {
  std::vector<std::string> built;
  for (const std::string& p : profileNames())
    if (profileBuilt(p)) built.push_back(p);
  return built;
}

std::vector<ShardCase> shardCases(const std::vector<ShardScene>& selection) {
  std::vector<ShardCase> cases;
  for (const ShardScene& s : selection) cases.push_back({s.name, s.cost});
  return cases;
}

std::string problemOf(const std::string& folder, const std::string& what) {
  return "(command line):1:1: shards: '" + folder + "' " + what;
}

/// A shard folder as merge read it.
struct ReadShard {
  std::string folder;
  ShardRecord record;
  std::set<std::string> files;  ///< as its marker lists them
};

// The shard in `folder`, or a problem naming it: no such folder, not a report crosscheck wrote, a report without
// shard.json, the
// --out folder itself, or a record that does not read.
std::optional<ReadShard> readShard(const std::string& folder, const fs::path& out, std::vector<std::string>& problems) {
  const std::optional<std::set<std::string>> files = reportFolderFiles(folder);
  std::error_code ec;
  if (!fs::exists(folder, ec)) {
    problems.push_back(problemOf(folder, "does not exist"));
  } else if (!files) {
    problems.push_back(problemOf(
        folder, std::string("is not a report folder crosscheck wrote (no ") + kReportMarker + " of its own in it)"));
  } else if (!files->count(kRecordFile)) {
    problems.push_back(problemOf(folder, std::string("is a report, not a shard's: it holds no ") + kRecordFile +
                                             " (it was written by `run` without --shard)"));
  } else if (fs::equivalent(folder, out, ec)) {
    problems.push_back(problemOf(folder, "is also the --out folder: merge the shards into another folder"));
  } else {
    const InputFile f = readInputFile((fs::path(folder) / kRecordFile).string(), kMaxRecordBytes);
    try {
      if (!f.problem.empty()) throw std::runtime_error(f.problem);
      return ReadShard{folder, parseShardRecord(f.text), *files};
    } catch (const std::runtime_error& e) {
      problems.push_back(problemOf(folder, std::string("holds a ") + kRecordFile + " that does not read: " + e.what()));
    }
  }
  return std::nullopt;
}

// What makes shard `s` not a part of the same run as `first`, or "".
std::string otherRun(const ShardRecord& s, const ShardRecord& first) {
  if (s.spec.count != first.spec.count)
    return "is a shard of " + std::to_string(s.spec.count) + ", not of " + std::to_string(first.spec.count);
  if (s.selection != first.selection)
    return "comes from another selection (other scenes, another order of them, or other scene files)";
  if (s.engines != first.engines) return "was run with other --engine options";
  if (s.skipCode != first.skipCode) return "was run with another --skip-code";
  if (s.built != first.built) return "was run by a crosscheck with other profiles built";
  return "";
}

// Every shard of one run, each once, each holding the scenes the split gives it; else every problem found.
void checkShardsAgree(const std::vector<ReadShard>& shards, std::vector<std::string>& problems) {
  const ReadShard& first = shards.front();
  std::map<int, std::string> folderOf;
  for (const ReadShard& s : shards) {
    const std::string other = otherRun(s.record, first.record);
    if (!other.empty()) {
      problems.push_back(problemOf(s.folder, other + " than '" + first.folder + "': the shards must be of one run"));
      continue;
    }
    const auto [found, added] = folderOf.emplace(s.record.spec.index, s.folder);
    if (!added)
      problems.push_back(problemOf(s.folder, "and '" + found->second + "' are both shard " +
                                                 std::to_string(s.record.spec.index) + " of " +
                                                 std::to_string(s.record.spec.count)));
    std::vector<std::string> expected;
    for (std::size_t i : casesOfShard(shardCases(s.record.selection), s.record.spec))
      expected.push_back(s.record.selection[i].name);
    if (expected != s.record.scenes)
      problems.push_back(problemOf(s.folder, "does not hold the scenes of its shard (" + std::string(kRecordFile) +
                                                 " was changed, or written by another crosscheck)"));
  }
  if (!problems.empty()) return;
  for (int k = 1; k <= first.record.spec.count; ++k)
    if (!folderOf.count(k))
      problems.push_back("(command line):1:1: shards: shard " + std::to_string(k) + " of " +
                         std::to_string(first.record.spec.count) + " is missing: give every shard's folder");
  if (first.record.built != builtProfiles())
    problems.push_back(problemOf(first.folder,
                                 "was run by a crosscheck with other profiles built than this one: "
                                 "merge with the crosscheck that ran the shards"));
}

// The result of `scene` as shard `s` wrote it: its scene file (which must be the one the selection names) and its
// result message.
SceneResult shardResult(const ReadShard& s, const ShardScene& scene, const std::string& resultFingerprint) {
  const std::string sceneFile = sceneFileOf(scene.name), resultFile = resultFileOf(scene.name);
  for (const std::string& f : {sceneFile, resultFile})
    if (!s.files.count(f)) throw InputError({problemOf(s.folder, "lacks " + f + ", which its shard.json promises")});
  const std::string scenePath = (fs::path(s.folder) / sceneFile).string();
  const std::string resultPath = (fs::path(s.folder) / resultFile).string();
  if (textFingerprint(readSceneText(scenePath)) != scene.fingerprint)
    throw InputError({scenePath + ":1:1: (file): is not the scene file the shard ran (it was changed since)"});
  const SceneFile file = loadSceneFile(scenePath);
  const InputFile bytes = readInputFile(resultPath, kMaxResultMessageBytes);
  try {
    if (!bytes.problem.empty()) throw std::runtime_error(bytes.problem);
    if (textFingerprint(bytes.text) != resultFingerprint)
      throw std::runtime_error("it was changed since the shard ran");
    return decodeResult(bytes.text, file);
  } catch (const std::runtime_error& e) {
    throw InputError({resultPath + ":1:1: (file): is not a result crosscheck wrote: " + e.what()});
  }
}
}  // namespace

std::vector<SceneFile> shardScenes(const std::vector<SceneFile>& selection, ShardSpec spec) {
  std::vector<ShardCase> cases;
  for (const SceneFile& f : selection) cases.push_back({f.scene.name, sceneCost(f.scene)});
  std::vector<SceneFile> mine;
  for (std::size_t i : casesOfShard(cases, spec)) mine.push_back(selection[i]);
  return mine;
}

ShardRun makeShardRun(ShardSpec spec, const std::vector<SceneFile>& selection, const std::vector<std::string>& engines,
                      int skipCode) {
  ShardRun run{spec, selection, {}, engines, skipCode};
  for (const SceneFile& f : selection) run.sceneTexts.push_back(readSceneText(f.path));
  return run;
}

std::vector<ExtraFile> shardFiles(const ShardRun& run, const std::vector<SceneResult>& results,
                                  std::size_t internalErrors) {
  ShardRecord record;
  record.spec = run.spec;
  record.engines = run.engines;
  record.skipCode = run.skipCode;
  record.built = builtProfiles();
  record.internalErrors = internalErrors;
  std::set<std::string> mine;
  for (const SceneResult& r : results) mine.insert(r.file.scene.name);
  std::vector<ExtraFile> files;
  for (std::size_t i = 0; i < run.selection.size(); ++i) {
    const SceneFile& f = run.selection[i];
    record.selection.push_back({f.scene.name, textFingerprint(run.sceneTexts[i]), sceneCost(f.scene)});
    if (mine.count(f.scene.name)) files.push_back({sceneFileOf(f.scene.name), run.sceneTexts[i]});
  }
  for (const SceneResult& r : results) {
    files.push_back({resultFileOf(r.file.scene.name), encodeResult(r)});
    record.scenes.push_back(r.file.scene.name);
    record.resultFingerprints.push_back(textFingerprint(files.back().bytes));
  }
  files.push_back({kRecordFile, shardRecordJson(record)});
  return files;
}

int runMerge(const MergeArgs& args) {
  checkOutputFolder(args.out);
  std::vector<std::string> problems;
  std::vector<ReadShard> shards;
  for (const std::string& folder : args.shards)
    if (std::optional<ReadShard> s = readShard(folder, fs::absolute(args.out), problems)) shards.push_back(*s);
  if (problems.empty()) checkShardsAgree(shards, problems);
  if (!problems.empty()) throw InputError(problems);
  std::map<std::string, std::pair<const ReadShard*, std::string>>
      shardOf;  // scene: its shard, its result's fingerprint
  std::size_t internalErrors = 0;
  for (const ReadShard& s : shards) {
    for (std::size_t i = 0; i < s.record.scenes.size(); ++i)
      shardOf[s.record.scenes[i]] = {&s, s.record.resultFingerprints[i]};
    internalErrors += s.record.internalErrors;
  }
  std::vector<SceneResult> results;
  for (const ShardScene& scene : shards.front().record.selection) {
    const auto& [shard, fingerprint] = shardOf.at(scene.name);
    results.push_back(shardResult(*shard, scene, fingerprint));
  }
  removeLeftovers(args.out);
  for (const SceneResult& r : results) printFailures(r);
  writeReport(results, args.out);
  return closeRun(results, internalErrors, shards.front().record.skipCode);
}

}  // namespace pba::crosscheck
