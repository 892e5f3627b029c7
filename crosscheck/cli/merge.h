// SPDX-License-Identifier: MIT
// `run --shard K/N` and `crosscheck merge` (docs/cli.md, "Shards"): a shard's report folder is the report of its
// scenes plus shard.json and shard/ (the scene files and their results); merge rebuilds the whole run's results
// from them and writes the report the unsharded run would have written, byte for byte.
#pragma once
#include <string>
#include <vector>

#include "crosscheck/report/report.h"
#include "crosscheck/scene/scene_file.h"
#include "crosscheck/workers/shard.h"

namespace pba::crosscheck {

/// A shard of a run: the whole selection and the options that change the report or the exit code.
struct ShardRun {
  ShardSpec spec;
  std::vector<SceneFile> selection;     ///< every scene of the run, in run order
  std::vector<std::string> sceneTexts;  ///< the text of each scene file, as `selection`
  std::vector<std::string> engines;     ///< --engine
  int skipCode = 0;                     ///< --skip-code
};

/// The shard, its scene files read again for their text before anything runs (InputError if one cannot be).
ShardRun makeShardRun(ShardSpec spec, const std::vector<SceneFile>& selection, const std::vector<std::string>& engines,
                      int skipCode);

/// The scenes of shard `spec` of `selection` (casesOfShard() over the scene names, costs sceneCost()), in run order.
std::vector<SceneFile> shardScenes(const std::vector<SceneFile>& selection, ShardSpec spec);

/// What a shard adds to its report folder for merge: shard.json (shardRecordJson()), and per scene of it
/// shard/<scene>.toml (its scene file's text) and shard/<scene>.cbor (its result, encodeResult()).
std::vector<ExtraFile> shardFiles(const ShardRun& run, const std::vector<SceneResult>& results,
                                  std::size_t internalErrors);

/// The arguments of `merge`: the shard folders and the report folder.
struct MergeArgs {
  std::vector<std::string> shards;
  std::string out = "reports";
};

/// `crosscheck merge --out OUT DIR...`: checks every folder (bad input, exit 4, naming it: not a shard's report
/// folder, shards of different runs, one twice, one missing), writes the whole run's report in OUT under the rules
/// of `run --out`, prints what `run` would have printed and returns its exit code.
int runMerge(const MergeArgs& args);

}  // namespace pba::crosscheck
