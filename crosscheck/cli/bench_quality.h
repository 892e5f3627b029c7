// SPDX-License-Identifier: MIT
// How good a benchmark pile is at the end of a phase, from its final state alone (the same function for every
// engine, with its own exact neighbour search, never an engine's contacts): deepest overlap, kinetic energy, height.
#pragma once
#include <vector>

#include "core/api/engine.h"
#include "core/api/scene.h"

namespace pba::crosscheck {

struct PileQuality {
  /// m: the largest penetration depth over every pair of bodies and every body against every plane, 0 when nothing
  /// overlaps. Spheres: r_i + r_j - |x_i - x_j| and r - n·(x - p); boxes: the SAT depth (the least overlap of
  /// their projections on the four face normals) and the deepest corner behind a plane.
  double deepestOverlap = 0.0;
  double kineticEnergyPerBody = 0.0;  ///< J: mean over the bodies of m v²/2 + I_z ω²/2 (spheres: m v²/2)
  double meanHeight = 0.0;            ///< m: mean height of the centres above the first plane (the floor)
  double topHeight = 0.0;             ///< m: highest point of any body above the floor (sphere top, box corner)
};

/// The quality of `scene`'s bodies at `state` (scene order). The neighbour search is a uniform grid of cells twice
/// the largest bounding radius, so every overlapping pair is found.
PileQuality pileQuality(const Scene& scene, const std::vector<BodyState>& state);

/// m: the SAT penetration depth of two 2D boxes (centre, half sizes, angle), or 0 if they do not overlap.
double boxBoxDepth(const Vec2& centerA, const Vec2& halfA, double angleA, const Vec2& centerB, const Vec2& halfB,
                   double angleB);

}  // namespace pba::crosscheck
