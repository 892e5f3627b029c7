// SPDX-License-Identifier: MIT
// A run written as a student's trajectory CSV, for the tests of `crosscheck verify`.
#pragma once
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "crosscheck/metrics/trajectory.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::testing {

/// Writes `run` as a student's CSV: every step, every column, with `digits` significant digits (17 round-trips).
inline void writeStudentCsv(const crosscheck::Trajectory& run, const Scene& scene, const std::filesystem::path& path,
                            int digits = 17) {
  std::ofstream f(path);
  f << "t,body,x,y,z,vx,vy,vz,angle,omega\n";
  char b[512];
  for (std::size_t k = 0; k < run.sampleCount(); ++k)
    for (std::size_t i = 0; i < run.bodyCount; ++i) {
      const BodyState& s = run.at(k, i);
      std::snprintf(b, sizeof b, "%.17g,%s,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g\n", run.time(k),
                    scene.bodies[i].name.c_str(), digits, s.position.x(), digits, s.position.y(), digits,
                    s.position.z(), digits, s.velocity.x(), digits, s.velocity.y(), digits, s.velocity.z(), digits,
                    s.angle, digits, s.angularVelocity);
      f << b;
    }
}

}  // namespace pba::testing
