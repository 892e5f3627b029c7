// SPDX-License-Identifier: MIT
// Scene discovery for the CLI, the tests and (later) the benchmarks.
#include "crosscheck/scene/suite.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "crosscheck/scene/loader.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {

std::vector<std::string> suiteFiles(const std::string& scenesDir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scenesDir, ec)) {
    if (entry.path().extension() == ".toml") out.push_back(entry.path().string());
  }
  if (ec) throw InputError({scenesDir + ":1:1: --scenes: cannot read the scenes folder: " + ec.message()});
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
// The same file given twice (`run x x`, or a name and its path) is run once: its rows would only repeat.
std::vector<std::string> distinctFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  std::set<fs::path> seen;
  for (const std::string& p : paths) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(p, ec);
    if (ec || seen.insert(canonical).second) out.push_back(p);
  }
  return out;
}

// Two files of one scene name in a run: the report has one folder and one set of plots per scene name, so the
// second would overwrite the first.
void checkNamesUnique(const std::vector<SceneFile>& files, std::vector<std::string>& errors) {
  std::map<std::string, std::string> pathOf;
  for (const SceneFile& f : files) {
    const auto [found, added] = pathOf.emplace(f.scene.name, f.path);
    if (!added)
      errors.push_back("(command line):1:1: scene: '" + found->second + "' and '" + f.path + "' are both the scene '" +
                       f.scene.name +
                       "'; the report names its files after the scene, so "
                       "one would overwrite the other: run them apart, or rename one (its file and its name)");
  }
}
}  // namespace

std::vector<SceneFile> loadSuite(const std::vector<std::string>& targets, const std::string& scenesDir) {
  std::vector<std::string> paths;
  std::vector<std::string> errors;
  if (targets.empty()) paths = suiteFiles(scenesDir);
  for (const std::string& t : targets) {
    const bool isPath = t.size() > 5 && t.substr(t.size() - 5) == ".toml";
    const std::string path = isPath ? t : (fs::path(scenesDir) / (t + ".toml")).string();
    if (!isPath && !fs::exists(path)) {
      errors.push_back("(command line):1:1: scene: unknown scene '" + t + "'; `crosscheck list` shows the suite");
      continue;
    }
    paths.push_back(path);
  }
  std::vector<SceneFile> files;
  for (const std::string& p : distinctFiles(paths)) {
    try {
      files.push_back(loadSceneFile(p));
    } catch (const InputError& e) {
      errors.insert(errors.end(), e.messages().begin(), e.messages().end());
    }
  }
  checkNamesUnique(files, errors);
  if (!errors.empty()) throw InputError(errors);
  return files;
}

}  // namespace pba::crosscheck
