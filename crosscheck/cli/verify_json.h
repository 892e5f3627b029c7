// SPDX-License-Identifier: MIT
// What one `crosscheck verify` found, and its machine-readable form (`verify --json`, docs/verify.md "JSON").
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "crosscheck/cli/verify.h"
#include "crosscheck/cli/verify_checks.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/cli/verify_readings.h"

namespace pba::crosscheck {

/// A graded check's lines as the text output prints them.
struct CheckText {
  std::string block;  ///< its spec and rows (or why it is not graded from a file)
  std::string hint;   ///< the hint lines of a failed judged check ("" otherwise)
  bool failed = false;
};

struct VerifyCounts {
  int judged = 0, failed = 0, skipped = 0;
  bool otherScheme = false;  ///< the run is the other scheme of kVerifyAs (a failure)
};

/// Everything one verify found, in the order the text output prints it.
struct VerifyReport {
  const SceneFile& file;
  const VerifyOptions& options;
  std::vector<GradedCheck> graded;
  NearestModel nearest = {};
  FollowedReading reading = {};
  SchemeVerdict scheme = {};
  VerifyCounts counts = {};
  std::vector<CheckText> checks = {};  ///< one per graded check
  std::string head = {}, nearestLine = {}, schemeLine = {}, closing = {};
  int exitCode() const { return counts.failed || counts.otherScheme ? 1 : 0; }
};

/// verify's grading of `mine` (read from a CSV or from a solver's stdout, `o.trajectory` naming it) on `file` as
/// `o.as`: the checks' rows, judged again under the reading the run follows, and every section of the output, nothing
/// printed. Throws InputError (exit 4) when the run's digits cannot support a judged check (requireDigitsFor).
VerifyReport gradeRun(const SceneFile& file, const Trajectory& mine, const VerifyOptions& o,
                      const std::vector<ShortColumn>& shortColumns);

/// `verify --json`: one JSON object (schema in docs/verify.md), the numbers as numbers (null when not measured), the
/// prose (hints, the reading and scheme lines) as the text output words it.
void writeVerifyJson(std::ostream& out, const VerifyReport& v);

}  // namespace pba::crosscheck
