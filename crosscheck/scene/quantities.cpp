// SPDX-License-Identifier: MIT
// Quantities of checks' expressions (quantities.h).
#include "crosscheck/scene/quantities.h"

#include <cmath>
#include <cstdio>

#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/metrics/metrics.h"
#include "crosscheck/metrics/metrics_oscillator.h"
#include "crosscheck/oracle/analytic_rigid.h"

namespace pba::crosscheck {

std::map<std::string, double> sceneQuantities(const Scene& s, std::size_t body, double dt) {
  std::map<std::string, double> v = {{"dt", dt},
                                     {"g", s.gravity.norm()},
                                     {"duration", s.duration()},
                                     {"m", s.bodies[body].mass},
                                     {"v_rest", restSpeed(s, body, dt)}};
  const HeightFrame f = HeightFrame::of(s, body);
  BodyState initial;
  initial.position = s.bodies[body].position;
  v["h0"] = f.height(initial);
  v["e"] = s.planes.empty() ? 1.0 : s.material(s.bodies[body].name, s.planes.front().name).restitution;
  if (isRigid2D(s.bodies[body])) {  // F19 inertia and the constant angular acceleration of the body's couples
    const double alpha = RigidEventSimulation::angularAcceleration(s, body);
    v["alpha"] = alpha;
    v["omega0"] = s.bodies[body].angularVelocity;
  }
  v["pi"] = M_PI;
  if (s.hasPairForces()) {  // F8, F9: the body's oscillator or orbit, when it has one
    if (const std::optional<Oscillator> o = Oscillator::of(s, body, nullptr)) {
      v["omega"] = o->omega;
      v["zeta"] = o->zeta;
      v["amplitude"] = o->amplitude;
    }
  }
  return v;
}

const char* fieldName(ExprField field) {
  switch (field) {
    case ExprField::Expected: return "expected";
    case ExprField::Offset: return "offset";
    default: return "tolerance";
  }
}

QuantityScope quantityScope(const Scene& s, const CheckSpec& c, ExprField field) {
  QuantityScope scope;
  if (field == ExprField::Offset) {
    scope.perItem = {"t"};  // the time of each sample the offset is taken at
  } else {
    const std::vector<std::string>& item = metricItemQuantities(c.metric);
    scope.perItem.insert(item.begin(), item.end());
    if (field == ExprField::Tolerance) scope.perItem.insert("expected");
  }
  std::size_t body = 0;  // scene-wide metrics: body 0 lends its quantities (checks.cpp)
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (s.bodies[i].name == c.body) body = i;
  if (s.bodies.empty()) return scope;
  for (const auto& [name, value] : sceneQuantities(s, body, s.timeStep))
    if (!scope.perItem.count(name)) scope.fixed[name] = value;
  return scope;
}

namespace {
std::string number(double v) {
  if (std::isnan(v)) return "nan";  // never "-nan": 0/0 has its sign bit set on x86
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

std::string quantityMeaning(const std::string& name) {
  for (const Quantity& q : knownQuantities())
    if (name == q.name) return q.meaning;
  return "unknown";
}

std::string valuesOf(const Expr& e, const std::map<std::string, double>& vars) {
  std::string out;
  for (const std::string& name : e.variables()) {
    const auto it = vars.find(name);
    if (it != vars.end()) out += (out.empty() ? "" : ", ") + name + " = " + number(it->second);
  }
  return out;
}

std::string valueProblem(ExprField field, const std::string& text, double value, const std::string& with) {
  const bool tolerance = field == ExprField::Tolerance;
  if (std::isfinite(value) && !(tolerance && value < 0.0)) return {};
  const std::string rule = tolerance ? "a tolerance must be a finite number >= 0"
                                     : std::string("an ") + (field == ExprField::Offset ? "offset" : "expected value") +
                                           " must be a finite number";
  return "evaluates to " + number(value) + " (\"" + text + "\"" + (with.empty() ? "" : " with " + with) + "); " + rule;
}

std::optional<double> evaluateField(const Expr& e, const std::map<std::string, double>& vars, ExprField field,
                                    std::string* why) {
  for (const std::string& name : e.variables()) {
    if (vars.count(name)) continue;
    // After checkExpressions only an item's quantity can be missing: the run did not produce that item.
    *why = std::string(fieldName(field)) + " \"" + e.text() + "\" uses " + name + " (" + quantityMeaning(name) +
           "), which is undefined: the run produced no such item" +
           (name == "v_impact" ? " (no impact happened: nothing moved, or nothing hit)" : "");
    return std::nullopt;
  }
  const double value = e.eval(vars);
  const std::string problem = valueProblem(field, e.text(), value, valuesOf(e, vars));
  if (problem.empty()) return value;
  *why = std::string(fieldName(field)) + ": " + problem;
  return std::nullopt;
}

}  // namespace pba::crosscheck
