// SPDX-License-Identifier: MIT
// Recursive-descent parser for tolerance expressions (grammar in expr.h).
#include "crosscheck/scene/expr.h"

#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

namespace pba::crosscheck {

const std::vector<Quantity>& knownQuantities() {
  static const std::vector<Quantity> q = {
      {"dt", "time step of the run, s"},
      {"g", "magnitude of gravity, m/s^2"},
      {"t", "time of the compared item or sample, s"},
      {"v_impact", "reference's impact speed for this item, m/s"},
      {"h0", "drop height of the body's lowest point above the plane at t = 0, m"},
      {"k", "index of the item (1 = first apex or impact)"},
      {"duration", "duration of the scene, s"},
      {"e", "restitution of the body against its plane"},
      {"m", "mass of the body, kg"},
      {"v_rest", "speed below which a body counts as at rest: (2 e / (1 - e) + 2) g dt, m/s"},
      {"expected", "the reference value of this item (for relative tolerances)"},
      {"alpha", "box or polygon: angular acceleration of its couples, sum of (point x force) / I_G, rad/s^2 (F18-F20)"},
      {"omega0", "box or polygon: angular velocity at t = 0, rad/s"},
      {"omega",
       "body on a spring (F8): natural angular frequency sqrt(k/m), rad/s; in an orbit (F9): Kepler's "
       "rate sqrt(G (m1 + m2) / r0^3), rad/s"},
      {"zeta", "body on a spring to an anchor: damping ratio c / (2 sqrt(k m)) of its F7 coefficient c (0 without)"},
      {"amplitude", "body on a spring: the oscillation's envelope at t = 0 about its equilibrium, m; orbit: r0, m"},
      {"pi", "3.14159..."},
  };
  return q;
}

struct Expr::Node {
  char op = 0;  // 'n' number, 'v' variable, 'f' function, or + - * / ^ and 'u' (unary minus)
  double value = 0.0;
  std::string name;
  std::vector<std::shared_ptr<const Node>> args;
};

namespace {
using NodeP = std::shared_ptr<const Expr::Node>;

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}
  NodeP parseAll() {
    // Bounded so that parsing, evaluating and freeing the tree never recurse deep enough to overflow the stack
    // (found by fuzzing: 10^4 nested parentheses or unary minuses). Every tolerance of the suite is under 200.
    if (s_.size() > kMaxLength)
      throw std::invalid_argument("expression of " + std::to_string(s_.size()) + " characters: at most " +
                                  std::to_string(kMaxLength) + " are allowed");
    NodeP n = sum();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("column " + std::to_string(i_ + 1) + " of expression \"" + s_ + "\": " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static NodeP make(char op, std::vector<NodeP> args) {
    auto n = std::make_shared<Expr::Node>();
    n->op = op;
    n->args = std::move(args);
    return n;
  }
  NodeP sum() {
    NodeP l = product();
    for (;;) {
      if (eat('+')) l = make('+', {l, product()});
      else if (eat('-')) l = make('-', {l, product()});
      else return l;
    }
  }
  NodeP product() {
    NodeP l = unary();
    for (;;) {
      if (eat('*')) l = make('*', {l, unary()});
      else if (eat('/')) l = make('/', {l, unary()});
      else return l;
    }
  }
  NodeP unary() {
    const Nest nest(*this);
    if (eat('-')) return make('u', {unary()});
    if (eat('+')) return unary();
    return power();
  }
  // Nesting depth of unary operators and parentheses (each goes through unary() once), at most kMaxDepth.
  struct Nest {
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth) p_.fail("nested more than " + std::to_string(kMaxDepth) + " levels deep");
    }
    ~Nest() { --p_.depth_; }
    Parser& p_;
  };
  static constexpr std::size_t kMaxLength = 1000;
  static constexpr int kMaxDepth = 100;
  int depth_ = 0;
  NodeP power() {
    NodeP base = atom();
    if (eat('^')) return make('^', {base, unary()});  // right-associative
    return base;
  }
  NodeP atom() {
    skip();
    if (i_ >= s_.size()) fail("expected a number, a name or '('");
    const char c = s_[i_];
    if (eat('(')) {  // nested through unary(), which counts the depth
      NodeP n = sum();
      if (!eat(')')) fail("expected ')'");
      return n;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    fail("unexpected '" + std::string(1, c) + "'");
  }
  NodeP number() {
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("bad number");
    i_ += static_cast<std::size_t>(end - begin);
    auto n = std::make_shared<Expr::Node>();
    n->op = 'n';
    n->value = v;
    return n;
  }
  NodeP name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
    auto n = std::make_shared<Expr::Node>();
    n->name = s_.substr(start, i_ - start);
    if (eat('(')) {
      static const std::set<std::string> fns = {"sqrt", "abs",  "log",  "exp", "sin",
                                                "cos",  "atan", "asin", "min", "max"};
      if (!fns.count(n->name))
        fail("unknown function '" + n->name + "' (sqrt, abs, log, exp, sin, cos, atan, asin, min, max)");
      n->op = 'f';
      n->args.push_back(sum());
      while (eat(',')) n->args.push_back(sum());
      if (!eat(')')) fail("expected ')'");
      const std::size_t want = (n->name == "min" || n->name == "max") ? 2 : 1;
      if (n->args.size() != want) fail(n->name + "() takes " + std::to_string(want) + " argument(s)");
      return n;
    }
    n->op = 'v';
    return n;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

double evalNode(const Expr::Node& n, const std::map<std::string, double>& vars) {
  auto arg = [&](std::size_t k) { return evalNode(*n.args[k], vars); };
  switch (n.op) {
    case 'n': return n.value;
    case 'v': {
      auto it = vars.find(n.name);
      if (it == vars.end()) throw std::invalid_argument("quantity '" + n.name + "' is not defined for this metric");
      return it->second;
    }
    case 'u': return -arg(0);
    case '+': return arg(0) + arg(1);
    case '-': return arg(0) - arg(1);
    case '*': return arg(0) * arg(1);
    case '/': return arg(0) / arg(1);
    case '^': return std::pow(arg(0), arg(1));
    case 'f':
      if (n.name == "sqrt") return std::sqrt(arg(0));
      if (n.name == "abs") return std::fabs(arg(0));
      if (n.name == "log") return std::log(arg(0));
      if (n.name == "exp") return std::exp(arg(0));
      if (n.name == "sin") return std::sin(arg(0));
      if (n.name == "cos") return std::cos(arg(0));
      if (n.name == "atan") return std::atan(arg(0));
      if (n.name == "asin") return std::asin(arg(0));
      if (n.name == "min") return std::fmin(arg(0), arg(1));
      return std::fmax(arg(0), arg(1));
  }
  throw std::logic_error("bad expression node");
}

void collect(const Expr::Node& n, std::set<std::string>& out) {
  if (n.op == 'v') out.insert(n.name);
  for (const auto& a : n.args) collect(*a, out);
}
}  // namespace

Expr Expr::parse(const std::string& text) {
  Expr e;
  e.text_ = text;
  Parser p(text);
  e.root_ = p.parseAll();
  return e;
}

double Expr::eval(const std::map<std::string, double>& vars) const { return evalNode(*root_, vars); }

std::vector<std::string> Expr::variables() const {
  std::set<std::string> s;
  collect(*root_, s);
  return {s.begin(), s.end()};
}

}  // namespace pba::crosscheck
