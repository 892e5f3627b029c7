// SPDX-License-Identifier: MIT
// The runner: every selected profile on a scene, then its checks (measured vs reference vs tolerance).
#pragma once
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "crosscheck/scene_file.h"
#include "crosscheck/trajectory.h"

namespace pba::crosscheck {

/// One line of checks.csv: one item of one check on one profile.
struct Row {
  std::string scene, engine, check, quantity;
  double measured = 0.0, reference = 0.0, deviation = 0.0, tolerance = 0.0;  ///< NaN when not measured
  std::string unit;
  std::string verdict;   ///< pass | fail | info | n/a | error | diverged
  std::string note;      ///< why n/a, the error, or extra detail
  std::size_t checkIndex = 0;
};

/// m, m/s, rad/s: a state with a coordinate of x or v (or omega) beyond this has exploded (diverged).
constexpr double kExplosionBound = 1e12;

/// Runs a profile for scene.stepCount steps; every state is kept. Never throws. A state that becomes non-finite or
/// explodes (kExplosionBound) stops the run: status Diverged, the states up to the step before (sampleCount() is
/// the step k that diverged), and the message "diverged at step k (t = …): …" with the last finite state.
///
/// Test only: when the environment variable CROSSCHECK_TEST_CRASH is `<scene>:<profile>:abort` or
/// `<scene>:<profile>:segv`, that run calls std::abort() or raises SIGSEGV right after the engine's first step (no
/// core dump): a crash inside an engine, which `crosscheck run` isolates in the scene's worker (parallel.h).
Trajectory runProfile(const Scene& scene, const std::string& profile);

/// Runs on demand and remembers them: (profile, dt) → trajectory.
class RunCache {
 public:
  explicit RunCache(const Scene& scene) : scene_(scene) {}
  const Trajectory& get(const std::string& profile);             ///< at the scene's dt
  const Trajectory& get(const std::string& profile, double dt);  ///< duration kept, dt changed
  const Scene& scene() const { return scene_; }
  /// F16: collision passes for the core profiles of later get() calls (0: the scene's own).
  void setCorePasses(int passes) { passes_ = passes; }
  /// Time window of later get() calls: runs end at `until` seconds (0: the scene's duration).
  void setWindow(double until) { until_ = until; }
  /// The scene as later get() calls run it at `dt` (duration cut to the window).
  Scene windowed(double dt) const;
  /// Uses `tr` (a whole run at the scene's dt, e.g. read from a file) as the run of `profile`: get() returns it,
  /// cut to the window; at another dt it is "n/a" (a file has one time step).
  void inject(const std::string& profile, Trajectory tr);

 private:
  Scene scene_;
  int passes_ = 0;
  double until_ = 0.0;
  std::map<std::tuple<std::string, double, int, int>, Trajectory> runs_;
  std::map<std::string, Trajectory> injected_;
};

struct SceneResult {
  SceneFile file;
  std::vector<std::string> profiles;  ///< the profiles shown for this scene, in report order
  std::vector<Trajectory> runs;       ///< same order as profiles, at the scene's dt
  std::vector<Row> rows;
};

/// Runs the scene in `engines` (empty: every profile) plus the references its checks need.
SceneResult runScene(const SceneFile& file, const std::vector<std::string>& engines);

/// Evaluates one check of the scene for each of its profiles in `selected`.
std::vector<Row> evaluateCheck(const SceneFile& file, std::size_t index, RunCache& runs,
                               const std::vector<std::string>& selected);

}  // namespace pba::crosscheck
