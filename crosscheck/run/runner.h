// SPDX-License-Identifier: MIT
// The runner: a profile's engine run on a scene, and the runs of one scene that its checks ask for.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "crosscheck/metrics/trajectory.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// One engine run of a scene, as RunCache tells them apart: the profile, the time step, core's collision passes
/// (0: the scene's own) and the number of steps.
struct RunKey {
  std::string profile;
  double dt = 0.0;
  int passes = 0;
  int steps = 0;
  bool operator<(const RunKey& o) const {
    return std::tie(profile, dt, passes, steps) < std::tie(o.profile, o.dt, o.passes, o.steps);
  }
};

/// Crash isolation inside a worker (parallel.h). RunCache notes each engine run before it starts and its step as it
/// goes, so that the parent of a worker killed by a signal knows which run it was in; a run that killed an earlier
/// worker of the scene is in `crashed` and is not run again: its trajectory is an Error with that message.
struct RunWatch {
  std::function<void(const RunKey&)> starting;  ///< before an engine run
  std::function<void(int)> stepping;            ///< before step k of it (0: loading and the initial state)
  std::function<void()> finished;               ///< after it
  std::map<RunKey, std::string> crashed;        ///< runs that crashed, with the message their trajectory gets
};

/// Runs a profile for scene.stepCount steps; every state is kept. Never throws. A state that becomes non-finite or
/// explodes (kExplosionBound) stops the run: status Diverged, the states up to the step before (sampleCount() is
/// the step k that diverged), and the message "diverged at step k (t = …): …" with the last finite state.
///
/// Test only: when the environment variable CROSSCHECK_TEST_CRASH is `<scene>:<profile>:abort` or
/// `<scene>:<profile>:segv`, that run calls std::abort() or raises SIGSEGV right after the engine's first step (no
/// core dump): a crash inside an engine, which `crosscheck run` isolates to that run (parallel.h). With
/// `<scene>:harness:abort` (or segv) runScene() crashes after the scene's runs, outside any engine run.
/// `stepping`, if given, is called before each step k (0: loading and the initial state).
Trajectory runProfile(const Scene& scene, const std::string& profile, const std::function<void(int)>& stepping = {});
/// runProfile() with an engine made by the caller (nullptr: not built); `name` is the run's profile.
Trajectory runEngine(const Scene& scene, std::unique_ptr<Engine> engine, const std::string& name,
                     const std::function<void(int)>& stepping = {});
/// The same rule for a run that did not come from an engine (a trajectory read from a file): at the first sample where
/// a body's state is diverged (isDivergedState), the run becomes Diverged there, with runProfile()'s message and the
/// states before it. A run that is not Ok, or has no such sample, is left as it is.
void stopAtDivergence(const Scene& scene, Trajectory& tr);
/// The test hook of CROSSCHECK_TEST_CRASH: crashes here when it names this scene and `profile` ("harness": the
/// scene's harness, outside any engine run; runScene() calls it after the runs).
void testCrashHook(const Scene& scene, const std::string& profile);

/// Runs on demand and remembers them: (profile, dt) → trajectory.
class RunCache {
 public:
  explicit RunCache(const Scene& scene, const RunWatch* watch = nullptr) : scene_(scene), watch_(watch) {}
  const Trajectory& get(const std::string& profile);             ///< at the scene's dt
  const Trajectory& get(const std::string& profile, double dt);  ///< duration kept, dt changed
  const Scene& scene() const { return scene_; }
  /// F16: collision passes for the core profiles of later get() calls (0: the scene's own).
  void setCorePasses(int passes) { passes_ = passes; }
  /// Time window of later get() calls: runs end at `until` seconds (0: the scene's duration).
  void setWindow(double until) { until_ = until; }
  /// The scene as later get() calls run it at `dt` (duration cut to the window).
  Scene windowed(double dt) const;
  /// The run that get(profile, dt) would use now (its window and core passes): a core profile at the scene's own
  /// number of passes is the run at passes 0, the same run.
  RunKey keyOf(const std::string& profile, double dt) const;
  /// The scene that run `key` steps: the scene's, at key.dt for key.steps steps, with key.passes core passes if > 0.
  Scene sceneOf(const RunKey& key) const;
  /// Uses `tr` as run `key`: a runProfile() of sceneOf(key) made in another process (a worker that ran it ahead of
  /// the scene, parallel.h). get() returns it as the run it would have made itself, bit for bit the same.
  void preload(const RunKey& key, Trajectory tr);
  /// The run get(profile) returns, moved out of the cache (which then makes it again if asked).
  Trajectory release(const std::string& profile);
  /// Uses `tr` (a whole run at the scene's dt, e.g. read from a file) as the run of `profile`: get() returns it,
  /// cut to the window; at another dt it is "n/a" (a file has one time step). It is judged by the divergence rule of
  /// an engine's run (stopAtDivergence).
  void inject(const std::string& profile, Trajectory tr);
  /// Per profile that stepped the scene, the wall time of every run this cache made or was given by preload(),
  /// references and runs at other time steps or passes included (what `run` prints of where its time went).
  const std::map<std::string, double>& runSeconds() const { return seconds_; }

 private:
  Trajectory run(const Scene& s, const RunKey& key) const;  ///< runProfile() under the watch, if any
  Trajectory injectedRun(const Trajectory& whole, const RunKey& key) const;

  Scene scene_;
  const RunWatch* watch_ = nullptr;
  int passes_ = 0;
  double until_ = 0.0;
  std::map<std::tuple<std::string, double, int, int>, Trajectory> runs_;
  std::map<std::string, Trajectory> injected_;
  std::map<std::string, double> seconds_;
};

}  // namespace pba::crosscheck
