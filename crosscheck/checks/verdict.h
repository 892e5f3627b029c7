// SPDX-License-Identifier: MIT
// A verdict: of a row of checks.csv (one item of one check on one profile), or of a cell of the scene × profile
// matrix. Its text (verdict.cpp) is what checks.csv, results.json, summary.md, index.html and the workers write.
#pragma once
#include <optional>
#include <string>

namespace pba::crosscheck {

/// The row verdicts in order of severity (the worst of a group wins: report.cpp), then the two a matrix cell only
/// takes.
enum class Verdict {
  Pass,           ///< "pass": inside the tolerance (or outside it, for a check that must differ)
  Info,           ///< "info": an informational profile's row, shown but not judged
  NotApplicable,  ///< "n/a": the check cannot be taken on this profile (it does not support the scene, ...)
  Fail,           ///< "fail"
  Diverged,       ///< "diverged": the run diverged and the check did not expect it
  Error,          ///< "error": the run or the check's expressions could not be evaluated
  NotBuilt,       ///< "not built": a matrix cell whose engine is not in this build
  Ran,            ///< "ran": a matrix cell whose profile ran but no check judged it
};

/// The verdict's text in every report: "pass", "fail", "info", "n/a", "error", "diverged", "not built", "ran".
const std::string& verdictText(Verdict v);
/// The verdict whose text is `text`, or nullopt.
std::optional<Verdict> verdictFromText(const std::string& text);
/// A failed verdict of a judged row: fail, diverged or error (`crosscheck` exits 1; summary.md sets them in bold).
bool isFailure(Verdict v);

}  // namespace pba::crosscheck
