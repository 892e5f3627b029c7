// SPDX-License-Identifier: MIT
// Typed reads of TOML values and of the fields of one table (TableReader): numbers, strings, integers, vectors
// and arrays of them, each problem recorded with its place.
#include "crosscheck/scene/loader_fields.h"

#include <algorithm>
#include <cmath>

namespace pba::crosscheck::detail {

std::optional<double> readNumber(const toml::node& node, const std::string& key, Problems& problems) {
  double v = 0.0;
  if (const auto* i = node.as_integer()) v = static_cast<double>(i->get());
  else if (const auto* f = node.as_floating_point()) v = f->get();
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
  return readElements<double>(*a, key,
                              [&](const toml::node& e, const std::string& k) { return readNumber(e, k, problems); });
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
  return readElements<Vec2>(*a, keyOf(key),
                            [&](const toml::node& e, const std::string& k) { return readVec2(e, k, problems_); });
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
  return readElements<Vec3>(*a, keyOf(key),
                            [&](const toml::node& e, const std::string& k) { return readVec3(e, k, problems_); });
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

}  // namespace pba::crosscheck::detail
