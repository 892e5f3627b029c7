// SPDX-License-Identifier: MIT
// The teaching oracle (see verify.h).
#include "crosscheck/cli/verify.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crosscheck/checks/checks.h"
#include "crosscheck/cli/verify_checks.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/scene/trajectory_csv.h"

namespace pba::crosscheck {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The other profile a solver's CSV may claim (the registry's kVerifyAs profiles are an explicit and a semi-implicit
// Euler core).
std::string other(const std::string& as) {
  for (const std::string& p : profilesFor(kVerifyAs))
    if (p != as) return p;
  return as;
}

// The registry's hint model of `as` with a classic mistake.
const std::string& withMistake(const std::string& as, Mistake mistake) {
  return coreProfileName({profileInfo(as).core->integrator, FormulaVariant::Corrected, mistake});
}

// "a or b", "a, b or c": the profiles `verify --as` accepts.
std::string verifyChoices() {
  const std::vector<std::string> names = profilesFor(kVerifyAs);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

// What a failed check of this metric usually means when no model explains the trajectory better.
std::string metricHint(const std::string& metric, const std::string& compare) {
  const MetricDef* m = findMetric(metric);
  const MetricHint hint = m ? m->hint : MetricHint::None;
  if (hint == MetricHint::Bounce)
    return "look at the bounce: F11 reverses only the normal part of the velocity and scales it by e "
           "(v_new = v_T - e v_N), and F12 puts the point back on the free side by (1 + e) times its depth";
  if (hint == MetricHint::PositionCorrection)
    return "look at the position correction (F12, F15, F28): after the impulse the body must be back on the free "
           "side, or it sinks a little every step";
  if (hint == MetricHint::Integration)
    return "look at the integration step (F4: v += F/m dt and x += v_old dt; forces F6, F7 summed first) and at "
           "the time step";
  if (hint == MetricHint::PairImpulse)
    return "look at the pair impulse (F14, F27): equal and opposite, along the unit normal, only while approaching";
  return compare;
}

std::string formatDistance(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", d);
  return b;
}
}  // namespace

std::vector<HintModel> hintModels(const std::string& as) {
  const std::string o = other(as);
  const bool explicitEuler = profileInfo(as).core->integrator == Integrator::ExplicitEuler;
  const CoreVariant printedForms{Integrator::ExplicitEuler, FormulaVariant::Printed};
  return {
      {as, "your trajectory follows the course's scheme (" + as + ") closely; the difference is in a detail"},
      {o, explicitEuler
              ? "your positions move with the NEW velocity (x += v_new dt, semi-implicit Euler); the "
                "course's F4 moves them with the old one: x += v_old dt, then v += F/m dt (or grade it "
                "with --as core-symplectic)"
              : "your positions move with the OLD velocity (F4, explicit Euler: x += v_old dt); "
                "semi-implicit Euler updates v first and moves x with the new v (or grade it with --as core)"},
      {coreProfileName(printedForms),
       "you used a formula as printed where docs/formulas.md corrects it (F14 applied to separating "
       "spheres, F15 along N/(N.N), F23/F27 omega += PG x jN, F28's mass weights swapped)"},
      {withMistake(as, Mistake::NoPositionCorrection),
       "no position correction after the impulse (F12 for planes, F15 or F28 for pairs): the "
       "body stays behind the plane, or inside the other body, until its velocity carries it out"},
      {withMistake(as, Mistake::WholeVelocityRestitution),
       "restitution on the wrong component: F11 reverses and scales only the normal "
       "velocity, v_new = v_T - e v_N; reversing the whole velocity also turns the "
       "tangential motion back"},
  };
}

double rmsDistance(const Trajectory& a, const Trajectory& b) {
  if (!a.ok() || !b.ok() || a.bodyCount != b.bodyCount) return kNaN;
  const std::size_t n = std::min(a.sampleCount(), b.sampleCount());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < a.bodyCount; ++i) sum += (a.at(k, i).position - b.at(k, i).position).squaredNorm();
  return n ? std::sqrt(sum / static_cast<double>(n * a.bodyCount)) : kNaN;
}

namespace {
/// The models of hintModels() nearest to a run (RMS distance of positions), for the hints of failed checks.
struct NearestModel {
  std::string engine, cause;                                  // the nearest, and what it says about a solver
  double distance = std::numeric_limits<double>::infinity();  // its distance, m
  double asDistance = kNaN;                                   // the distance to the scheme the solver claims
  std::vector<std::pair<std::string, double>> distances;      // every model's, in the order of hintModels()
};

NearestModel nearestModel(const Scene& scene, const Trajectory& mine, const std::string& as) {
  NearestModel n;
  for (const HintModel& m : hintModels(as)) {
    const Trajectory model = runProfile(scene, m.engine);
    const double d = rmsDistance(mine, model);
    n.distances.emplace_back(m.engine, d);
    if (m.engine == as) n.asDistance = d;
    if (d < n.distance) n.distance = d, n.engine = m.engine, n.cause = m.cause;
  }
  return n;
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

/// The hint for a failed check: the nearest model, when it explains the run better than the scheme the check
/// expects; else what the check's metric usually means.
void printHint(std::ostream& out, const NearestModel& n, const CheckSpec& c, const std::string& as,
               const std::string& compare) {
  if (n.engine != as && n.distance < 0.5 * n.asDistance)
    out << "  hint: " << n.cause << " (your run is " << formatDistance(n.distance) << " m RMS from " << n.engine << ", "
        << formatDistance(n.asDistance) << " m from " << as << ")\n";
  else out << "  hint: " << metricHint(c.metric, compare) << "\n";
}
}  // namespace

namespace {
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

int runVerify(const VerifyOptions& o, std::ostream& out) {
  const ProfileInfo* claimed = findProfile(o.as);
  if (!claimed || !(claimed->uses & kVerifyAs))
    throw InputError({"(command line):1:1: --as: expected " + verifyChoices() + ", found '" + o.as + "'"});
  const std::vector<SceneFile> files = loadSuite({o.scene}, o.scenesDir);
  const SceneFile& file = files.front();
  const Scene& scene = file.scene;
  requireACheckFor(file, o.as, o.scenesDir);
  std::vector<ShortColumn> shortColumns;
  Trajectory mine = readTrajectoryCsv(o.trajectory, scene, o.as, &shortColumns);
  stopAtDivergence(scene, mine);  // the divergence rule of an engine's run

  RunCache runs(scene);
  runs.inject(o.as, mine);
  const std::vector<GradedCheck> graded = gradeChecks(file, runs, o.as);
  requireDigitsFor(o.trajectory, shortColumns, graded, file);
  out << "verify: " << o.trajectory << " as '" << o.as << "' on scene " << scene.name << " (" << scene.title
      << "), dt = " << formatNumber(scene.timeStep) << " s, " << scene.stepCount << " steps\n";
  printShortColumns(out, o.trajectory, shortColumns);
  // The nearest model of the whole run: the hint for the failures of checks on trajectories.
  const NearestModel nearest = nearestModel(scene, mine, o.as);
  const std::string compare = compareStepByStep(o, scene.name);

  int judged = 0, failed = 0, skipped = 0;
  for (const GradedCheck& g : graded) {
    const CheckSpec& c = file.checks[g.index];
    if (!g.cannot.empty()) {
      out << "\ncheck " << g.index + 1 << ": " << c.metric << (c.body.empty() ? "" : " of " + c.body)
          << ", not graded from a file\n  n/a  " << g.cannot << "\n";
      ++skipped;
      continue;
    }
    const bool checkFailed = printCheck(out, g.index, c, g.shows, g.rows, skipped);
    if (!g.judges) continue;
    ++judged;
    if (!checkFailed) continue;
    ++failed;
    printHint(out, nearest, c, o.as, compare);
  }
  printNearestModels(out, scene, mine, nearest.distances);
  const bool otherScheme = printScheme(out, scene, mine, o.as, shortColumns, nearest.distances);
  out << "verify: " << judged - failed << " passed, " << failed << " failed, " << skipped << " n/a"
      << (otherScheme ? ", not the claimed scheme" : "") << "\n";
  return failed || otherScheme ? 1 : 0;
}

}  // namespace pba::crosscheck
