// SPDX-License-Identifier: MIT
// The named quantities an expression of a check (expected, offset, tolerance) may use, and which of them a check
// defines: the scene's, fixed before the run, and its metric's, set per item at run time.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/api/scene.h"
#include "crosscheck/scene/expr.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// The scene's quantities for `body` at time step dt: dt, g, duration, m, v_rest, h0, e, pi; alpha and omega0 for
/// a box or polygon; omega, zeta and amplitude for a body on a spring or in an orbit (F8, F9).
std::map<std::string, double> sceneQuantities(const Scene& s, std::size_t body, double dt);

/// The expressions of a check.
enum class ExprField { Expected, Offset, Tolerance };
const char* fieldName(ExprField field);

/// What an expression of a check can use: `fixed` is known before the run (the scene's quantities that no item
/// overrides), `perItem` only once the metric has measured (its item quantities; `expected` in a tolerance; `t`,
/// the sample's time, in an offset).
struct QuantityScope {
  std::map<std::string, double> fixed;
  std::set<std::string> perItem;
  bool defines(const std::string& name) const { return fixed.count(name) || perItem.count(name); }
};
/// The scope of `field` of check `c` in scene `s` (body 0 lends its quantities to a scene-wide metric).
QuantityScope quantityScope(const Scene& s, const CheckSpec& c, ExprField field);

/// "evaluates to inf (\"1/0\"); a tolerance must be a finite number >= 0", or "" when `value` is one `field` takes.
/// The meaning of a quantity, as knownQuantities() gives it.
std::string quantityMeaning(const std::string& name);
/// `with` lists the quantities' values ("g = 9.81, dt = 0.001"; valuesOf), if any.
std::string valueProblem(ExprField field, const std::string& text, double value, const std::string& with = "");
/// "g = 9.81, dt = 0.001": the values `vars` gives the quantities `e` uses.
std::string valuesOf(const Expr& e, const std::map<std::string, double>& vars);
/// Evaluates `e`; nullopt with the reason in *why when a quantity it uses is undefined here (an item the run did not
/// produce has none of its quantities: no v_impact without an impact) or the value is not finite (or, for a
/// tolerance, negative).
std::optional<double> evaluateField(const Expr& e, const std::map<std::string, double>& vars, ExprField field,
                                    std::string* why);

}  // namespace pba::crosscheck
