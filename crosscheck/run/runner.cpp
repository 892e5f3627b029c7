// SPDX-License-Identifier: MIT
// Runs profiles on scenes; divergence and engine errors become statuses, never crashes of the suite.
#include "crosscheck/run/runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <exception>

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/run/reference_invariants.h"

namespace pba::crosscheck {
namespace {
bool finite(const BodyState& s) {
  return s.position.allFinite() && s.velocity.allFinite() && std::isfinite(s.angle) && std::isfinite(s.angularVelocity);
}

std::string vec(const Vec3& v) {
  return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
}

// "diverged at step k (t = …): body 'b' became non-finite; its last finite state (step k - 1): x = …, v = …".
std::string divergence(const Scene& scene, int k, const std::vector<BodyState>& now, const Trajectory& tr) {
  std::size_t b = 0;
  while (b + 1 < now.size() && !isDivergedState(now[b])) ++b;
  std::string s = "diverged at step " + std::to_string(k) + " (t = " + formatNumber(k * scene.timeStep) +
                  " s): body '" + scene.bodies[b].name + "' " +
                  (finite(now[b]) ? "left the bounds (a coordinate of x or v beyond 1e12)" : "became non-finite");
  if (tr.sampleCount() == 0) return s + " at its first state";
  const BodyState& last = tr.at(tr.sampleCount() - 1, b);
  s += "; its last finite state (step " + std::to_string(k - 1) + "): x = " + vec(last.position) +
       " m, v = " + vec(last.velocity) + " m/s";
  if (isRigid2D(scene.bodies[b]))
    s += ", theta = " + formatNumber(last.angle) + " rad, omega = " + formatNumber(last.angularVelocity) + " rad/s";
  return s;
}

// An engine stepped the scene (whatever came of it): not a profile that is not built or cannot express it.
bool ran(const Trajectory& tr) { return tr.status != RunStatus::NotBuilt && tr.status != RunStatus::NotApplicable; }

}  // namespace

// CROSSCHECK_TEST_CRASH (runner.h): a crash of this run, as if inside the engine's step (or of the harness itself,
// when `profile` is "harness").
void testCrashHook(const Scene& scene, const std::string& profile) {
  const char* hook = std::getenv("CROSSCHECK_TEST_CRASH");
  if (!hook) return;
  const std::string h = hook, run = scene.name + ":" + profile + ":";
  if (h != run + "abort" && h != run + "segv") return;
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
  if (h == run + "abort") std::abort();
  std::signal(SIGSEGV, SIG_DFL);
  std::raise(SIGSEGV);
}

Trajectory runProfile(const Scene& scene, const std::string& profile, const std::function<void(int)>& stepping) {
  const auto started = std::chrono::steady_clock::now();
  Trajectory tr = runEngine(scene, makeEngine(profile), profile, stepping);
  tr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return tr;
}

Trajectory runEngine(const Scene& scene, std::unique_ptr<Engine> engine, const std::string& profile,
                     const std::function<void(int)>& stepping) {
  Trajectory tr;
  tr.profile = profile;
  tr.dt = scene.timeStep;
  tr.bodyCount = scene.bodies.size();
  if (!engine) {
    tr.status = RunStatus::NotBuilt;
    tr.message = "not built (its engine was not found or not enabled when configuring: docs/profiles.md)";
    return tr;
  }
  tr.settings = engine->settings();
  if (!engine->supports(scene, &tr.message)) {
    tr.status = RunStatus::NotApplicable;
    return tr;
  }
  try {
    if (stepping) stepping(0);
    engine->load(scene);
    tr.states.reserve((static_cast<std::size_t>(scene.stepCount) + 1) * tr.bodyCount);
    for (int k = 0; k <= scene.stepCount; ++k) {
      if (k > 0 && stepping) stepping(k);
      if (k > 0) engine->step();
      if (k == 1) testCrashHook(scene, profile);
      const std::vector<BodyState> s = engine->state();
      // A state past kExplosionBound has exploded: no scene of the course goes that far (1e12 m is 7 astronomical
      // units), and an engine fed such numbers may overflow its broad phase or assert before it reaches a non-finite.
      if (std::any_of(s.begin(), s.end(), isDivergedState)) {
        tr.status = RunStatus::Diverged;  // the states kept are steps 0 .. k-1: sampleCount() is k
        tr.message = divergence(scene, k, s, tr);
        return tr;
      }
      tr.states.insert(tr.states.end(), s.begin(), s.end());
    }
  } catch (const std::exception& e) {
    tr.status = RunStatus::Error;
    tr.message = std::string("engine error: ") + e.what();
  }
  markBrokenReference(scene, tr);
  return tr;
}

void stopAtDivergence(const Scene& scene, Trajectory& tr) {
  if (!tr.ok()) return;
  for (std::size_t k = 0; k < tr.sampleCount(); ++k) {
    const auto first = tr.states.begin() + static_cast<std::ptrdiff_t>(k * tr.bodyCount);
    const std::vector<BodyState> now(first, first + static_cast<std::ptrdiff_t>(tr.bodyCount));
    if (std::none_of(now.begin(), now.end(), isDivergedState)) continue;
    tr.states.erase(first, tr.states.end());  // the states kept are samples 0 .. k-1, as an engine's run
    tr.status = RunStatus::Diverged;
    tr.message = divergence(scene, static_cast<int>(k), now, tr);
    return;
  }
}

const Trajectory& RunCache::get(const std::string& profile) { return get(profile, scene_.timeStep); }

Scene RunCache::windowed(double dt) const {
  Scene s = scene_;
  const double duration = until_ > 0.0 ? std::min(until_, scene_.duration()) : scene_.duration();
  s.timeStep = dt;
  s.stepCount =
      dt == scene_.timeStep && !(until_ > 0.0) ? scene_.stepCount : static_cast<int>(std::llround(duration / dt));
  return s;
}

RunKey RunCache::keyOf(const std::string& profile, double dt) const {
  const bool injected = injected_.count(profile) > 0;
  int passes = isCoreProfile(profile) && !injected ? passes_ : 0;
  if (passes == scene_.core.collisionPasses) passes = 0;  // F16: the scene's own count is the run without a sweep
  return {profile, dt, passes, windowed(dt).stepCount};
}

Scene RunCache::sceneOf(const RunKey& key) const {
  Scene s = scene_;
  s.timeStep = key.dt;
  s.stepCount = key.steps;
  if (key.passes > 0) s.core.collisionPasses = key.passes;
  return s;
}

Trajectory RunCache::release(const std::string& profile) {
  get(profile);
  const RunKey key = keyOf(profile, scene_.timeStep);
  const auto found = runs_.find(std::make_tuple(key.profile, key.dt, key.passes, key.steps));
  Trajectory tr = std::move(found->second);
  runs_.erase(found);
  return tr;
}

void RunCache::preload(const RunKey& key, Trajectory tr) {
  if (ran(tr)) seconds_[key.profile] += tr.seconds;
  runs_[std::make_tuple(key.profile, key.dt, key.passes, key.steps)] = std::move(tr);
}

void RunCache::inject(const std::string& profile, Trajectory tr) {
  stopAtDivergence(scene_, tr);  // judged by the rule of an engine's run
  injected_[profile] = std::move(tr);
  for (auto it = runs_.begin(); it != runs_.end();)
    it = std::get<0>(it->first) == profile ? runs_.erase(it) : std::next(it);
}

const Trajectory& RunCache::get(const std::string& profile, double dt) {
  const RunKey key = keyOf(profile, dt);
  const auto found = runs_.find(std::make_tuple(key.profile, key.dt, key.passes, key.steps));
  if (found != runs_.end()) return found->second;
  const auto injected = injected_.find(profile);
  Trajectory tr = injected != injected_.end() ? injectedRun(injected->second, key) : run(sceneOf(key), key);
  if (injected == injected_.end() && ran(tr)) seconds_[key.profile] += tr.seconds;
  return runs_.emplace(std::make_tuple(key.profile, key.dt, key.passes, key.steps), std::move(tr)).first->second;
}

// A run read from a file, cut to the window of `key`; at another time step it is n/a.
Trajectory RunCache::injectedRun(const Trajectory& whole, const RunKey& key) const {
  Trajectory tr = whole;
  if (key.dt != scene_.timeStep) {
    tr.states.clear();
    tr.status = RunStatus::NotApplicable;
    tr.message = "a trajectory read from a file has one time step; this check runs the scene at other time steps";
    return tr;
  }
  tr.states.resize(std::min(tr.states.size(), (static_cast<std::size_t>(key.steps) + 1) * tr.bodyCount));
  // A run that diverged after the window's end is, in the window, a run that did not (as an engine's would be).
  if (tr.status == RunStatus::Diverged && static_cast<std::size_t>(key.steps) < whole.sampleCount())
    tr.status = RunStatus::Ok, tr.message.clear();
  markBrokenReference(sceneOf(key), tr);
  return tr;
}

Trajectory RunCache::run(const Scene& s, const RunKey& key) const {
  if (!watch_) return runProfile(s, key.profile);
  const auto crashed = watch_->crashed.find(key);
  if (crashed != watch_->crashed.end()) {  // it killed an earlier worker: the same run would crash this one too
    Trajectory tr;
    tr.profile = key.profile;
    tr.dt = s.timeStep;
    tr.bodyCount = s.bodies.size();
    if (const std::unique_ptr<Engine> engine = makeEngine(key.profile)) tr.settings = engine->settings();
    tr.status = RunStatus::Error;
    tr.message = crashed->second;
    return tr;
  }
  if (watch_->starting) watch_->starting(key);
  Trajectory tr = runProfile(s, key.profile, watch_->stepping);
  if (watch_->finished) watch_->finished();
  return tr;
}

}  // namespace pba::crosscheck
