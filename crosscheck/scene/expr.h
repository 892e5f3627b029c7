// SPDX-License-Identifier: MIT
// Tolerance expressions: numbers, named quantities, + - * / ^, parentheses, sqrt abs log exp sin cos atan asin min max.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pba::crosscheck {

/// Named quantities a tolerance or an expected value may use, with their meaning and unit.
struct Quantity {
  const char* name;
  const char* meaning;
};
/// dt, g, t, v_impact, h0, k, duration, e, m, v_rest, expected, alpha, omega0, omega, zeta, amplitude, pi: see the
/// expressions table of docs/scenes.md.
const std::vector<Quantity>& knownQuantities();

/// A parsed expression. Parse errors throw std::invalid_argument with the column (1-based) in the text.
class Expr {
 public:
  static Expr parse(const std::string& text);
  /// Evaluates; a variable missing from `vars` throws std::invalid_argument naming it.
  double eval(const std::map<std::string, double>& vars) const;
  /// Variables the expression uses, sorted.
  std::vector<std::string> variables() const;
  const std::string& text() const { return text_; }

  struct Node;

 private:
  std::string text_;
  std::shared_ptr<const Node> root_;
};

}  // namespace pba::crosscheck
