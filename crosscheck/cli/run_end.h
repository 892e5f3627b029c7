// SPDX-License-Identifier: MIT
// The end of `run` and of `merge` (which ends as the unsharded run would have): the failure lines, the closing
// line and the exit code.
#pragma once
#include <cstddef>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// The failed rows of a scene's result on stdout, one line each ("fail: <scene> <engine> <check> ...").
void printFailures(const SceneResult& r);

/// After the report is written: the internal-error line on stderr (when `internalErrors`), the closing line
/// "crosscheck: P passed, F failed, S skipped" on stdout, and the exit code: 3 on an internal error, 1 when a check
/// failed, `skipCode` when no row was judged, else 0.
int closeRun(const std::vector<SceneResult>& results, std::size_t internalErrors, int skipCode);

}  // namespace pba::crosscheck
