// SPDX-License-Identifier: MIT
// Where the course is silent about a polygon on a plane (core/api/scene.h PlaneReading): which reading a solver's run
// follows, and its checks judged against core under that reading (docs/verify.md, "Readings").
#pragma once
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "crosscheck/cli/verify_checks.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/metrics/trajectory.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// The reading of the course a run follows.
struct FollowedReading {
  std::string engine;  ///< `as` (core's reading) or the reading model of `as`'s scheme
  std::string other;   ///< the same reading under the other scheme of kVerifyAs (for the scheme line)
  double distance = std::numeric_limits<double>::quiet_NaN();  ///< to `engine`, m RMS (turns counted)
  std::string nearest;  ///< the nearest model under that reading (`as`, or a mistake)
  double asDistance = std::numeric_limits<double>::quiet_NaN();  ///< to `as`, core's reading
  bool alternative = false;                                      ///< another reading than core's
};

/// The reading of the nearest model (nearestModel() runs the hint models under each reading the course allows).
FollowedReading followedReading(const NearestModel& nearest, const std::string& as);

/// The reading line (nothing under core's reading).
void printReading(std::ostream& out, const FollowedReading& r, const std::string& as);

/// Under another reading, judges each failed row of `graded` again against core under that reading: a check's closed
/// form holds for core's reading, and under another its value is the reading model's own measure, within the check's
/// own tolerance (an agree row); a differ row is measured against its reference profile under that reading. A row
/// that passes so says against what, and what its deviation from the check's own reference is.
void judgeUnderReading(std::vector<GradedCheck>& graded, const SceneFile& file, const FollowedReading& r,
                       const std::string& as);

}  // namespace pba::crosscheck
