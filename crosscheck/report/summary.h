// SPDX-License-Identifier: MIT
// summary.md (summary.cpp), and the scene × profile matrix it shares with index.html.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/checks/verdict.h"

namespace pba::crosscheck {

/// One cell of the scene × profile matrix (summary.md and index.html): the worst verdict of the profile's checks
/// in the scene and its worst |deviation| / tolerance (1.00 = at the edge of the tolerance).
struct MatrixCell {
  Verdict verdict = Verdict::Ran;  ///< any Verdict; ran: the profile ran, no check judged it
  int passed = 0;                  ///< judged rows that passed
  int judged = 0;                  ///< rows judged (pass or fail)
  double worst = 0.0;              ///< of the judged rows, or of the info rows when none is judged
  bool diverged = false;  ///< the run diverged (as its divergence_step check predicts, unless verdict is "diverged")
  std::string label() const;  ///< "pass 3 (0.42)", "FAIL 1/3 (2.10)", "info (5.00)", or the verdict alone; ", diverged"
                              ///< added when a judged run diverged
};
MatrixCell matrixCell(const SceneResult& r, const std::string& profile);
/// Each profile that ran (its engine's settings line) or is not built ("not built"), in catalog order.
std::vector<std::pair<std::string, std::string>> profileSettings(const std::vector<SceneResult>& results);
/// The profiles shown in any scene of the report, in catalog order (the matrix's columns).
std::vector<std::string> shownProfiles(const std::vector<SceneResult>& results);

/// A use as the report prints it, to 3 significant digits ("0.372", "7.92e-05", "inf"; "" for NaN).
std::string formatUse(double use);
/// The sentence under a check's heading: its use over the judged rows (how close to the tolerance; for a differ check,
/// how far past it), and over the informational rows (their departure, not judged), e.g. "Use: 0.372 (judged); 3.1
/// (informational, not judged)."; for a judged agree check below kLowUse, that the reason is in its why.
std::string checkUseSentence(const SceneResult& r, std::size_t check);

/// summary.md: the counts, the profiles and their settings, the matrix, the errata, then per scene its note and
/// its checks.
std::string summaryMarkdown(const std::vector<SceneResult>& results);

}  // namespace pba::crosscheck
