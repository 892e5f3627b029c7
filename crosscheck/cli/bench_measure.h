// SPDX-License-Identifier: MIT
// `crosscheck bench`'s measurements (internal to bench): each (engine, N, passes) timed in a child process of its
// own, with its peak memory and the quality of its piles at the end of each phase.
#pragma once
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/api/engine.h"
#include "core/api/scene.h"
#include "crosscheck/cli/bench_quality.h"

namespace pba::crosscheck {

/// The suffix of a bench engine whose walls are static boxes (adapters' WallShape::Boxes): "bullet:boxwalls".
inline const std::string kBoxWallsSuffix = ":boxwalls";

/// The adapters that can build walls as boxes (those built), as profile names.
std::vector<std::string> boxWallEngines();

/// The engine of a bench name: "core:grid" is core-symplectic with a grid broad phase and `passes` collision passes
/// (F16; other engines ignore it), "bullet:boxwalls" Bullet's textbook profile with the walls as boxes, others by
/// profile. nullptr if not built.
std::unique_ptr<Engine> benchEngine(const std::string& name, Scene& scene, int passes);

struct PhaseFigures {
  double nsPerBodyStep = NAN;
  PileQuality quality;  ///< at the end of the phase's measured steps
};
struct RunFigures {
  PhaseFigures active, settled;
  double bytesPerBody = NAN;  ///< peak resident memory of the child, net of building the scenes
  int passes = 1;             ///< core's collision passes (F16)
  bool measured = false;
};

/// The scene of a phase at a size: settled (true) or active.
using PhaseScene = std::function<Scene(bool settled)>;

/// kB: the peak resident memory of a child that only builds both scenes (what every run's memory is net of).
long sceneOnlyPeakKb(const PhaseScene& scene);

/// `engine` on both phases of `scene` in a child process: `steps` timed steps each (after one warm-up step), the
/// child's peak memory per body of `bodies`, and each pile's quality (computed after its engine is freed).
RunFigures measureInChild(const std::string& engine, const PhaseScene& scene, int bodies, int steps, int passes,
                          long baseKb);

}  // namespace pba::crosscheck
