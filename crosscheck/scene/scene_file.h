// SPDX-License-Identifier: MIT
// A scene file as the harness sees it: the physics (pba::Scene) plus its checks.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba::crosscheck {

/// Where a value came from in its file: 1-based line and column.
struct SourcePos {
  int line = 0;
  int column = 0;
};

/// How a check judges: agree within the tolerance, or differ by more than it.
enum class CheckMode { Agree, Differ };

/// One [[checks]] entry of a scene file (docs/scenes.md).
struct CheckSpec {
  std::string metric;                 ///< one of metricNames() (metrics/metric_registry.h)
  std::string body;                   ///< body name the metric is taken on (empty for scene-wide metrics)
  int count = 0;                      ///< how many items (apexes, impacts); 0 = metric's default
  std::vector<std::string> profiles;  ///< profiles judged
  std::vector<std::string> info;      ///< profiles reported, not judged (verdict `info`)
  std::string reference;              ///< a profile name; empty when `expected` is used
  std::string expected;               ///< expression giving the reference value (when no profile)
  std::string offset;                 ///< trajectory: expected signed deviation along gravity (m)
  std::string tolerance;              ///< expression (named quantities) or a number
  std::string why;                    ///< reason for the tolerance, printed in the report
  CheckMode mode = CheckMode::Agree;
  std::vector<double> dts;              ///< convergence_order: the time steps of the sweep (s)
  std::vector<int> passes;              ///< F16: core collision pass counts to run the check at (empty: the scene's)
  std::vector<std::string> quantities;  ///< items of the metric to judge, by label (empty: all)
  double until = 0.0;                   ///< s: the check looks at the runs up to this time only (0: whole run)
  SourcePos pos;                        ///< of the [[checks]] table, for error messages
  SourcePos expectedAt, offsetAt, toleranceAt;  ///< of those values, for the messages of checkExpressions
};

/// A parsed, validated scene file.
struct SceneFile {
  std::string path;  ///< as given
  Scene scene;
  std::vector<CheckSpec> checks;
};

}  // namespace pba::crosscheck
