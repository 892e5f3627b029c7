// SPDX-License-Identifier: MIT
// The readings of `crosscheck verify` (see verify_readings.h).
#include "crosscheck/cli/verify_readings.h"

#include <cmath>
#include <limits>

#include "crosscheck/checks/checks.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/run/runner.h"

namespace pba::crosscheck {
namespace {

// The profile or reading model that runs `profile`'s scheme under the reading of `model`.
const std::string& underReadingOf(const std::string& profile, const std::string& model) {
  CoreVariant variant = *profileInfo(profile).core;
  variant.reading = profileInfo(model).core->reading;
  return coreProfileName(variant);
}

void judgeRow(Row& mine, const Row& under, const std::string& engine) {
  if (mine.verdict != Verdict::Fail || mine.quantity != under.quantity) return;
  // Agree: the reading model's own measure is the value; differ: its reference profile under that reading.
  const bool agree = mine.mode == CheckMode::Agree;
  const double value = agree ? under.measured : under.reference, deviation = mine.measured - value;
  if (!std::isfinite(deviation) ||
      (agree ? !(std::abs(deviation) <= mine.tolerance) : !(std::abs(deviation) > mine.tolerance)))
    return;
  mine.note += std::string(mine.note.empty() ? "" : "; ") + "judged under the reading your run follows, against " +
               (agree ? engine + "'s own measure" : "its reference under that reading") +
               "; against the check's reference " + formatNumber(mine.reference) + " the deviation is " +
               formatNumber(mine.deviation);
  mine.reference = value;
  mine.deviation = deviation;
  mine.verdict = Verdict::Pass;
}
}  // namespace

FollowedReading followedReading(const NearestModel& n, const std::string& as) {
  FollowedReading r;
  r.engine = as, r.other = otherScheme(as);
  if (n.reading.empty() || n.reading == as) return r;
  r.engine = n.reading, r.other = underReadingOf(r.other, n.reading), r.nearest = n.engine;
  r.distance = n.asDistance, r.asDistance = n.asDistanceUnderCoreReading, r.alternative = true;
  return r;
}

void printReading(std::ostream& out, const FollowedReading& r, const std::string& as) {
  if (!r.alternative) return;
  const std::string reading = r.engine + " (" + profileInfo(r.engine).description + ")";
  if (r.nearest == as) out << "reading: your run follows " << reading;
  else out << "reading: the model nearest your run, " << r.nearest << ", runs under another reading: " << reading;
  out << ". Your run is " << formatDistance(r.distance) << " m RMS from " << r.engine << ", "
      << formatDistance(r.asDistance) << " m from " << as << " (core's reading). The course allows that reading "
      << "(docs/formulas.md, \"Readings where the course is silent\"), so a check your run fails is judged again "
      << "against " << r.engine << "\n";
}

void judgeUnderReading(std::vector<GradedCheck>& graded, const SceneFile& file, const FollowedReading& r,
                       const std::string& as) {
  if (!r.alternative) return;
  RunCache runs(file.scene);  // every scheme a check may judge or refer to, under the reading the run follows
  for (const std::string& p : profilesFor(kVerifyAs))
    runs.inject(p, runProfile(file.scene, underReadingOf(p, r.engine)));
  for (GradedCheck& g : graded) {
    if (!g.cannot.empty() || g.rows.empty()) continue;
    const std::vector<Row> under = evaluateCheck(file, g.index, runs, {as});
    for (std::size_t k = 0; k < g.rows.size() && k < under.size(); ++k) judgeRow(g.rows[k], under[k], r.engine);
  }
}

}  // namespace pba::crosscheck
