// SPDX-License-Identifier: MIT
// A scene's runs, then its checks (scene_result.h).
#include "crosscheck/checks/scene_result.h"

#include <algorithm>

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/names.h"

namespace pba::crosscheck {

SceneResult runScene(const SceneFile& file, const std::vector<std::string>& engines, const RunWatch* watch) {
  SceneResult r;
  r.file = file;
  for (const std::string& p : profileNames()) {
    if (engines.empty() || std::find(engines.begin(), engines.end(), p) != engines.end()) r.profiles.push_back(p);
  }
  RunCache cache(file.scene, watch);
  for (const std::string& p : r.profiles) r.runs.push_back(cache.get(p));
  testCrashHook(file.scene, "harness");
  for (std::size_t i = 0; i < file.checks.size(); ++i) {
    std::vector<Row> rows = evaluateCheck(file, i, cache, r.profiles);
    r.rows.insert(r.rows.end(), rows.begin(), rows.end());
  }
  return r;
}

}  // namespace pba::crosscheck
