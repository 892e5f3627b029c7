// SPDX-License-Identifier: MIT
// summary.md (summary.cpp), and the scene × profile matrix it shares with index.html.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/checks/verdict.h"

namespace pba::crosscheck {

/// How far an informational row departs from its reference (departure(), also summary.md's "Largest departure"):
/// in % of the reference, (measured - reference) / |reference|, where the reference is farther from 0 than the
/// tolerance; otherwise (a reference of 0, or 1e-16, within the tolerance of 0) a percentage means nothing and the
/// absolute deviation is given, with its unit.
struct Departure {
  bool percent = false;
  double value = 0.0;        ///< %, or the deviation in `unit`
  std::string unit;          ///< "" for a dimensionless deviation (unit "1")
  std::string text() const;  ///< "-67.3 %", "+0.672 rad/s", "+8.96e-16"
};
Departure departure(const Row& row);
/// Of `rows` (each with a measured value), the one that departs most: the largest use, |deviation| / tolerance,
/// which compares items of different units and scales; nullptr when none has a use.
const Row* largestDeparture(const std::vector<const Row*>& rows);
/// "apex_1 -4.30936623 m (-67.3 %)": the row's deviation, then its departure() when that is a percentage.
std::string departureSentence(const Row& row);

/// " Largest departure: apex_1 -4.31 m (-67.3 %)." for the informational rows of `profile` in check `check` (the
/// largestDeparture() of those with a deviation), "" when none has one.
std::string largestDepartureOf(const SceneResult& r, std::size_t check, const std::string& profile);

/// One cell of the scene × profile matrix (summary.md and index.html): the worst verdict of the profile's checks
/// in the scene and its worst |deviation| / tolerance (1.00 = at the edge of the tolerance); for an informational
/// cell its largest departure instead; for a profile no check judges but some take as their reference (the
/// analytic oracle), what it was the reference of.
struct MatrixCell {
  Verdict verdict = Verdict::Ran;  ///< any Verdict; ran: the profile ran, no check judged it
  int passed = 0;                  ///< judged rows that passed
  int judged = 0;                  ///< rows judged (pass or fail)
  double worst = 0.0;              ///< of the judged rows, or of the info rows when none is judged
  bool diverged = false;  ///< the run diverged (as its divergence_step check predicts, unless verdict is "diverged")
  const Row* departing = nullptr;                ///< an info cell's largestDeparture() over its rows (of agree checks)
  int referenceChecks = 0;                       ///< checks with judged rows whose reference is this profile
  int referencePassed = 0, referenceJudged = 0;  ///< their judged rows (of other profiles): passed, in all
  double referenceUntil = 0.0;  ///< s: the latest window of those checks when every one has one (0: a whole run)
  /// No check judges the profile (ran or n/a) but some take it as their reference: the label says so.
  bool isReference() const {
    return referenceChecks > 0 && (verdict == Verdict::Ran || verdict == Verdict::NotApplicable);
  }
  /// "pass 3 (0.42)", "FAIL 1/3 (2.10)", "info (-67.3 %)", "ref 8: 16/16 pass, t <= 0.6 s", or the verdict alone;
  /// ", diverged" added when a judged run diverged
  std::string label() const;
};
MatrixCell matrixCell(const SceneResult& r, const std::string& profile);
/// A piece of the matrix's explanation: prose, or what a cell prints (code in Markdown, emphasis in HTML).
struct ExplanationPiece {
  std::string text;
  bool cellText = false;
};
/// What a matrix cell says, written once for summary.md and index.html: "Each cell: the worst verdict ...".
const std::vector<ExplanationPiece>& matrixExplanation();
/// Each profile that ran (its engine's settings line) or is not built ("not built"), in catalog order.
std::vector<std::pair<std::string, std::string>> profileSettings(const std::vector<SceneResult>& results);
/// The profiles shown in any scene of the report and built (a run of them that is not NotBuilt), in catalog order:
/// the matrix's columns. A profile whose engine was not built has nothing to show in any cell.
std::vector<std::string> shownProfiles(const std::vector<SceneResult>& results);
/// The profiles shown in a scene but built in none, in catalog order.
std::vector<std::string> notBuiltProfiles(const std::vector<SceneResult>& results);
/// "Not built on the machine that wrote this report, so not in the matrix: jolt, jolt-defaults (...)." or "".
std::string notBuiltSentence(const std::vector<SceneResult>& results);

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
