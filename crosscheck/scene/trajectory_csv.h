// SPDX-License-Identifier: MIT
// Reading a trajectory written by someone else's solver (`crosscheck verify`): a strict CSV reader.
#pragma once
#include <string>

#include "core/api/scene.h"
#include "crosscheck/metrics/trajectory.h"

namespace pba::crosscheck {

/// The columns a trajectory CSV may have; `t`, `body`, `x`, `y` are required, the rest default as documented in
/// docs/verify.md: z 0; velocities from the positions, v_k = (x_k − x_{k−1}) / dt, and
/// the scene's initial velocity at t = 0; angle and omega 0 (required for boxes and polygons).
const char* const kTrajectoryColumns = "t, body, x, y, z, vx, vy, vz, angle, omega, step";

/// Reads `path` as the trajectory of `scene`: one row per body at every step t = k dt from 0 to the scene's
/// duration, sorted by time; `body` is a body name or its 0-based index. Every problem is reported as
/// "path:line:col: column: message" in an InputError (loader.h), all at once (up to 20).
Trajectory readTrajectoryCsv(const std::string& path, const Scene& scene, const std::string& profile);
/// Same, from text (`path` only names it in messages).
Trajectory parseTrajectoryCsv(const std::string& text, const std::string& path, const Scene& scene,
                              const std::string& profile);

}  // namespace pba::crosscheck
