// SPDX-License-Identifier: MIT
// Typed reads of TOML tables for the scene loader (docs/bad-inputs.md: every problem, with its place).
#include "crosscheck/scene/loader_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cstdlib>

#include "crosscheck/scene/expr.h"

namespace pba::crosscheck::detail {

SourcePos posOf(const toml::source_region& region) {
  return SourcePos{static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

std::string typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

std::string formatShortest(double v) {
  char buf[32];
  // A whole number as the user wrote it ("80", not "8e+01"), up to where %g would switch to an exponent anyway.
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {
// Levenshtein distance over bytes (keys are ASCII).
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::size_t commonPrefix(std::string_view a, std::string_view b) {
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n]) ++n;
  return n;
}
}  // namespace

std::string suggest(std::string_view word, const std::vector<std::string>& candidates) {
  // The closest by edit distance among those near enough; ties go to the longer shared prefix. Names longer than
  // kMaxSuggested get no suggestion: the distance costs the product of the lengths (found by fuzzing: thousands of
  // bodies with names of 10^4 characters took minutes), and nobody mistypes such a name.
  constexpr std::size_t kMaxSuggested = 64;
  if (word.size() > kMaxSuggested) return "";
  const std::string* best = nullptr;
  std::size_t bestDist = 0, bestPrefix = 0;
  for (const std::string& c : candidates) {
    if (c.size() > kMaxSuggested) continue;
    const std::size_t d = editDistance(word, c), p = commonPrefix(word, c);
    if (d > 2 && p < 3) continue;
    if (!best || d < bestDist || (d == bestDist && p > bestPrefix)) {
      best = &c;
      bestDist = d;
      bestPrefix = p;
    }
  }
  return best ? "; did you mean '" + *best + "'?" : "";
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string fileNameProblem(const std::string& name) {
  const std::string rule = "names use at most " + std::to_string(kMaxNameLength) +
                           " of the characters A-Z a-z 0-9 _ . - and do not start with a dot (the report names files "
                           "and folders after them)";
  if (name.size() > kMaxNameLength)
    return "is " + std::to_string(name.size()) + " characters long; " + rule;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) && c < 0x80) continue;
    if (c == '_' || c == '.' || c == '-') continue;
    char shown[16];
    if (c >= 0x21 && c < 0x7f) std::snprintf(shown, sizeof shown, "'%c'", c);
    else std::snprintf(shown, sizeof shown, "byte 0x%02x", c);
    return "'" + name + "' has the character " + shown + "; " + rule;
  }
  if (!name.empty() && name[0] == '.') return "'" + name + "' starts with a dot; " + rule;
  return "";
}

std::string format15(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string stepsProblem(double length, double dt, const std::string& what, long long* steps) {
  constexpr double kStepSlack = 1e-6;  // relative miss of length/dt from a whole number that is round-off
  const double n = length / dt;
  if (n > kMaxSteps) return what + " / dt = " + format15(n) + " steps, more than the limit of 1e8";
  const double whole = std::round(n);
  if (std::fabs(n - whole) > kStepSlack * n)
    return "is not a whole number of time steps (" + what + " / dt = " + format15(n) + ")";
  *steps = static_cast<long long>(whole);
  return "";
}

void Problems::add(SourcePos pos, const std::string& key, const std::string& message) {
  const std::string where = path_ + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column);
  items_.push_back({pos, where + ": " + key + ": " + message});
}

std::vector<std::string> Problems::sorted() const {
  std::vector<Item> items = items_;
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.column < b.pos.column;
  });
  std::vector<std::string> out;
  for (const Item& i : items) out.push_back(i.text);
  return out;
}

std::string Range::describe() const {
  if (std::isfinite(hi)) return "must be in [" + formatShortest(lo) + ", " + formatShortest(hi) + "]";
  return std::string("must be ") + (loOpen ? "> " : ">= ") + formatShortest(lo);
}

std::optional<double> readNumber(const toml::node& node, const std::string& key, Problems& problems) {
  double v = 0.0;
  if (const auto* i = node.as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = node.as_floating_point())
    v = f->get();
  else {
    problems.add(posOf(node.source()), key, "expected a number, found " + typeName(node));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    problems.add(posOf(node.source()), key, "must be finite, found " + formatShortest(v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> readString(const toml::node& node, const std::string& key, Problems& problems) {
  if (const auto* s = node.as_string()) return s->get();
  problems.add(posOf(node.source()), key, "expected a string, found " + typeName(node));
  return std::nullopt;
}

bool checkChoice(const std::string& value, SourcePos pos, const std::string& key,
                 const std::vector<std::string>& options, const std::string& what, Problems& problems) {
  if (std::find(options.begin(), options.end(), value) != options.end()) return true;
  std::string hint = suggest(value, options);
  if (hint.empty()) hint = " (one of: " + joinNames(options) + ")";
  problems.add(pos, key, "unknown " + what + " '" + value + "'" + hint);
  return false;
}

void TableReader::rejectUnknown(const std::vector<std::string>& known,
                                const std::vector<std::string>& elsewhere) const {
  for (auto&& [k, v] : table_) {
    const std::string name(k.str());
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    if (std::find(elsewhere.begin(), elsewhere.end(), name) != elsewhere.end()) continue;
    std::string hint = suggest(name, known);
    if (hint.empty()) hint = " (known keys here: " + joinNames(known) + ")";
    problems_.add(posOf(k.source()), keyOf(name), "unknown key" + hint);
  }
}

const toml::node* TableReader::find(std::string_view key, bool required) const {
  const toml::node* n = table_.get(key);
  if (!n && required) report(key, "missing required key");
  return n;
}

std::optional<std::string> TableReader::string(std::string_view key, bool required, bool nonEmpty) const {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  std::optional<std::string> s = readString(*n, keyOf(key), problems_);
  if (s && nonEmpty && s->empty()) {
    report(key, "must not be empty");
    return std::nullopt;
  }
  return s;
}

std::optional<double> TableReader::number(std::string_view key, bool required, const Range& range) const {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  std::optional<double> v = readNumber(*n, keyOf(key), problems_);
  if (v && !range.contains(*v)) {
    report(key, range.describe() + ", found " + formatShortest(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> TableReader::boolean(std::string_view key, bool required) const {
  const toml::node* n = find(key, required);
  if (!n) return std::nullopt;
  if (const auto* b = n->as_boolean()) return b->get();
  report(key, "expected true or false, found " + typeName(*n));
  return std::nullopt;
}

std::optional<long long> readInteger(const toml::node& node, const std::string& key, long long lo, long long hi,
                                     Problems& problems, std::string_view why) {
  const auto* i = node.as_integer();
  if (!i) {
    problems.add(posOf(node.source()), key, "expected an integer, found " + typeName(node));
    return std::nullopt;
  }
  const long long v = i->get();
  if (v < lo || v > hi) {
    // The whole range, both ends: "must be >= 1" read wrong for 9223372036854775807, which is too large.
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    problems.add(posOf(node.source()), key,
                 std::string(v > hi ? "too large: " : "") + "must be in " + range + ", found " + std::to_string(v) +
                     (why.empty() ? "" : "; " + std::string(why)));
    return std::nullopt;
  }
  return v;
}

std::optional<long long> TableReader::integer(std::string_view key, bool required, long long lo, long long hi,
                                              std::string_view why) const {
  const toml::node* n = find(key, required);
  return n ? readInteger(*n, keyOf(key), lo, hi, problems_, why) : std::nullopt;
}

const toml::array* TableReader::arrayField(std::string_view key, bool required, const std::string& expected) const {
  const toml::node* n = find(key, required);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a) report(key, "expected " + expected + ", found " + typeName(*n));
  return a;
}

namespace {
// Reads every element (so that each bad one is reported); the result only if all are good.
template <class T, class ReadElement>
std::optional<std::vector<T>> readElements(const toml::array& a, const std::string& key, ReadElement read) {
  std::vector<T> out;
  bool ok = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::optional<T> x = read(a[i], key + "[" + std::to_string(i) + "]");
    ok = ok && x.has_value();
    if (x) out.push_back(*x);
  }
  return ok ? std::optional<std::vector<T>>(std::move(out)) : std::nullopt;
}
}  // namespace

namespace {
// Exactly `n` finite numbers from `node` (an array), or nothing with the problem reported.
std::optional<std::vector<double>> readNumbers(const toml::node& node, const std::string& key, std::size_t n,
                                               Problems& problems) {
  const toml::array* a = node.as_array();
  const std::string count = std::to_string(n);
  if (!a) {
    problems.add(posOf(node.source()), key, "expected an array of " + count + " numbers, found " + typeName(node));
    return std::nullopt;
  }
  if (a->size() != n) {
    problems.add(posOf(node.source()), key, "expected " + count + " numbers, found " + std::to_string(a->size()));
    return std::nullopt;
  }
  return readElements<double>(
      *a, key, [&](const toml::node& e, const std::string& k) { return readNumber(e, k, problems); });
}
}  // namespace

std::optional<Vec3> readVec3(const toml::node& node, const std::string& key, Problems& problems) {
  const std::optional<std::vector<double>> v = readNumbers(node, key, 3, problems);
  return v ? std::optional<Vec3>(Vec3((*v)[0], (*v)[1], (*v)[2])) : std::nullopt;
}

std::optional<Vec2> readVec2(const toml::node& node, const std::string& key, Problems& problems) {
  const std::optional<std::vector<double>> v = readNumbers(node, key, 2, problems);
  return v ? std::optional<Vec2>(Vec2((*v)[0], (*v)[1])) : std::nullopt;
}

std::optional<Vec2> TableReader::vec2(std::string_view key, bool required) const {
  const toml::node* n = find(key, required);
  return n ? readVec2(*n, keyOf(key), problems_) : std::nullopt;
}

std::optional<std::vector<Vec2>> TableReader::vec2s(std::string_view key, bool required, std::size_t minCount) const {
  const toml::array* a = arrayField(key, required, "an array of points ([x, y] each)");
  if (!a) return std::nullopt;
  if (a->size() < minCount) {
    report(key, "expected at least " + std::to_string(minCount) + " points, found " + std::to_string(a->size()));
    return std::nullopt;
  }
  return readElements<Vec2>(
      *a, keyOf(key), [&](const toml::node& e, const std::string& k) { return readVec2(e, k, problems_); });
}

std::optional<Vec3> TableReader::vec3(std::string_view key, bool required) const {
  const toml::node* n = find(key, required);
  return n ? readVec3(*n, keyOf(key), problems_) : std::nullopt;
}

std::optional<std::vector<Vec3>> TableReader::vec3s(std::string_view key, bool required, std::size_t count) const {
  const std::string expected = "an array of " + std::to_string(count) + " points ([x, y, z] each)";
  const toml::array* a = arrayField(key, required, expected);
  if (!a) return std::nullopt;
  if (a->size() != count) {
    report(key, "expected " + std::to_string(count) + " points, found " + std::to_string(a->size()));
    return std::nullopt;
  }
  return readElements<Vec3>(
      *a, keyOf(key), [&](const toml::node& e, const std::string& k) { return readVec3(e, k, problems_); });
}

std::optional<std::vector<int>> TableReader::integers(std::string_view key, bool required, bool nonEmpty, int lo,
                                                      int hi, std::string_view why) const {
  const toml::array* a = arrayField(key, required, "an array of integers");
  if (!a) return std::nullopt;
  if (nonEmpty && a->empty()) {
    report(key, "must not be empty");
    return std::nullopt;
  }
  return readElements<int>(*a, keyOf(key), [&](const toml::node& e, const std::string& k) {
    const std::optional<long long> v = readInteger(e, k, lo, hi, problems_, why);
    return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
  });
}

std::optional<std::vector<std::string>> TableReader::strings(std::string_view key, bool required, bool nonEmpty) const {
  const toml::array* a = arrayField(key, required, "an array of strings");
  if (!a) return std::nullopt;
  if (nonEmpty && a->empty()) {
    report(key, "must not be empty");
    return std::nullopt;
  }
  return readElements<std::string>(
      *a, keyOf(key), [&](const toml::node& e, const std::string& k) { return readString(e, k, problems_); });
}

std::optional<std::vector<double>> TableReader::numbers(std::string_view key, bool required, const Range& range) const {
  const toml::array* a = arrayField(key, required, "an array of numbers");
  if (!a) return std::nullopt;
  return readElements<double>(*a, keyOf(key), [&](const toml::node& e, const std::string& k) {
    std::optional<double> x = readNumber(e, k, problems_);
    if (x && !range.contains(*x)) {
      problems_.add(posOf(e.source()), k, range.describe() + ", found " + formatShortest(*x));
      x.reset();
    }
    return x;
  });
}

std::string TableReader::keyOf(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

SourcePos TableReader::posOfField(std::string_view key) const {
  const toml::node* n = table_.get(key);
  return n ? posOf(n->source()) : pos_;
}

SourcePos TableReader::posOfElement(std::string_view key, std::size_t i) const {
  const toml::node* n = table_.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  return a && i < a->size() ? posOf((*a)[i].source()) : posOfField(key);
}

void TableReader::report(std::string_view key, const std::string& message) const {
  problems_.add(posOfField(key), keyOf(key), message);
}

void ObjectNames::claim(const TableReader& r, const std::string& name, const std::string& kind) {
  const auto [found, added] = objects_.emplace(name, Entry{r.prefix(), kind});
  if (!added) r.report("name", "duplicate name '" + name + "' (already used by " + found->second.owner + ")");
}

const ObjectNames::Entry* ObjectNames::find(const std::string& name) const {
  const auto found = objects_.find(name);
  return found == objects_.end() ? nullptr : &found->second;
}

bool ObjectNames::isBody(const std::string& name) const {
  const Entry* e = find(name);
  return e && e->kind == "body";
}

std::vector<std::string> ObjectNames::all() const {
  std::vector<std::string> out;
  for (const auto& entry : objects_) out.push_back(entry.first);
  return out;
}

std::vector<std::string> ObjectNames::bodies() const {
  std::vector<std::string> out;
  for (const auto& entry : objects_)
    if (entry.second.kind == "body") out.push_back(entry.first);
  return out;
}

bool checkObject(const TableReader& r, std::string_view key, std::size_t i, const std::string& name,
                 const ObjectNames& names) {
  if (names.find(name)) return true;
  const std::vector<std::string> all = names.all();
  std::string hint = suggest(name, all);
  if (hint.empty()) hint = all.empty() ? " (the scene has no objects)" : " (objects: " + joinNames(all) + ")";
  r.problems().add(r.posOfElement(key, i), r.keyOf(key) + "[" + std::to_string(i) + "]",
                   "unknown object '" + name + "'" + hint);
  return false;
}

bool checkBody(const TableReader& r, std::string_view key, const std::string& name, const ObjectNames& names) {
  if (names.isBody(name)) return true;
  if (const ObjectNames::Entry* e = names.find(name)) {
    r.report(key, "'" + name + "' is a " + e->kind + " (" + e->owner + "), not a body");
    return false;
  }
  const std::vector<std::string> bodies = names.bodies();
  std::string hint = suggest(name, bodies);
  if (hint.empty()) hint = bodies.empty() ? " (the scene has no bodies)" : " (bodies: " + joinNames(bodies) + ")";
  r.report(key, "unknown body '" + name + "'" + hint);
  return false;
}

std::optional<PairKey> readObjectPair(const TableReader& r, std::string_view key, const ObjectNames& names) {
  const std::optional<std::vector<std::string>> v = r.strings(key, true, false);
  if (!v) return std::nullopt;
  if (v->size() != 2) {
    r.report(key, "expected 2 object names, found " + std::to_string(v->size()));
    return std::nullopt;
  }
  const bool first = checkObject(r, key, 0, (*v)[0], names);
  const bool second = checkObject(r, key, 1, (*v)[1], names);
  if (!first || !second) return std::nullopt;
  const std::string &a = (*v)[0], &b = (*v)[1];
  if (a == b) {
    r.report(key, "names '" + a + "' twice; a pair needs two different objects");
    return std::nullopt;
  }
  if (!names.isBody(a) && !names.isBody(b)) {
    r.report(key, "both are static: they never collide ('" + a + "' is a " + names.find(a)->kind + ", '" + b +
                      "' a " + names.find(b)->kind + ")");
    return std::nullopt;
  }
  return std::minmax(a, b);
}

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
