// SPDX-License-Identifier: MIT
// Finding and loading the suite: scene names and paths to scene files.
#pragma once
#include <string>
#include <vector>

#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// The suite's scene files in `scenesDir`, sorted by name.
std::vector<std::string> suiteFiles(const std::string& scenesDir);
/// Loads the targets (names in scenesDir, or paths ending in .toml; empty = the whole suite). Every error of
/// every file is collected into one InputError.
std::vector<SceneFile> loadSuite(const std::vector<std::string>& targets, const std::string& scenesDir);

}  // namespace pba::crosscheck
