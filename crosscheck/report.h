// SPDX-License-Identifier: MIT
// The report writer: checks.csv, results.json, summary.md, SVG plots, trajectory CSVs (DESIGN.md "Reports").
#pragma once
#include <string>
#include <vector>

#include "crosscheck/runner.h"

namespace pba::crosscheck {

/// Counts for the closing line: per (check, profile), informational rows excluded.
struct Tally {
  int passed = 0, failed = 0, skipped = 0;
};
Tally tally(const std::vector<SceneResult>& results);

/// Writes the whole report into `outDir` atomically: built in a sibling temporary folder, then swapped in,
/// so a failure or an interruption leaves the previous report intact. Throws std::runtime_error.
void writeReport(const std::vector<SceneResult>& results, const std::string& outDir);

/// Fixed formatting of numbers in every report file ("" for NaN).
std::string formatNumber(double v);

/// SVG plots (plots.cpp): heights against time for every profile, and apex heights with the tolerance band.
std::string trajectorySvg(const SceneResult& r);
std::string angleSvg(const SceneResult& r);  ///< theta(t) of every box and polygon; "" when the scene has none
std::string apexSvg(const SceneResult& r);  ///< "" when the scene has no apex_heights check
bool hasApexPlot(const SceneResult& r);     ///< whether apexSvg(r) is non-empty, without drawing it
std::string apexDeviationSvg(const SceneResult& r);  ///< judged profiles only: measured - reference, band ± tolerance

}  // namespace pba::crosscheck
