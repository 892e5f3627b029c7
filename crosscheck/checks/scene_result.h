// SPDX-License-Identifier: MIT
// A scene's result: every selected profile run on it, then each of its checks (what a worker sends the parent and
// the report is written from).
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/checks.h"
#include "crosscheck/metrics/trajectory.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

struct SceneResult {
  SceneFile file;
  std::vector<std::string> profiles;  ///< the profiles shown for this scene, in report order
  std::vector<Trajectory> runs;       ///< same order as profiles, at the scene's dt
  std::vector<Row> rows;
};

/// Runs the scene in `engines` (empty: every profile) plus the references its checks need; its engine runs under
/// `watch` if given (RunWatch).
SceneResult runScene(const SceneFile& file, const std::vector<std::string>& engines, const RunWatch* watch = nullptr);

}  // namespace pba::crosscheck
