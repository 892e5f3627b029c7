// SPDX-License-Identifier: MIT
// Fields that hold a check expression (expected, offset, tolerance): parsed, their names checked, kept as text.
#include "crosscheck/scene/loader_fields.h"

#include <cmath>

#include "crosscheck/scene/expr.h"

namespace pba::crosscheck::detail {

namespace {
// Every name `e` uses must be a known quantity (which ones a check defines is checked once the scene is read:
// checkExpressions); an expression of numbers alone is evaluated now and must give a value `field` takes.
bool checkExpression(const TableReader& r, ExprField field, const std::string& text, const Expr& e) {
  const std::string key = fieldName(field);
  std::vector<std::string> known;
  for (const Quantity& q : knownQuantities()) known.push_back(q.name);
  bool ok = true;
  for (const std::string& v : e.variables()) {
    if (std::find(known.begin(), known.end(), v) != known.end()) continue;
    std::string hint = suggest(v, known);
    if (hint.empty()) hint = " (known: " + joinNames(known) + ")";
    r.report(key, "unknown quantity '" + v + "' in \"" + text + "\"" + hint);
    ok = false;
  }
  if (!ok || !e.variables().empty()) return ok;
  const std::string problem = valueProblem(field, text, e.eval({}));
  if (!problem.empty()) r.report(key, problem);
  return problem.empty();
}
}  // namespace

std::optional<std::string> readExpression(const TableReader& r, ExprField field, bool required) {
  const std::string key = fieldName(field);
  const toml::node* n = r.find(key, required);
  if (!n) return std::nullopt;
  if (n->is_number()) {
    const std::optional<double> v = r.number(key, true, field == ExprField::Tolerance ? kNonNegative : Range{});
    return v ? std::optional<std::string>(formatShortest(*v)) : std::nullopt;
  }
  if (!n->is_string()) {
    r.report(key, "expected an expression (a string) or a number, found " + typeName(*n));
    return std::nullopt;
  }
  const std::string text = n->as_string()->get();
  try {
    if (!checkExpression(r, field, text, Expr::parse(text))) return std::nullopt;
  } catch (const std::invalid_argument& e) {
    r.report(key, std::string("bad expression: ") + e.what());  // e.what() names the column in the text
    return std::nullopt;
  }
  return text;
}

}  // namespace pba::crosscheck::detail
