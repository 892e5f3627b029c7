// SPDX-License-Identifier: MIT
// The report writer: checks.csv, results.json, summary.md, index.html, SVG plots, trajectory CSVs (docs/report.md);
// summary.h, plots.h and html.h front the files it writes.
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// Counts for the closing line: per (check, profile), informational rows excluded.
struct Tally {
  int passed = 0, failed = 0, skipped = 0;
};
Tally tally(const std::vector<SceneResult>& results);

/// A file a report folder holds besides the report's own: its path in the folder and its bytes.
struct ExtraFile {
  std::string path, bytes;
};

/// Writes the whole report into `outDir` atomically: built in a sibling temporary folder, then swapped in,
/// so a failure or an interruption leaves the previous report intact. Throws std::runtime_error. `extra` files are
/// written with it, listed in its marker like the others (a shard's record for merge).
void writeReport(const std::vector<SceneResult>& results, const std::string& outDir,
                 const std::vector<ExtraFile>& extra = {});

}  // namespace pba::crosscheck
