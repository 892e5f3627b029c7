// SPDX-License-Identifier: MIT
// Reading a trajectory written by someone else's solver (`crosscheck verify`): a strict CSV reader.
#pragma once
#include <string>
#include <vector>

#include "core/api/scene.h"
#include "crosscheck/metrics/trajectory.h"

namespace pba::crosscheck {

/// The columns a trajectory CSV may have; `t`, `body`, `x`, `y` are required, the rest default as documented in
/// docs/verify.md: z 0; velocities from the positions, v_k = (x_k − x_{k−1}) / dt, and
/// the scene's initial velocity at t = 0; angle and omega 0 (required for boxes and polygons).
const char* const kTrajectoryColumns = "t, body, x, y, z, vx, vy, vz, angle, omega, step";

/// A state column written with too few significant digits to read back the solver's doubles: found when at least 30
/// of its distinct values are inexact decimals (0.1, not 0.25) and none has more than `digits` (fewer than 16).
struct ShortColumn {
  std::string column;   ///< x, y, z, vx, vy, vz, angle or omega
  int digits = 0;       ///< the most significant digits of any of its values
  double rounding = 0;  ///< the most rounding can have moved a value: half a unit of the last digit at the largest
  int line = 0;         ///< where that largest value is (1-based line and column)
  int at = 0;
  std::string text;  ///< as written
  /// For a velocity the file does not give (vx, vy, vz from the positions, (x_k - x_{k-1}) / dt): the position column
  /// it comes from, whose rounding it carries twice over dt. Empty for a column of the file.
  std::string from;
};

/// Reads `path` as the trajectory of `scene`: one row per body at every step t = k dt from 0 to the scene's
/// duration, sorted by time; `body` is a body name or its 0-based index. Every problem is reported as
/// "path:line:col: column: message" in an InputError (loader.h), all at once (up to 20). A state value may be nan or
/// inf, and the file may end after a step where a value is one of those or beyond 1e12: the run diverged there
/// (runner.h's stopAtDivergence judges it). `shortColumns`, if given, gets the columns written with too few digits.
Trajectory readTrajectoryCsv(const std::string& path, const Scene& scene, const std::string& profile,
                             std::vector<ShortColumn>* shortColumns = nullptr);
/// Same, from text (`path` only names it in messages).
Trajectory parseTrajectoryCsv(const std::string& text, const std::string& path, const Scene& scene,
                              const std::string& profile, std::vector<ShortColumn>* shortColumns = nullptr);

}  // namespace pba::crosscheck
