// SPDX-License-Identifier: MIT
// The wording of the loader's problems: where (posOf), TOML type names, numbers as text, "did you mean"
// suggestions, names that cannot name a file, run lengths that are no whole number of steps; Problems, Range.
#include "crosscheck/scene/loader_fields.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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
  if (name.size() > kMaxNameLength) return "is " + std::to_string(name.size()) + " characters long; " + rule;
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

}  // namespace pba::crosscheck::detail
