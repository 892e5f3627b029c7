// SPDX-License-Identifier: MIT
// A scene's result: every selected profile run on it, reduced to what the report shows of each run, then each of
// its checks (what a worker sends the parent and the report is written from).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "crosscheck/checks/checks.h"
#include "crosscheck/metrics/trajectory.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// A run's states at steps 0, every, 2·every, … (step-major, bodyCount states each).
struct SampledStates {
  std::size_t every = 1;
  std::size_t bodyCount = 0;
  std::vector<BodyState> states;

  std::size_t count() const { return bodyCount ? states.size() / bodyCount : 0; }
  const BodyState& at(std::size_t sample, std::size_t body) const { return states[sample * bodyCount + body]; }
  std::size_t step(std::size_t sample) const { return sample * every; }
};

/// A plot's curves of a run at steps 0, every, 2·every, …: one per body, or their mean for a scene of more than
/// kMaxPlottedBodies bodies.
struct PlotCurves {
  std::size_t every = 1;
  std::vector<std::vector<double>> curves;  ///< per curve, per sample
};

/// What the report uses of a run: its outcome, its states sampled for the trajectory CSV and the replay, and its
/// plots' curves. A run's every state stays in the process that ran it (a worker), where the checks used them.
struct ReportedRun {
  std::string profile;
  RunStatus status = RunStatus::Ok;
  std::string message;   ///< as Trajectory::message
  std::string settings;  ///< the engine's settings line
  double dt = 0.0;       ///< s
  std::size_t bodyCount = 0;
  std::size_t sampleCount = 0;  ///< states per body the run had: steps + 1 if it ran to the end
  SampledStates csv;     ///< every scene.sampleEvery steps, for trajectories/<scene>/<profile>.csv; empty unless ok()
  PlotCurves heights;    ///< each body's lowest point's height, or x in a scene without gravity; empty unless ok()
  PlotCurves angles;     ///< each body's angle, in a scene of 2D rigid bodies (the angle plot); empty unless ok()
  SampledStates replay;  ///< the replay's frames (replaySampling()); empty when the run is not in the replay

  bool ok() const { return status == RunStatus::Ok; }
  double time(std::size_t step) const { return static_cast<double>(step) * dt; }
};

/// Samples of a run a plot's curve has at most (one more when the run's length is not a multiple).
constexpr std::size_t kPlotPoints = 400;
/// Bodies a plot draws one curve each for; above this, one curve per run: their mean.
constexpr std::size_t kMaxPlottedBodies = 8;

struct SceneResult {
  SceneFile file;
  std::vector<std::string> profiles;  ///< the profiles shown for this scene, in report order
  std::vector<ReportedRun> runs;      ///< same order as profiles
  std::vector<Row> rows;
  std::map<std::string, double> runSeconds;  ///< RunCache::runSeconds(): printed by `run`, not in the report
};

/// What adds the solver columns (solverColumns() of the profile registry) to a scene: their names to `profiles`, their
/// runs to `runs` and their rows to `rows`. Set by the command line, which knows how to run and grade a program;
/// runScene() calls it after the profiles' checks when there is a solver column (a forked worker inherits it).
using SolverColumnRunner = std::function<void(const SceneFile& file, std::vector<std::string>& profiles,
                                              std::vector<Trajectory>& runs, std::vector<Row>& rows)>;
void setSolverColumnRunner(SolverColumnRunner runner);

/// The profiles a scene shows for `engines` (empty: every profile), in report order.
std::vector<std::string> profilesShownFor(const std::vector<std::string>& engines);

/// The engine runs runScene() will ask for, as far as they can be told without running (each listed once): every
/// shown profile's run, then those of the checks (plannedCheckRuns()).
std::vector<RunKey> plannedRuns(const SceneFile& file, const std::vector<std::string>& engines);

/// Runs made ahead of runScene(), elsewhere (RunCache::preload()).
using PreloadedRuns = std::vector<std::pair<RunKey, Trajectory>>;

/// Runs the scene in `engines` (empty: every profile) plus the references its checks need; its engine runs under
/// `watch` if given (RunWatch), except the `preloaded` ones. The runs come back as reportedRuns() of them.
SceneResult runScene(const SceneFile& file, const std::vector<std::string>& engines, const RunWatch* watch = nullptr,
                     PreloadedRuns preloaded = {});

/// The scene's runs as the report uses them: outcome, settings and the three samplings. The replay's frames depend
/// on every run of the scene (how many are in it, the shortest of them), hence one call for all of them.
std::vector<ReportedRun> reportedRuns(const Scene& scene, const std::vector<Trajectory>& runs);

}  // namespace pba::crosscheck
