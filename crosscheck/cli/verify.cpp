// SPDX-License-Identifier: MIT
// The teaching oracle (see verify.h).
#include "crosscheck/cli/verify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "crosscheck/checks/checks.h"
#include "crosscheck/cli/verify_checks.h"
#include "crosscheck/cli/verify_json.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/cli/verify_readings.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/scene/trajectory_csv.h"

namespace pba::crosscheck {
namespace {

// "a or b", "a, b or c": the profiles `verify --as` accepts.
std::string verifyChoices() {
  const std::vector<std::string> names = profilesFor(kVerifyAs);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

/// Prints check number i (its spec, then its rows); returns whether a row failed, and counts the n/a rows.
bool printCheck(std::ostream& out, std::size_t i, const CheckSpec& c, bool shows, const std::vector<Row>& rows,
                int& skipped) {
  out << "\ncheck " << i + 1 << ": " << c.metric << (c.body.empty() ? "" : " of " + c.body) << " "
      << (c.mode == CheckMode::Differ ? "must differ from " : "against ")
      << (c.reference.empty() ? c.expected : c.reference)
      << (c.until > 0 ? " (up to t = " + formatNumber(c.until) + " s)" : "") << ", tolerance " << c.tolerance
      << (shows ? " [shown, not judged]" : "") << "\n  why: " << c.why << "\n";
  bool checkFailed = false;
  for (const Row& r : rows) {
    out << "  " << verdictText(r.verdict) << "  " << r.quantity << ": measured " << formatNumber(r.measured)
        << ", reference " << formatNumber(r.reference) << ", deviation " << formatNumber(r.deviation) << ", tolerance "
        << formatNumber(r.tolerance) << (r.unit.empty() ? "" : " " + r.unit)
        << (r.note.empty() ? "" : " (" + r.note + ")") << "\n";
    if (isFailure(r.verdict)) checkFailed = true;
    if (r.verdict == Verdict::NotApplicable) ++skipped;
  }
  return checkFailed;
}

// Every check of `file` that judges or shows `as`, with its rows (none, and the reason, for one that judges `as` but
// cannot grade a file).
std::vector<GradedCheck> gradeChecks(const SceneFile& file, RunCache& runs, const std::string& as) {
  std::vector<GradedCheck> graded;
  for (std::size_t i = 0; i < file.checks.size(); ++i) {
    const CheckSpec& c = file.checks[i];
    GradedCheck g{i,
                  std::find(c.profiles.begin(), c.profiles.end(), as) != c.profiles.end(),
                  std::find(c.info.begin(), c.info.end(), as) != c.info.end(),
                  whyAFileCannotBeGraded(c),
                  {}};
    if (!g.judges && !g.shows) continue;
    if (g.cannot.empty()) g.rows = evaluateCheck(file, i, runs, {as});
    graded.push_back(std::move(g));
  }
  return graded;
}
}  // namespace

namespace {
// The checks' part of the output: each graded check's block and, for a failed judged one, its hint.
VerifyCounts printChecks(const SceneFile& file, const std::vector<GradedCheck>& graded, const NearestModel& nearest,
                         const VerifyOptions& o, std::vector<CheckText>& texts) {
  const std::string compare = compareStepByStep(o, file.scene.name);
  VerifyCounts n;
  for (const GradedCheck& g : graded) {
    const CheckSpec& c = file.checks[g.index];
    std::ostringstream block, hint;
    bool checkFailed = false;
    if (!g.cannot.empty()) {
      block << "\ncheck " << g.index + 1 << ": " << c.metric << (c.body.empty() ? "" : " of " + c.body)
            << ", not graded from a file\n  n/a  " << g.cannot << "\n";
      ++n.skipped;
    } else {
      checkFailed = printCheck(block, g.index, c, g.shows, g.rows, n.skipped);
      n.judged += g.judges;
      if (g.judges && checkFailed) ++n.failed, printHint(hint, nearest, c, o.as, compare);
    }
    texts.push_back({block.str(), hint.str(), g.judges && checkFailed});
  }
  return n;
}
}  // namespace

VerifyReport gradeRun(const SceneFile& file, const Trajectory& mine, const VerifyOptions& o,
                      const std::vector<ShortColumn>& shortColumns) {
  const Scene& scene = file.scene;
  RunCache runs(scene);
  runs.inject(o.as, mine);
  VerifyReport v{file, o, gradeChecks(file, runs, o.as)};
  requireDigitsFor(o.trajectory, shortColumns, v.graded, file);
  std::ostringstream head, tail, scheme;
  head << "verify: " << o.trajectory << " as '" << o.as << "' on scene " << scene.name << " (" << scene.title
       << "), dt = " << formatNumber(scene.timeStep) << " s, " << scene.stepCount << " steps\n";
  printShortColumns(head, o.trajectory, shortColumns);
  // The nearest model of the whole run: the hint for the failures of checks on trajectories; where the course is
  // silent (a polygon on a plane), the reading it runs under judges the run too.
  v.nearest = nearestModel(scene, mine, o.as, o.scenesDir);
  v.reading = followedReading(v.nearest, o.as);
  printReading(head, v.reading, o.as);
  judgeUnderReading(v.graded, file, v.reading, o.as);
  v.counts = printChecks(file, v.graded, v.nearest, o, v.checks);
  printNearestModels(tail, scene, mine, v.nearest.distances, v.reading.alternative ? v.reading.engine : "");
  v.scheme =
      printScheme(scheme, scene, mine, o.as, shortColumns, v.nearest.distances, v.reading.engine, v.reading.other);
  v.counts.otherScheme = v.scheme.fails();
  v.head = head.str(), v.nearestLine = tail.str(), v.schemeLine = scheme.str();
  const VerifyCounts& n = v.counts;
  v.closing = "verify: " + std::to_string(n.judged - n.failed) + " passed, " + std::to_string(n.failed) + " failed, " +
              std::to_string(n.skipped) + " n/a" + (n.otherScheme ? ", not the claimed scheme" : "") + "\n";
  return v;
}

int runVerify(const VerifyOptions& o, std::ostream& out) {
  const ProfileInfo* claimed = findProfile(o.as);
  if (!claimed || !(claimed->uses & kVerifyAs))
    throw InputError({"(command line):1:1: --as: expected " + verifyChoices() + ", found '" + o.as + "'"});
  const std::vector<SceneFile> files = loadSuite({o.scene}, o.scenesDir);
  const SceneFile& file = files.front();
  requireACheckFor(file, o.as, o.scenesDir);
  std::vector<ShortColumn> shortColumns;
  Trajectory mine = readTrajectoryCsv(o.trajectory, file.scene, o.as, &shortColumns);
  stopAtDivergence(file.scene, mine);  // the divergence rule of an engine's run
  const VerifyReport v = gradeRun(file, mine, o, shortColumns);
  if (o.json) writeVerifyJson(out, v);
  else {
    out << v.head;
    for (const CheckText& t : v.checks) out << t.block << t.hint;
    out << v.nearestLine << v.schemeLine << v.closing;
  }
  return v.exitCode();
}

}  // namespace pba::crosscheck
