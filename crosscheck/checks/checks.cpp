// SPDX-License-Identifier: MIT
// Checks: each item measured on a profile, against a reference profile or an expected value, within a
// tolerance given as an expression of named quantities (or required to differ by more than it).
#include "crosscheck/checks/checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/expr.h"
#include "crosscheck/scene/quantities.h"

namespace pba::crosscheck {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t bodyIndex(const Scene& s, const std::string& name) {
  if (name.empty()) return 0;  // scene-wide metrics: body 0 only lends its quantities (m, h0) to expressions
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (s.bodies[i].name == name) return i;
  }
  throw std::invalid_argument("unknown body '" + name + "'");
}

Verdict statusVerdict(RunStatus st) {
  switch (st) {
    case RunStatus::Diverged: return Verdict::Diverged;
    case RunStatus::Error: return Verdict::Error;
    default: return Verdict::NotApplicable;
  }
}

// Final displacement error of `profile` against `reference` at each dt of the sweep: along ĝ, or without gravity
// (no direction to project on) the length of the position error. error_sign needs the direction.
std::vector<double> sweepErrors(const CheckSpec& c, RunCache& runs, const std::string& profile, std::size_t body,
                                std::string* failure) {
  const bool alongG = runs.scene().gravity.norm() > 0.0;
  if (!alongG && metricDef(c.metric).sweepAlongGravity) {
    *failure = c.metric + " is taken along g, and the scene has none";
    return {};
  }
  const Vec3 down = alongG ? Vec3(runs.scene().gravity.normalized()) : Vec3::Zero();
  std::vector<double> out;
  for (double dt : c.dts) {
    const Trajectory& m = runs.get(profile, dt);
    const Trajectory& r = runs.get(c.reference, dt);
    if (!m.ok() || !r.ok()) {
      *failure = (!m.ok() ? m.message : r.message) + " (dt = " + std::to_string(dt) + ")";
      return {};
    }
    const std::size_t last = m.sampleCount() - 1;
    const Vec3 error = m.at(last, body).position - r.at(last, body).position;
    out.push_back(alongG ? error.dot(down) : error.norm());
  }
  return out;
}

std::string sweepNote(const CheckSpec& c, const std::vector<double>& err, bool alongG) {
  std::string s = alongG ? "final error along g:" : "final position error |x - x_ref| (no gravity):";
  char buf[80];
  for (std::size_t i = 0; i < err.size(); ++i) {
    std::snprintf(buf, sizeof buf, " dt=%.6g: %+.6e m;", c.dts[i], err[i]);
    s += buf;
  }
  return s;
}
}  // namespace

namespace {
// One step of `profile` from a scene's initial state (the stability limit's probe); nullopt if it cannot.
std::optional<BodyState> stepOnce(const std::string& profile, const Scene& scene) {
  std::unique_ptr<Engine> engine = makeEngine(profile);
  if (!engine || !engine->supports(scene, nullptr)) return std::nullopt;
  try {
    engine->load(scene);
    engine->step();
    return engine->state().at(0);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

namespace {
// The offset of a trajectory or angle check at each sample of `tr` (empty without one); *failure says why when it
// is not a finite number at some sample (e.g. "1 / t" at t = 0).
std::vector<double> offsetSamples(const CheckSpec& c, const Scene& s, std::size_t body, const Trajectory& tr,
                                  std::string* failure) {
  std::vector<double> offset;
  if (c.offset.empty()) return offset;
  const Expr e = Expr::parse(c.offset);
  std::map<std::string, double> vars = sceneQuantities(s, body, s.timeStep);
  for (std::size_t i = 0; i < tr.sampleCount(); ++i) {
    vars["t"] = tr.time(i);
    const std::optional<double> v = evaluateField(e, vars, ExprField::Offset, failure);
    if (!v) return *failure += " at t = " + std::to_string(tr.time(i)) + " s", std::vector<double>{};
    offset.push_back(*v);
  }
  return offset;
}
}  // namespace

namespace {
// One step of `profile` from a scene's initial state, for stability_limit; none for a closed form (no step map).
OneStep stepMap(const std::string& profile) {
  if (profileInfo(profile).uses & kClosedForm) return OneStep();
  return [profile](const Scene& scene) { return stepOnce(profile, scene); };
}

// The items of metric c.metric for `profile`, from the runs its MetricRuns asks for: a deviation metric also runs the
// reference, a sweep runs both at each dt.
std::vector<Item> measure(const CheckSpec& c, RunCache& runs, const std::string& profile, std::size_t body,
                          const std::vector<double>& offset, std::string* note, std::string* failure) {
  const MetricDef& metric = metricDef(c.metric);
  const Scene& s = runs.scene();
  const Trajectory* ref = nullptr;
  if (metric.runs == MetricRuns::Deviation) {
    ref = &runs.get(c.reference);
    if (!ref->ok()) return *failure = "reference " + c.reference + ": " + ref->message, std::vector<Item>{};
  }
  std::vector<double> errors;
  if (metric.runs == MetricRuns::DtSweep) {
    errors = sweepErrors(c, runs, profile, body, failure);
    if (errors.empty()) return {};
    *note = sweepNote(c, errors, s.gravity.norm() > 0.0);
  }
  const MeasureInput in{c.metric, s,      runs.get(profile), ref,  body,   offset,
                        c.dts,    errors, stepMap(profile),  note, failure};
  return metric.measure(in);
}

// Reference items: the reference profile's own measurement, or zeros for a deviation metric.
std::vector<Item> referenceItems(const CheckSpec& c, RunCache& runs, std::size_t body,
                                 const std::vector<Item>& measured, const std::vector<double>& offset,
                                 std::string* failure) {
  if (!c.expected.empty() || metricDef(c.metric).runs == MetricRuns::Deviation) {
    std::vector<Item> ref = measured;
    for (Item& it : ref) it.value = c.expected.empty() ? 0.0 : kNaN;  // expected is evaluated per item
    return ref;
  }
  const Trajectory& r = runs.get(c.reference);
  if (!r.ok()) return *failure = "reference " + c.reference + ": " + r.message, std::vector<Item>{};
  std::string note;
  return measure(c, runs, c.reference, body, offset, &note, failure);
}
}  // namespace

namespace {
// The items named by the check's `quantities` (all when it names none), in the metric's order.
std::vector<Item> select(const CheckSpec& c, std::vector<Item> items) {
  if (c.quantities.empty()) return items;
  std::vector<Item> out;
  for (Item& it : items)
    if (std::find(c.quantities.begin(), c.quantities.end(), it.label) != c.quantities.end())
      out.push_back(std::move(it));
  return out;
}

}  // namespace

Row emptyRow(const SceneFile& file, std::size_t index, const std::string& profile) {
  const CheckSpec& c = file.checks[index];
  Row row;
  row.scene = file.scene.name;
  row.engine = profile;
  row.check = c.metric + (c.body.empty() ? std::string(" ") : "(" + c.body + ") ") +
              (c.mode == CheckMode::Differ ? "differs from " : "vs ") +
              (c.reference.empty() ? "expected" : c.reference);
  row.checkIndex = index;
  row.mode = c.mode;
  row.measured = row.reference = row.deviation = row.tolerance = kNaN;
  return row;
}

namespace {

void judge(Row& row, const CheckSpec& c, bool informational) {
  const bool inside = std::fabs(row.deviation) <= row.tolerance;
  bool pass = c.mode == CheckMode::Agree ? inside : !inside;
  if (std::isnan(row.measured)) pass = false, row.note = row.note.empty() ? "not measured" : row.note;
  // A reference that measured nothing is no comparison either (NaN is never "outside" a tolerance in differ mode).
  if (std::isnan(row.reference)) pass = false, row.note = row.note.empty() ? "reference not measured" : row.note;
  row.verdict = informational ? Verdict::Info : (pass ? Verdict::Pass : Verdict::Fail);
}

// A check whose reference could not be measured: n/a when the reference does not apply (or was not built), but an
// error when the reference run failed, e.g. broke one of its invariants: a judged check never rests on a wrong one.
Verdict referenceVerdict(const CheckSpec& c, RunCache& runs, bool informational) {
  if (informational || c.reference.empty()) return Verdict::NotApplicable;
  bool failed = runs.get(c.reference).status == RunStatus::Error;
  for (double dt : c.dts) failed = failed || runs.get(c.reference, dt).status == RunStatus::Error;  // a sweep's runs
  return failed ? Verdict::Error : Verdict::NotApplicable;
}

void addNote(Row& row, const std::string& text) { row.note += (row.note.empty() ? "" : "; ") + text; }

// The expected value and the tolerance of one item. One that cannot be evaluated (a quantity of an item the run did
// not produce) or is not a value it may take (inf, nan, a negative tolerance) makes the row an error, never a pass.
void judgeItem(Row& row, const CheckSpec& c, const Item* m, const Item* r, std::map<std::string, double> vars,
               bool informational) {
  for (const Item* it : {m, r}) {  // the reference's quantities win (v_impact of the exact motion)
    if (it)
      for (const auto& [key, value] : it->vars) vars[key] = value;
  }
  std::string why;
  if (r && c.expected.empty()) row.reference = r->value;
  if (r && !c.expected.empty()) {
    if (const std::optional<double> v = evaluateField(Expr::parse(c.expected), vars, ExprField::Expected, &why))
      row.reference = *v;
  }
  if (r && why.empty()) vars["expected"] = row.reference;
  if (m) row.measured = m->value, row.unit = m->unit;
  row.deviation = row.measured - row.reference;
  if (why.empty()) {
    if (const std::optional<double> v = evaluateField(Expr::parse(c.tolerance), vars, ExprField::Tolerance, &why))
      row.tolerance = *v;
  }
  judge(row, c, informational);
  if (!r && !informational) row.verdict = Verdict::Fail;
  if (why.empty()) return;
  addNote(row, why);
  if (!informational) row.verdict = Verdict::Error;
}

std::vector<Row> rowsAt(const SceneFile& file, std::size_t index, RunCache& runs, const std::string& profile,
                        bool informational) {
  const CheckSpec& c = file.checks[index];
  const Scene& s = file.scene;
  const std::size_t body = bodyIndex(s, c.body);
  Row base = emptyRow(file, index, profile);
  const Trajectory& tr = runs.get(profile);
  const bool divergenceExpected = metricDef(c.metric).judgesDivergence && tr.status == RunStatus::Diverged;
  if (!tr.ok() && !divergenceExpected)
    return base.verdict = statusVerdict(tr.status), base.note = tr.message, std::vector<Row>{base};
  std::string note = divergenceExpected ? tr.message : std::string(), failure;
  const std::vector<double> offset = offsetSamples(c, s, body, tr, &failure);
  if (!failure.empty()) {  // the offset is not a value: the check cannot be judged
    base.verdict = informational ? Verdict::Info : Verdict::Error, base.note = failure;
    return {base};
  }
  const std::vector<Item> meas = select(c, measure(c, runs, profile, body, offset, &note, &failure));
  const std::vector<Item> ref =
      failure.empty() ? select(c, referenceItems(c, runs, body, meas, offset, &failure)) : meas;
  if (!failure.empty())
    return base.verdict = referenceVerdict(c, runs, informational), base.note = failure, std::vector<Row>{base};
  const std::size_t n = c.count > 0 ? static_cast<std::size_t>(c.count) : ref.size();
  if (n == 0) {  // nothing to compare is a failure of the check, never a silent pass
    base.verdict = informational ? Verdict::Info : Verdict::Fail;
    base.note = "the metric found nothing to measure (" + std::to_string(meas.size()) + " measured item(s), " +
                std::to_string(ref.size()) + " reference item(s)" +
                (c.until > 0 ? ", window until " + std::to_string(c.until) + " s" : "") + ")";
    return {base};
  }
  const std::map<std::string, double> vars = sceneQuantities(s, body, s.timeStep);
  std::vector<Row> rows;
  for (std::size_t k = 0; k < n; ++k) {
    Row row = base;
    row.note = note;
    const Item* r = k < ref.size() ? &ref[k] : nullptr;
    const Item* m = k < meas.size() ? &meas[k] : nullptr;
    row.quantity = r ? r->label : (m ? m->label : "item_" + std::to_string(k + 1));
    if (!m)
      row.note =
          "the profile produced " + std::to_string(meas.size()) + " item(s), the check needs " + std::to_string(n);
    if (!r)
      row.note =
          "the reference produced " + std::to_string(ref.size()) + " item(s), the check needs " + std::to_string(n);
    judgeItem(row, c, m, r, vars, informational);
    rows.push_back(row);
  }
  return rows;
}
// F16 sweeps: a check with `passes` is evaluated for core at each collision-pass count.
bool sweepsPasses(const CheckSpec& c, const std::string& profile) {
  return !c.passes.empty() && isCoreProfile(profile);
}

// The pass counts the check runs `profile` at: its sweep, or 0 (the scene's own).
std::vector<int> passesOf(const CheckSpec& c, const std::string& profile) {
  return sweepsPasses(c, profile) ? c.passes : std::vector<int>{0};
}

std::vector<Row> rowsFor(const SceneFile& file, std::size_t index, RunCache& runs, const std::string& profile,
                         bool informational) {
  const CheckSpec& c = file.checks[index];
  if (!sweepsPasses(c, profile)) return rowsAt(file, index, runs, profile, informational);
  std::vector<Row> rows;
  for (int n : passesOf(c, profile)) {
    runs.setCorePasses(n);
    std::vector<Row> r = rowsAt(file, index, runs, profile, informational);
    for (Row& row : r) row.quantity += "@passes=" + std::to_string(n);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  runs.setCorePasses(0);
  return rows;
}

// The check's profiles in `selected`, judged ones first, each with whether it is informational (what both
// evaluateCheck() and plannedCheckRuns() go through).
std::vector<std::pair<std::string, bool>> selectedProfiles(const CheckSpec& c,
                                                           const std::vector<std::string>& selected) {
  std::vector<std::pair<std::string, bool>> out;
  for (const auto* list : {&c.profiles, &c.info})
    for (const std::string& p : *list)
      if (std::find(selected.begin(), selected.end(), p) != selected.end()) out.emplace_back(p, list == &c.info);
  return out;
}
}  // namespace

double rowUse(const Row& row) {
  if (std::isnan(row.deviation) || std::isnan(row.tolerance)) return kNaN;
  const double deviation = std::fabs(row.deviation);
  if (row.tolerance == 0.0) return deviation == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return deviation / row.tolerance;
}

double checkUse(const std::vector<Row>& rows, std::size_t checkIndex, bool informational, const std::string& profile) {
  double worst = kNaN;
  for (const Row& row : rows) {
    const bool judged = row.verdict == Verdict::Pass || row.verdict == Verdict::Fail;
    const bool counted = informational ? row.verdict == Verdict::Info : judged;
    if (row.checkIndex != checkIndex || !counted || (!profile.empty() && row.engine != profile)) continue;
    const double use = rowUse(row);
    if (!std::isnan(use) && !(use <= worst)) worst = use;  // the first use replaces NaN
  }
  return worst;
}

std::vector<RunKey> plannedCheckRuns(const SceneFile& file, std::size_t index, RunCache runs,
                                     const std::vector<std::string>& selected) {
  const CheckSpec& c = file.checks[index];
  const double dt = file.scene.timeStep;
  std::vector<RunKey> keys;
  runs.setWindow(c.until);  // as evaluateCheck() and rowsFor() set them
  for (const auto& [p, informational] : selectedProfiles(c, selected)) {
    for (int n : passesOf(c, p)) {
      runs.setCorePasses(n);
      keys.push_back(runs.keyOf(p, dt));
      if (!c.reference.empty()) keys.push_back(runs.keyOf(c.reference, dt));
    }
    runs.setCorePasses(0);
  }
  return keys;
}

std::vector<Row> evaluateCheck(const SceneFile& file, std::size_t index, RunCache& runs,
                               const std::vector<std::string>& selected) {
  const CheckSpec& c = file.checks[index];
  std::vector<Row> rows;
  runs.setWindow(c.until);
  for (const auto& [p, informational] : selectedProfiles(c, selected)) {
    std::vector<Row> r = rowsFor(file, index, runs, p, informational);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  runs.setWindow(0.0);
  return rows;
}

}  // namespace pba::crosscheck
