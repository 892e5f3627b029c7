// SPDX-License-Identifier: MIT
// A scene's runs, then its checks, then the runs reduced to what the report uses (scene_result.h).
#include "crosscheck/checks/scene_result.h"

#include <algorithm>
#include <cmath>

#include "crosscheck/metrics/metrics.h"
#include "crosscheck/profiles/profile_registry.h"

namespace pba::crosscheck {
namespace {
// The replay's budget: numbers of its data for one scene, all profiles together (about 3 characters each once
// delta-encoded in index.html); frames are dropped evenly until the scene fits. A scene of many bodies keeps at
// least kMinFrames frames.
constexpr double kReplayBudget = 24000;
constexpr int kMaxFrames = 600;  // 60 frames per simulated second, up to 10 s
constexpr int kMinFrames = 30;

struct ReplaySampling {
  std::size_t stride = 1, frames = 0;  ///< no frames: no replay
};

bool inReplay(const Scene& sc, const Trajectory& tr) {
  return tr.ok() && tr.sampleCount() > 0 && tr.bodyCount == sc.bodies.size();
}

// One stride for every run in the replay, so that their frames are the same instants.
ReplaySampling replaySampling(const Scene& sc, const std::vector<Trajectory>& runs) {
  ReplaySampling rs;
  std::size_t shown = 0, steps = 0;
  for (const Trajectory& tr : runs) {
    if (!inReplay(sc, tr)) continue;
    steps = shown++ ? std::min(steps, tr.sampleCount() - 1) : tr.sampleCount() - 1;
  }
  if (shown == 0 || sc.bodies.empty()) return rs;
  const double perFrame = static_cast<double>(shown * sc.bodies.size() * (sc.hasRigid2D() ? 3 : 2));
  const int wanted = std::min<int>(kMaxFrames, static_cast<int>(std::ceil(sc.duration() * 60.0)) + 1);
  const int frames = std::max(kMinFrames, std::min(wanted, static_cast<int>(kReplayBudget / perFrame)));
  const double stride = std::ceil(static_cast<double>(steps) / std::max(1, frames - 1));
  rs.stride = std::max<std::size_t>(1, static_cast<std::size_t>(stride));
  rs.frames = steps / rs.stride + 1;
  return rs;
}

SampledStates sampled(const Trajectory& tr, std::size_t every, std::size_t samples) {
  SampledStates s;
  s.every = every;
  s.bodyCount = tr.bodyCount;
  for (std::size_t k = 0; k < samples; ++k)
    for (std::size_t b = 0; b < tr.bodyCount; ++b) s.states.push_back(tr.at(k * every, b));
  return s;
}

// What a curve shows of a body's state.
using Extract = double (*)(const Scene&, const HeightFrame&, const BodyState&);

// The height of the lowest point, or x when there is no gravity.
double heightOrX(const Scene& s, const HeightFrame& f, const BodyState& b) {
  return s.gravity.norm() == 0.0 ? b.position.x() : f.height(b);
}
double angleOf(const Scene&, const HeightFrame&, const BodyState& b) { return b.angle; }

// The curves of a run at about kPlotPoints samples: one per body, or their mean for a many-body scene.
PlotCurves plottedCurves(const Scene& s, const Trajectory& tr, Extract value) {
  PlotCurves p;
  p.every = std::max<std::size_t>(1, tr.sampleCount() / kPlotPoints);
  const bool mean = tr.bodyCount > kMaxPlottedBodies;
  p.curves.resize(mean ? 1 : tr.bodyCount);
  std::vector<HeightFrame> frames;
  for (std::size_t b = 0; b < tr.bodyCount; ++b) frames.push_back(HeightFrame::of(s, b));
  for (std::size_t i = 0; i < tr.sampleCount(); i += p.every) {
    double sum = 0.0;
    for (std::size_t b = 0; b < tr.bodyCount; ++b) {
      const double h = value(s, frames[b], tr.at(i, b));
      if (mean) sum += h;
      else p.curves[b].push_back(h);
    }
    if (mean) p.curves[0].push_back(sum / static_cast<double>(tr.bodyCount));
  }
  return p;
}

// Samples at steps 0, every, … below the run's end.
SampledStates everyNth(const Trajectory& tr, std::size_t every) {
  return sampled(tr, every, (tr.sampleCount() + every - 1) / every);
}
}  // namespace

std::vector<ReportedRun> reportedRuns(const Scene& scene, const std::vector<Trajectory>& runs) {
  const ReplaySampling replay = replaySampling(scene, runs);
  std::vector<ReportedRun> out;
  for (const Trajectory& tr : runs) {
    ReportedRun r;
    r.profile = tr.profile;
    r.status = tr.status;
    r.message = tr.message;
    r.settings = tr.settings;
    r.dt = tr.dt;
    r.bodyCount = tr.bodyCount;
    r.sampleCount = tr.sampleCount();
    r.csv.bodyCount = r.replay.bodyCount = tr.bodyCount;  // no states unless sampled below
    if (tr.ok()) {
      r.csv = everyNth(tr, static_cast<std::size_t>(std::max(scene.sampleEvery, 1)));
      r.heights = plottedCurves(scene, tr, heightOrX);
      if (scene.hasRigid2D()) r.angles = plottedCurves(scene, tr, angleOf);
    }
    if (replay.frames > 0 && inReplay(scene, tr)) r.replay = sampled(tr, replay.stride, replay.frames);
    out.push_back(std::move(r));
  }
  return out;
}

namespace {
SolverColumnRunner& solverColumnRunner() {
  static SolverColumnRunner runner;
  return runner;
}
}  // namespace

void setSolverColumnRunner(SolverColumnRunner runner) { solverColumnRunner() = std::move(runner); }

std::vector<std::string> profilesShownFor(const std::vector<std::string>& engines) {
  std::vector<std::string> shown;
  for (const std::string& p : profileNames()) {
    if (engines.empty() || std::find(engines.begin(), engines.end(), p) != engines.end()) shown.push_back(p);
  }
  return shown;
}

std::vector<RunKey> plannedRuns(const SceneFile& file, const std::vector<std::string>& engines) {
  const std::vector<std::string> shown = profilesShownFor(engines);
  const RunCache cache(file.scene);
  std::vector<RunKey> keys;
  for (const std::string& p : shown) keys.push_back(cache.keyOf(p, file.scene.timeStep));
  for (std::size_t i = 0; i < file.checks.size(); ++i) {
    for (RunKey& key : plannedCheckRuns(file, i, cache, shown)) {
      if (std::find_if(keys.begin(), keys.end(), [&](const RunKey& k) { return !(k < key) && !(key < k); }) ==
          keys.end())
        keys.push_back(std::move(key));
    }
  }
  return keys;
}

SceneResult runScene(const SceneFile& file, const std::vector<std::string>& engines, const RunWatch* watch,
                     PreloadedRuns preloaded) {
  SceneResult r;
  r.file = file;
  r.profiles = profilesShownFor(engines);
  RunCache cache(file.scene, watch);
  for (auto& [key, run] : preloaded) cache.preload(key, std::move(run));
  for (const std::string& p : r.profiles) cache.get(p);  // every shown run first, then the checks
  testCrashHook(file.scene, "harness");
  for (std::size_t i = 0; i < file.checks.size(); ++i) {
    std::vector<Row> rows = evaluateCheck(file, i, cache, r.profiles);
    r.rows.insert(r.rows.end(), rows.begin(), rows.end());
  }
  std::vector<Trajectory> runs;  // moved out of the cache, which is not used after this: a run may be 100s of MB
  for (const std::string& p : r.profiles) runs.push_back(cache.release(p));
  if (!solverColumns().empty() && solverColumnRunner()) solverColumnRunner()(file, r.profiles, runs, r.rows);
  r.runs = reportedRuns(file.scene, runs);
  r.runSeconds = cache.runSeconds();
  return r;
}

}  // namespace pba::crosscheck
