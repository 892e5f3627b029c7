// SPDX-License-Identifier: MIT
// The report writer: checks.csv, results.json, summary.md, SVG plots, trajectory CSVs (DESIGN.md "Reports").
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/run/runner.h"

namespace pba::crosscheck {

/// Counts for the closing line: per (check, profile), informational rows excluded.
struct Tally {
  int passed = 0, failed = 0, skipped = 0;
};
Tally tally(const std::vector<SceneResult>& results);

/// Writes the whole report into `outDir` atomically: built in a sibling temporary folder, then swapped in,
/// so a failure or an interruption leaves the previous report intact. Throws std::runtime_error.
void writeReport(const std::vector<SceneResult>& results, const std::string& outDir);

/// One cell of the scene × profile matrix (summary.md and index.html): the worst verdict of the profile's checks
/// in the scene and its worst |deviation| / tolerance (1.00 = at the edge of the tolerance).
struct MatrixCell {
  std::string verdict;    ///< pass | fail | info | n/a | not built | diverged | error | ran (no check judged it)
  int passed = 0;         ///< judged rows that passed
  int judged = 0;         ///< rows judged (pass or fail)
  double worst = 0.0;     ///< of the judged rows, or of the info rows when none is judged
  bool diverged = false;  ///< the run diverged (as its divergence_step check predicts, unless verdict is "diverged")
  std::string label() const;  ///< "pass 3 (0.42)", "FAIL 1/3 (2.10)", "info (5.00)", or the verdict alone; ", diverged" added when a judged run diverged
};
MatrixCell matrixCell(const SceneResult& r, const std::string& profile);
/// Each profile that ran (its engine's settings line) or is not built ("not built"), in catalog order.
std::vector<std::pair<std::string, std::string>> profileSettings(const std::vector<SceneResult>& results);
/// The profiles shown in any scene of the report, in catalog order (the matrix's columns).
std::vector<std::string> shownProfiles(const std::vector<SceneResult>& results);

/// The same colour (Okabe–Ito palette, safe for the common colour-vision deficiencies) and dash pattern for a
/// profile in every plot and replay: chosen by its place in the catalog.
const char* profileColour(const std::string& profile);
const char* profileDash(const std::string& profile);

/// index.html: the whole report as one self-contained page (html.cpp): matrix, errata, then per scene its note,
/// a canvas replay of every profile side by side, the plots inline and the checks tables. No network needed.
std::string indexHtml(const std::vector<SceneResult>& results);

/// Fixed formatting of numbers in every report file ("" for NaN).
std::string formatNumber(double v);

/// SVG plots (plots.cpp): heights against time for every profile, and apex heights with the tolerance band.
std::string trajectorySvg(const SceneResult& r);
std::string angleSvg(const SceneResult& r);  ///< theta(t) of every box and polygon; "" when the scene has none
std::string apexSvg(const SceneResult& r);  ///< "" when the scene has no apex_heights check
bool hasApexPlot(const SceneResult& r);     ///< whether apexSvg(r) is non-empty, without drawing it
std::string apexDeviationSvg(const SceneResult& r);  ///< judged profiles only: measured - reference, band ± tolerance

}  // namespace pba::crosscheck
