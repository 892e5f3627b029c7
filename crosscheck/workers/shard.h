// SPDX-License-Identifier: MIT
// Shards (`run --shard K/N`, docs/cli.md): a stable split of a run's cases into N parts, and the record a shard
// leaves in its report folder so that `crosscheck merge` can rebuild the whole run's results from the parts.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba::crosscheck {

/// Shard `index` of `count` (both from 1): `--shard 2/4` is {2, 4}.
struct ShardSpec {
  int index = 1;
  int count = 1;
};

/// The most shards a run may be split into: Slurm's default MaxArraySize (1001) allows array indices up to 1000,
/// and a split finer than the cases only adds empty shards.
constexpr int kMaxShards = 1000;

/// `--shard`'s value "K/N", two whole numbers with 1 <= K <= N <= kMaxShards. Throws InputError
/// "(command line):1:1: <flag>: ..." saying what is wrong and what is allowed.
ShardSpec parseShard(const std::string& text, const std::string& flag = "--shard");

/// One case of a run as the split sees it: a name distinct from every other case's, and its estimated cost.
struct ShardCase {
  std::string name;
  std::uint64_t cost = 1;
};

/// The cases of shard `shard.index`: their positions in `cases`, in the order of `cases`. The split depends only
/// on the set of (name, cost), never on the order of `cases`, the machine or -j: the cases, sorted by cost (largest
/// first) then by name, are dealt one at a time to the shard of the least total cost so far (the lowest index on a
/// tie). With equal costs this is a round robin over the sorted names. Every case is in exactly one shard; a shard
/// may be empty when there are fewer cases than shards. The names must be distinct (std::invalid_argument if not).
std::vector<std::size_t> casesOfShard(const std::vector<ShardCase>& cases, ShardSpec shard);

/// A scene's cost estimate for the split: its body states per run, bodies x steps. It is computed from the scene
/// alone, so it is the same on every machine. Measured on the suite (-j 1): box_settle (200 bodies x 3000 steps)
/// 16 s and elastic_gas (500 x 2000) 6.5 s of 27 s, every other scene under 0.4 s (at most 30 000 body states).
std::uint64_t sceneCost(const Scene& scene);

/// A fingerprint of a scene file's text (FNV-1a, 64 bits, in hex): shards of one run hold the same ones.
std::string textFingerprint(const std::string& text);

/// A selected scene as the record names it.
struct ShardScene {
  std::string name;
  std::string fingerprint;  ///< textFingerprint() of its file
  std::uint64_t cost = 1;   ///< sceneCost()
  bool operator==(const ShardScene& o) const {
    return name == o.name && fingerprint == o.fingerprint && cost == o.cost;
  }
};

/// What a shard writes in its report folder as shard.json: the run it is a part of (the selection in run order,
/// the options that change the report or the exit code, the profiles built) and what it holds of it.
struct ShardRecord {
  ShardSpec spec;
  std::vector<ShardScene> selection;            ///< every scene of the whole run, in run order (the report's order)
  std::vector<std::string> engines;             ///< --engine, as given (empty: every profile)
  int skipCode = 0;                             ///< --skip-code
  std::vector<std::string> built;               ///< the profiles this crosscheck has built, in report order
  std::vector<std::string> scenes;              ///< this shard's scenes, in run order
  std::vector<std::string> resultFingerprints;  ///< textFingerprint() of each scene's result file, as `scenes`
  std::size_t internalErrors = 0;               ///< the shard's scenes that were internal errors (run's exit code 3)
};

/// The version of shard.json's fields: a record of another version is refused.
constexpr int kShardRecordVersion = 1;
std::string shardRecordJson(const ShardRecord& record);
/// The record in `text`; throws std::runtime_error saying what is wrong when it is not one of this version, or
/// not one crosscheck could have written (a scene twice, a scene of the shard outside the selection).
ShardRecord parseShardRecord(const std::string& text);

}  // namespace pba::crosscheck
