// SPDX-License-Identifier: MIT
// The TOML scene loader: every error collected with file:line:col and the key.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// All the errors found in one input, each "file:line:col: key: message"; exit code 4.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

/// How a scene file spells a shape, a broad phase and a point force's frame ("sphere", "grid", "world"), from the
/// loader's own lists of them: `crosscheck scene --json` prints these.
std::string shapeKeyword(Shape shape);
std::string broadPhaseKeyword(BroadPhaseKind kind);
std::string frameKeyword(ForceFrame frame);

/// The text of a scene file, read as loadSceneFile() reads it (a regular file of at most 16 MiB); throws InputError
/// "<path>:1:1: (file): cannot read: ..." otherwise.
std::string readSceneText(const std::string& path);
/// Parses and validates a scene file; throws InputError listing every problem found.
SceneFile loadSceneFile(const std::string& path);
/// Same, from text (`path` only names it in messages).
SceneFile parseSceneText(const std::string& text, const std::string& path);

}  // namespace pba::crosscheck
