// SPDX-License-Identifier: MIT
// A check of a scene judged on each profile: measured vs reference vs tolerance, one row per item (checks.cpp).
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// One line of checks.csv: one item of one check on one profile.
struct Row {
  std::string scene, engine, check, quantity;
  double measured = 0.0, reference = 0.0, deviation = 0.0, tolerance = 0.0;  ///< NaN when not measured
  std::string unit;
  Verdict verdict = Verdict::Pass;  ///< a row verdict: pass, fail, info, n/a, error, diverged
  std::string note;                 ///< why n/a, the error, or extra detail
  std::size_t checkIndex = 0;
};

/// Evaluates one check of the scene for each of its profiles in `selected`.
std::vector<Row> evaluateCheck(const SceneFile& file, std::size_t index, RunCache& runs,
                               const std::vector<std::string>& selected);

}  // namespace pba::crosscheck
