// SPDX-License-Identifier: MIT
// `grade --shard K/N` and the merge of its grade folders (docs/cli.md, "Shards"): for grade, a case is a submission,
// so shard K grades its share of them, split as `run --shard` splits scenes (casesOfShard, each submission of cost
// 1); `crosscheck merge` then gathers the shards' report folders and gradebooks into the grade folder the unsharded
// grade would have written.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/scene/scene_file.h"
#include "crosscheck/workers/shard.h"

namespace pba::crosscheck {

/// What kGradeShardRecord holds: the whole grade a shard is part of, and the submissions it graded.
struct GradeShardRecord {
  ShardSpec spec;
  std::string as;                        ///< the profile the submissions are judged as
  std::vector<std::string> scenes;       ///< the scenes graded, in run order
  std::vector<std::string> submissions;  ///< every submission of the whole grade, in the command line's order
  std::set<std::string> graded;          ///< this shard's
};

/// The record of shard `spec` of a grade of `submissions` (their names) on `files` as `as`.
GradeShardRecord gradeShardRecord(ShardSpec spec, const std::vector<SceneFile>& files, const std::string& as,
                                  const std::vector<std::string>& submissions);

/// Writes `record` as kGradeShardRecord in `out` (through a temporary file), or removes the one an earlier grade
/// wrote there when `record` is empty (an unsharded grade).
void writeGradeShardRecord(const std::string& out, const std::optional<GradeShardRecord>& record);

/// Whether `folder` is a grade shard's folder (it holds kGradeShardRecord).
bool isGradeShard(const std::string& folder);

/// `crosscheck merge --out OUT DIR...` on grade shards: checks them (bad input, exit 4, naming the folder: not a grade
/// shard, shards of different grades, one twice, one missing, a gradebook that is not the shard's), copies each
/// submission's report folder into OUT, writes the whole gradebook in the submissions' order, prints grade's lines and
/// returns grade's exit code.
int mergeGradeShards(const std::vector<std::string>& shards, const std::string& out);

}  // namespace pba::crosscheck
