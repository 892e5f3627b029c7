// SPDX-License-Identifier: MIT
// The [[checks]] tables of a scene file (docs/scenes.md): metric, subject, profiles, reference, sweeps, passes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/api/engine.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck::detail {

namespace {
const std::vector<std::string> kCheckKeys = {"metric",    "body",     "count",  "profiles",  "info",
                                             "reference", "expected", "offset", "tolerance", "why",
                                             "mode",      "dts",      "passes", "until",     "quantities"};
const std::vector<std::string> kModes = {"agree", "differ"};

/// The body a metric is taken on: required, except for scene-wide metrics, which must not name one.
void readCheckBody(const TableReader& r, const ObjectNames& names, CheckSpec& c) {
  if (isSceneWideMetric(c.metric)) {
    if (r.find("body", false)) r.report("body", "metric '" + c.metric + "' is taken over all bodies; remove 'body'");
    return;
  }
  if (!r.find("body", false)) {
    const std::string why = c.metric.empty() ? "" : ": metric '" + c.metric + "' is taken on one body";
    r.report("body", "missing required key" + why);
    return;
  }
  if (auto v = r.string("body", true)) {
    if (checkBody(r, "body", *v, names)) c.body = *v;
  }
}

void readCheckSubject(const TableReader& r, const ObjectNames& names, CheckSpec& c) {
  if (auto v = r.string("metric", true)) {
    if (checkChoice(*v, r.posOfField("metric"), r.keyOf("metric"), metricNames(), "metric", r.problems()))
      c.metric = *v;
  }
  readCheckBody(r, names, c);
  if (auto v = r.integer("count", false, 1, kMaxCheckCount,
                         "count is the number of items compared, a row of checks.csv each per profile"))
    c.count = static_cast<int>(*v);
  if (auto v = r.string("mode", false)) {
    if (checkChoice(*v, r.posOfField("mode"), r.keyOf("mode"), kModes, "mode", r.problems()))
      c.mode = *v == "differ" ? CheckMode::Differ : CheckMode::Agree;
  }
  if (auto v = r.string("why", true, true)) c.why = *v;
}

/// A list of profile names; each unknown one is reported at its element.
std::vector<std::string> readProfiles(const TableReader& r, std::string_view key, bool required) {
  const std::optional<std::vector<std::string>> v = r.strings(key, required, false);
  if (!v) return {};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string element = r.keyOf(key) + "[" + std::to_string(i) + "]";
    if (checkChoice((*v)[i], r.posOfElement(key, i), element, profileNames(), "profile", r.problems()))
      out.push_back((*v)[i]);
  }
  return out;
}

MetricRuns runsOf(const std::string& metric) {
  const MetricDef* m = findMetric(metric);
  return m ? m->runs : MetricRuns::Own;
}
bool isSweep(const std::string& metric) { return runsOf(metric) == MetricRuns::DtSweep; }
bool isDeviation(const std::string& metric) { return runsOf(metric) == MetricRuns::Deviation; }
std::string sweepMetrics() {
  return metricNamesWhere([](const MetricDef& m) { return m.runs == MetricRuns::DtSweep; });
}
std::string deviationMetrics() {
  return metricNamesWhere([](const MetricDef& m) { return m.runs == MetricRuns::Deviation; });
}

void checkReferenceKeys(const TableReader& r, const CheckSpec& c) {
  const bool hasReference = r.find("reference", false) != nullptr;
  const bool hasExpected = r.find("expected", false) != nullptr;
  if (isSweep(c.metric)) {
    // A sweep measures its error against the reference profile, then compares the order (or sign) with expected.
    if (!hasReference)
      r.report("reference", "missing required key: metric '" + c.metric + "' measures its error against a profile");
    if (!hasExpected)
      r.report("expected", "missing required key: metric '" + c.metric + "' compares its result with 'expected'");
    return;
  }
  // A deviation is measured between two runs: it needs a reference profile.
  if (isDeviation(c.metric) && !hasReference)
    r.report("reference", "missing required key: metric '" + c.metric + "' compares with a reference profile");
  // Otherwise the reference value comes from a profile's run or from an expression, never both.
  if (hasReference && hasExpected) r.report("expected", "give either 'reference' (a profile) or 'expected', not both");
  if (!hasReference && !hasExpected)
    r.report("reference", "missing required key: give 'reference' (a profile name) or 'expected' (a value)");
}

void readCheckReference(const TableReader& r, CheckSpec& c) {
  checkReferenceKeys(r, c);
  if (auto v = r.string("reference", false)) {
    if (checkChoice(*v, r.posOfField("reference"), r.keyOf("reference"), profileNames(), "profile", r.problems()))
      c.reference = *v;
  }
  if (auto v = readExpression(r, ExprField::Expected, false)) c.expected = *v;
  if (r.find("offset", false) && !c.metric.empty() && !isDeviation(c.metric))
    r.report("offset", "only allowed with metrics " + deviationMetrics() + ", not '" + c.metric + "'");
  if (auto v = readExpression(r, ExprField::Offset, false)) c.offset = *v;
  if (auto v = readExpression(r, ExprField::Tolerance, true)) c.tolerance = *v;
  c.expectedAt = r.posOfField("expected");
  c.offsetAt = r.posOfField("offset");
  c.toleranceAt = r.posOfField("tolerance");
}

/// Seconds a check's runs last: the scene's duration, cut to the window `until`.
double runLength(const CheckSpec& c, const Scene& s) {
  return c.until > 0.0 ? std::min(c.until, s.duration()) : s.duration();
}

// Why a sweep cannot run `length` seconds at `dt` ("" if it can): the rule of the scene's dt (a whole number of
// steps, at most 1e8), at least one step, and a run no larger than one at the scene's dt may be.
std::string sweepStepProblem(double dt, double length, const std::string& what, const Scene& s) {
  if (dt > length)
    return "is larger than " + what + " = " + format15(length) +
           " s: a run at that dt has no step; the time steps "
           "of a sweep are at most " +
           format15(length) + " s";
  long long steps = 0;
  const std::string why = stepsProblem(length, dt, what, &steps);
  if (why.rfind("is not", 0) == 0) {
    const double nearest = std::round(length / dt);
    return why + "; the nearest valid dt is " + format15(length / nearest) + " s (" + format15(nearest) + " steps)";
  }
  if (!why.empty()) return why;
  if (runBytes(s, steps) <= kMaxTrajectoryBytes) return "";
  return "the run at this dt keeps the state of every body at every step for the checks: " + std::to_string(steps + 1) +
         " states x " + std::to_string(s.bodies.size()) + " bodies x " + std::to_string(sizeof(BodyState)) +
         " bytes = " + formatBytes(runBytes(s, steps)) + " per profile, more than the limit of " +
         formatBytes(kMaxTrajectoryBytes) + "; use a larger dt";
}

// Each dt of a sweep once, and runnable (sweepStepProblem) over the check's length.
void checkSweepSteps(const TableReader& r, const CheckSpec& c, const Scene& s) {
  if (s.stepCount == 0) return;  // the scene's timing did not read: reported
  const double length = runLength(c, s);
  const std::string what = c.until > 0.0 && length < s.duration() ? "until" : "duration";
  for (std::size_t i = 0; i < c.dts.size(); ++i) {
    const auto before = c.dts.begin() + static_cast<std::ptrdiff_t>(i);
    const std::string why = std::find(c.dts.begin(), before, c.dts[i]) != before
                                ? "time step " + formatShortest(c.dts[i]) + " is given twice"
                                : sweepStepProblem(c.dts[i], length, what, s);
    if (!why.empty()) r.problems().add(r.posOfElement("dts", i), r.keyOf("dts") + "[" + std::to_string(i) + "]", why);
  }
}

void readCheckSweep(const TableReader& r, CheckSpec& c, const Scene& s) {
  // Only the dt-sweep metrics run the scene at several time steps.
  const bool sweep = isSweep(c.metric);
  const bool given = r.find("dts", false) != nullptr;
  if (sweep && !given) r.report("dts", "missing required key: metric '" + c.metric + "' needs the time steps to sweep");
  if (given && !sweep && !c.metric.empty())
    r.report("dts", "only allowed with metrics " + sweepMetrics() + ", not '" + c.metric + "'");
  const std::optional<std::vector<double>> dts = r.numbers("dts", false, kPositive);
  if (!dts) return;
  if (dts->size() > kMaxSweepEntries) {
    r.report("dts", "has " + std::to_string(dts->size()) + " time steps, more than the limit of " +
                        std::to_string(kMaxSweepEntries) + " (each is a run of every profile the check judges)");
    return;
  }
  const std::size_t need = sweep ? metricDef(c.metric).minDts : 1;
  if (sweep && dts->size() < need)
    r.report("dts", "needs at least " + std::to_string(need) + " time steps, found " + std::to_string(dts->size()));
  c.dts = *dts;
  checkSweepSteps(r, c, s);
}

/// F16: the collision-pass counts core runs the check at; a count given twice would run (and report) twice.
void readCheckPasses(const TableReader& r, CheckSpec& c) {
  const std::optional<std::vector<int>> passes = r.integers("passes", false, true, 1, kMaxCollisionPasses, kPassesWhy);
  if (!passes) return;
  if (passes->size() > kMaxSweepEntries) {
    r.report("passes", "has " + std::to_string(passes->size()) + " pass counts, more than the limit of " +
                           std::to_string(kMaxSweepEntries) + " (each is a run of every core profile)");
    return;
  }
  for (std::size_t i = 1; i < passes->size(); ++i) {
    const auto end = passes->begin() + static_cast<std::ptrdiff_t>(i);
    if (std::find(passes->begin(), end, (*passes)[i]) == end) continue;
    r.problems().add(r.posOfElement("passes", i), r.keyOf("passes") + "[" + std::to_string(i) + "]",
                     "pass count " + std::to_string((*passes)[i]) + " is given twice");
    return;
  }
  c.passes = *passes;
}
/// True if `label` is an item `pattern` names (metric_registry.h: apex_<n>, ke_t<t>, sign_dt_<dt>, or a plain label).
bool matches(const std::string& label, const std::string& pattern, const CheckSpec& c) {
  const std::size_t open = pattern.find('<');
  if (open == std::string::npos) return label == pattern;
  if (label.compare(0, open, pattern, 0, open) != 0) return false;
  const std::string rest = label.substr(open), kind = pattern.substr(open);
  if (kind == "<dt>") {  // the label checks.cpp gives each dt of the sweep
    for (const double dt : c.dts) {
      char text[48];
      std::snprintf(text, sizeof text, "%.6g", dt);
      if (rest == text) return true;
    }
    return false;
  }
  char* end = nullptr;
  const double v = std::strtod(rest.c_str(), &end);
  if (rest.empty() || *end != '\0' || !std::isfinite(v) || v < 0.0) return false;
  return kind == "<t>" || (v >= 1.0 && v <= kMaxCheckCount && v == std::floor(v) && rest[0] != '0');
}

/// The items to judge, by label: each one the metric measures (on this body), once.
void readQuantities(const TableReader& r, CheckSpec& c, const Scene& s) {
  const std::optional<std::vector<std::string>> v = r.strings("quantities", false, true);
  if (!v || c.metric.empty()) return;  // an unknown metric is reported
  if (v->size() > kMaxQuantities) {
    r.report("quantities",
             "has " + std::to_string(v->size()) + " entries, more than the limit of " + std::to_string(kMaxQuantities));
    return;
  }
  bool rigid = false;
  for (const Body& b : s.bodies) rigid = rigid || (b.name == c.body && isRigid2D(b));
  const std::vector<std::string> known = metricQuantities(c.metric, rigid);
  bool ok = true;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string& q = (*v)[i];
    const bool found = std::any_of(known.begin(), known.end(), [&](const std::string& p) { return matches(q, p, c); });
    const auto before = v->begin() + static_cast<std::ptrdiff_t>(i);
    const bool twice = std::find(v->begin(), before, q) != before;
    if (found && !twice) continue;
    const std::string on = c.body.empty() ? "" : " on '" + c.body + "'" + (rigid ? "" : " (a sphere or particle)");
    r.problems().add(r.posOfElement("quantities", i), r.keyOf("quantities") + "[" + std::to_string(i) + "]",
                     twice ? "'" + q + "' is given twice"
                           : "metric '" + c.metric + "' does not measure '" + q + "'" + on + "; it measures " +
                                 joinNames(known) + suggest(q, known));
    ok = false;
  }
  if (ok) c.quantities = *v;
}

std::string joinSet(const std::set<std::string>& a, const std::map<std::string, double>& b) {
  std::set<std::string> all = a;
  for (const auto& [name, value] : b) all.insert(name);
  return joinNames({all.begin(), all.end()});
}

void checkExpression(const Scene& s, const CheckSpec& c, std::size_t index, ExprField field, Problems& problems) {
  const bool expected = field == ExprField::Expected, offset = field == ExprField::Offset;
  const std::string& text = expected ? c.expected : offset ? c.offset : c.tolerance;
  if (text.empty()) return;
  const SourcePos at = expected ? c.expectedAt : offset ? c.offsetAt : c.toleranceAt;
  const std::string key = "checks[" + std::to_string(index) + "]." + fieldName(field);
  const QuantityScope scope = quantityScope(s, c, field);
  const Expr e = Expr::parse(text);
  bool fixed = true;
  for (const std::string& name : e.variables()) {
    fixed = fixed && scope.fixed.count(name);
    if (scope.defines(name)) continue;
    const std::string on = c.body.empty() ? "" : " on '" + c.body + "'";
    problems.add(at, key,
                 "\"" + text + "\" uses " + name + " (" + quantityMeaning(name) + "), which the " + fieldName(field) +
                     " of metric '" + c.metric + "'" + on + " does not define; it defines " +
                     joinSet(scope.perItem, scope.fixed));
    return;
  }
  if (!fixed || e.variables().empty()) return;  // numbers alone were evaluated as they were read
  const std::string problem = valueProblem(field, text, e.eval(scope.fixed), valuesOf(e, scope.fixed));
  if (!problem.empty()) problems.add(at, key, problem);
}
}  // namespace

void checkExpressions(const Scene& s, const std::vector<CheckSpec>& checks, Problems& problems) {
  if (s.bodies.empty()) return;  // no body lends its quantities
  for (std::size_t i = 0; i < checks.size(); ++i)
    for (ExprField f : {ExprField::Expected, ExprField::Offset, ExprField::Tolerance})
      checkExpression(s, checks[i], i, f, problems);
}

CheckSpec readCheck(const TableReader& r, const ObjectNames& names, const Scene& scene) {
  r.rejectUnknown(kCheckKeys);
  CheckSpec c;
  c.pos = r.pos();
  readCheckSubject(r, names, c);
  c.profiles = readProfiles(r, "profiles", true);
  c.info = readProfiles(r, "info", false);
  // A check judges some profiles, or only reports some (profiles = [] with info): never neither.
  if (c.profiles.empty() && c.info.empty() && r.find("profiles", false))
    r.report("profiles", "must not be empty unless 'info' lists the profiles to report");
  readCheckReference(r, c);
  if (auto v = r.number("until", false, kPositive)) c.until = *v;  // before the sweep: its runs end there
  readCheckSweep(r, c, scene);
  readCheckPasses(r, c);
  readQuantities(r, c, scene);
  return c;
}

}  // namespace pba::crosscheck::detail
