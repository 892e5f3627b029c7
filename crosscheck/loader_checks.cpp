// SPDX-License-Identifier: MIT
// The [[checks]] tables of a scene file (DESIGN.md "Scenes"): metric, subject, profiles, reference, sweeps, passes.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/catalog.h"
#include "crosscheck/loader_fields.h"

namespace pba::crosscheck::detail {

namespace {
const std::vector<std::string> kCheckKeys = {"metric",   "body",   "count",     "profiles", "info", "reference",
                                             "expected", "offset", "tolerance", "why",      "mode", "dts",
                                             "passes",   "until",  "quantities"};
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
  if (auto v = r.integer("count", false, 1)) c.count = static_cast<int>(*v);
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

bool isSweep(const std::string& metric) { return metric == "convergence_order" || metric == "error_sign"; }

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
  if ((c.metric == "trajectory" || c.metric == "angle") && !hasReference)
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
  if (r.find("offset", false) && !c.metric.empty() && c.metric != "trajectory" && c.metric != "angle")
    r.report("offset", "only allowed with metrics 'trajectory' and 'angle', not '" + c.metric + "'");
  if (auto v = readExpression(r, ExprField::Offset, false)) c.offset = *v;
  if (auto v = readExpression(r, ExprField::Tolerance, true)) c.tolerance = *v;
  c.expectedAt = r.posOfField("expected");
  c.offsetAt = r.posOfField("offset");
  c.toleranceAt = r.posOfField("tolerance");
}

void readCheckSweep(const TableReader& r, CheckSpec& c) {
  // Only the dt-sweep metrics run the scene at several time steps.
  const bool sweep = isSweep(c.metric);
  const bool given = r.find("dts", false) != nullptr;
  if (sweep && !given) r.report("dts", "missing required key: metric '" + c.metric + "' needs the time steps to sweep");
  if (given && !sweep && !c.metric.empty())
    r.report("dts", "only allowed with metrics 'convergence_order' and 'error_sign', not '" + c.metric + "'");
  const std::optional<std::vector<double>> dts = r.numbers("dts", false, kPositive);
  if (!dts) return;
  const std::size_t need = c.metric == "convergence_order" ? 3 : 1;  // an order needs two ratios of errors
  if (sweep && dts->size() < need)
    r.report("dts", "needs at least " + std::to_string(need) + " time steps, found " + std::to_string(dts->size()));
  c.dts = *dts;
}

/// F16: the collision-pass counts core runs the check at; a count given twice would run (and report) twice.
void readCheckPasses(const TableReader& r, CheckSpec& c) {
  const std::optional<std::vector<int>> passes = r.integers("passes", false, true, 1);
  if (!passes) return;
  for (std::size_t i = 1; i < passes->size(); ++i) {
    const auto end = passes->begin() + static_cast<std::ptrdiff_t>(i);
    if (std::find(passes->begin(), end, (*passes)[i]) == end) continue;
    r.problems().add(r.posOfElement("passes", i), r.keyOf("passes") + "[" + std::to_string(i) + "]",
                     "pass count " + std::to_string((*passes)[i]) + " is given twice");
    return;
  }
  c.passes = *passes;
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

CheckSpec readCheck(const TableReader& r, const ObjectNames& names) {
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
  readCheckSweep(r, c);
  readCheckPasses(r, c);
  if (auto v = r.number("until", false, kPositive)) c.until = *v;
  if (auto v = r.strings("quantities", false, true)) c.quantities = *v;
  return c;
}

}  // namespace pba::crosscheck::detail
