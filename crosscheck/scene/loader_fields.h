// SPDX-License-Identifier: MIT
// Typed reads of TOML tables for the scene loader: every problem is recorded with its place, none thrown.
// Defined in loader_problems.cpp (the wording of problems: Problems, Range, suggestions, name and step-count
// problems), table_reader.cpp (typed values, TableReader), object_names.cpp (ObjectNames and the fields that name
// objects) and expression_fields.cpp (readExpression).
#pragma once
#include <toml++/toml.h>

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/api/math.h"
#include "crosscheck/scene/quantities.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck::detail {

/// Limits of the counts a scene file gives (issue 12: nothing unbounded); each message states its limit and why.
inline constexpr double kMaxSteps = 1e8;             ///< steps per run; more is a typo in dt or duration, not a scene
inline constexpr int kMaxCollisionPasses = 1000;     ///< F16 sweeps per step ([core] collision_passes, passes)
inline constexpr int kMaxCheckCount = 1000;          ///< items a check compares (count): a row of checks.csv each
inline constexpr std::size_t kMaxSweepEntries = 20;  ///< entries of dts and of passes: each is a run of its own
inline constexpr std::size_t kMaxQuantities = 100;   ///< entries of quantities
inline constexpr std::size_t kMaxTables = 10000;     ///< tables of one [[array]]: bodies, checks, springs, …
inline constexpr std::size_t kMaxNameLength = 64;    ///< characters of a scene or body name
inline constexpr std::size_t kMaxPolygonVertices = 256;  ///< points of a polygon's outline
inline constexpr const char* kPassesWhy =
    "each pass sweeps every contact pair once more per step; stacks settle within a few tens, and more passes only "
    "multiply the run time";

/// Why a scene or body name cannot name a file, or "" if it can: the characters A-Z a-z 0-9 _ . -, at most
/// kMaxNameLength of them, not starting with a dot (".." would be the report's parent folder). The report writes
/// files and folders named after scenes and bodies (plots/<scene>_trajectory.svg, trajectories/<scene>/).
std::string fileNameProblem(const std::string& name);

/// Why a run of `length` seconds at time step `dt` is not a whole number of steps (the engines step exactly dt), or
/// "" with *steps set: more than kMaxSteps steps, or a fraction; `what` names the length ("duration").
std::string stepsProblem(double length, double dt, const std::string& what, long long* steps);
/// 15 significant digits: hides the round-off of a quotient or product (1.004 / 0.01 = 100.39999999999999).
std::string format15(double v);

/// Position of a parsed node or key (1-based line and column).
SourcePos posOf(const toml::source_region& region);
/// "an integer", "a string", … for a node's TOML type, as printed in type errors.
std::string typeName(const toml::node& node);
/// Shortest decimal text that reads back to the same double (expected values stored as text).
std::string formatShortest(double v);
/// "; did you mean 'x'?" for the closest candidate (≤ 2 edits or a shared 3-letter prefix), else "".
std::string suggest(std::string_view word, const std::vector<std::string>& candidates);
/// "a, b, c": the candidates joined for "one of …" messages.
std::string joinNames(const std::vector<std::string>& names);

/// Every problem of one input, formatted "path:line:col: key: message".
class Problems {
 public:
  explicit Problems(std::string path) : path_(std::move(path)) {}
  void add(SourcePos pos, const std::string& key, const std::string& message);
  bool empty() const { return items_.empty(); }
  /// The formatted messages, sorted by position (stable: same place keeps the order found).
  std::vector<std::string> sorted() const;

 private:
  struct Item {
    SourcePos pos;
    std::string text;
  };
  std::string path_;
  std::vector<Item> items_;
};

/// Allowed interval of a number; describe() gives the "must be …" text.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  bool loOpen = false;  ///< true: v > lo; false: v >= lo
  double hi = std::numeric_limits<double>::infinity();
  bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && v <= hi; }
  std::string describe() const;
};
inline constexpr Range kPositive{0.0, true};
inline constexpr Range kNonNegative{0.0, false};

/// A number (integer or float, finite) from `node`; reports a type or finiteness problem under `key`.
std::optional<double> readNumber(const toml::node& node, const std::string& key, Problems& problems);
/// A string from `node`; reports a type problem under `key`.
std::optional<std::string> readString(const toml::node& node, const std::string& key, Problems& problems);
/// An integer in [lo, hi] from `node`; a float is a type error. Out of range, the message gives the range and `why`
/// (the reason for the limit), if any.
std::optional<long long> readInteger(const toml::node& node, const std::string& key, long long lo, long long hi,
                                     Problems& problems, std::string_view why = {});
/// Exactly three finite numbers from `node` (an array).
std::optional<Vec3> readVec3(const toml::node& node, const std::string& key, Problems& problems);
/// Exactly two finite numbers from `node` (an array).
std::optional<Vec2> readVec2(const toml::node& node, const std::string& key, Problems& problems);
/// True if `value` is among `options`; otherwise reports "unknown <what> 'value'" with a suggestion.
bool checkChoice(const std::string& value, SourcePos pos, const std::string& key,
                 const std::vector<std::string>& options, const std::string& what, Problems& problems);

/// One TOML table being read: its dotted key (e.g. "bodies[1]"), its place, and where problems go.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string prefix, SourcePos pos, Problems& problems)
      : table_(table), prefix_(std::move(prefix)), pos_(pos), problems_(problems) {}

  /// Reports each key neither in `known` nor in `elsewhere` (keys the caller reports itself), at the key, with the
  /// closest known key (never one of `elsewhere`).
  void rejectUnknown(const std::vector<std::string>& known, const std::vector<std::string>& elsewhere = {}) const;
  /// The node of `key`, or nullptr (reported as missing when `required`).
  const toml::node* find(std::string_view key, bool required) const;
  std::optional<std::string> string(std::string_view key, bool required, bool nonEmpty = false) const;
  std::optional<double> number(std::string_view key, bool required, const Range& range = {}) const;
  std::optional<bool> boolean(std::string_view key, bool required) const;
  /// An integer in [lo, hi]; a float is a type error; `why` is the reason for the limit, printed when it is broken.
  std::optional<long long> integer(std::string_view key, bool required, long long lo, long long hi,
                                   std::string_view why = {}) const;
  /// Exactly three finite numbers.
  std::optional<Vec3> vec3(std::string_view key, bool required) const;
  /// Exactly `count` arrays of three finite numbers (e.g. a triangle's vertices).
  std::optional<std::vector<Vec3>> vec3s(std::string_view key, bool required, std::size_t count) const;
  /// Exactly two finite numbers.
  std::optional<Vec2> vec2(std::string_view key, bool required) const;
  /// At least `minCount` arrays of two finite numbers (e.g. a polygon's vertices).
  std::optional<std::vector<Vec2>> vec2s(std::string_view key, bool required, std::size_t minCount) const;
  /// Integers in [lo, hi]; at least one when `nonEmpty`.
  std::optional<std::vector<int>> integers(std::string_view key, bool required, bool nonEmpty, int lo, int hi,
                                           std::string_view why = {}) const;
  std::optional<std::vector<std::string>> strings(std::string_view key, bool required, bool nonEmpty) const;
  std::optional<std::vector<double>> numbers(std::string_view key, bool required, const Range& range) const;

  /// Dotted key of a field: prefix.key (or key at the top level).
  std::string keyOf(std::string_view key) const;
  /// Position of the field's node, or of this table when the field is absent.
  SourcePos posOfField(std::string_view key) const;
  /// Position of element i of an array field (the field's position if there is no such element).
  SourcePos posOfElement(std::string_view key, std::size_t i) const;
  SourcePos pos() const { return pos_; }
  const std::string& prefix() const { return prefix_; }
  void report(std::string_view key, const std::string& message) const;
  Problems& problems() const { return problems_; }

 private:
  const toml::array* arrayField(std::string_view key, bool required, const std::string& expected) const;

  const toml::table& table_;
  std::string prefix_;
  SourcePos pos_;
  Problems& problems_;
};

/// Object names of a scene: bodies, planes, static spheres and triangles share one namespace.
class ObjectNames {
 public:
  struct Entry {
    std::string owner;  ///< the entry defining it, e.g. "planes[0]"
    std::string kind;   ///< "body", "plane", "static sphere" or "triangle"
  };
  /// Records `name` for the table of `r`; a name already used (by any kind) is reported at r's `name`.
  void claim(const TableReader& r, const std::string& name, const std::string& kind);
  /// The entry of `name`, or nullptr.
  const Entry* find(const std::string& name) const;
  bool isBody(const std::string& name) const;
  std::vector<std::string> all() const;
  std::vector<std::string> bodies() const;

 private:
  std::map<std::string, Entry> objects_;
};
/// True if `name` is an object of any kind; otherwise reports element i of the array field `key`.
bool checkObject(const TableReader& r, std::string_view key, std::size_t i, const std::string& name,
                 const ObjectNames& names);
/// True if `name` is a body; a static object or an unknown name is reported at `key`.
bool checkBody(const TableReader& r, std::string_view key, const std::string& name, const ObjectNames& names);
/// An unordered pair of object names, stored sorted.
using PairKey = std::pair<std::string, std::string>;
/// Two different objects named by the array field `key`, at least one of them a body (two static objects never
/// touch); each problem is reported.
std::optional<PairKey> readObjectPair(const TableReader& r, std::string_view key, const ObjectNames& names);
/// The expression of `field` (key expected, offset or tolerance): Expr::parse, quantities from knownQuantities(),
/// one of numbers alone a finite value (a tolerance >= 0); or a number (a tolerance >= 0); kept as text.
std::optional<std::string> readExpression(const TableReader& r, ExprField field, bool required);

/// Calls fn(reader) for each table of the array of tables `key` ([[key]] in the file).
template <class Fn>
void forEachTable(const toml::table& root, const std::string& key, Problems& problems, Fn fn) {
  const toml::node* n = root.get(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) {
    problems.add(posOf(n->source()), key, "expected an array of tables ([[" + key + "]]), found " + typeName(*n));
    return;
  }
  if (a->size() > kMaxTables) {
    problems.add(posOf(n->source()), key,
                 "has " + std::to_string(a->size()) + " tables, more than the limit of " + std::to_string(kMaxTables) +
                     " (the suite's largest scene has 500 bodies; a run keeps every body at every step)");
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string prefix = key + "[" + std::to_string(i) + "]";
    const toml::node& e = (*a)[i];
    if (const toml::table* t = e.as_table()) fn(TableReader(*t, prefix, posOf(t->source()), problems));
    else problems.add(posOf(e.source()), prefix, "expected a table, found " + typeName(e));
  }
}

/// The ranges every engine can take (loader_values.cpp): a body's mass, a length (a radius, a box's side), a
/// polygon's size, area and corners. Each reports its problem, with the range and the reason, and returns false.
bool checkMass(const TableReader& r, double mass);
bool checkLength(const TableReader& r, std::string_view key, double length);
bool checkPolygonValues(const TableReader& r, const std::vector<Vec2>& vertices);

/// One [[checks]] table (loader_checks.cpp); `names` gives the bodies a check may be taken on, `scene` (read so
/// far: timing and bodies) the duration a sweep's time steps must divide and the shapes of the bodies.
CheckSpec readCheck(const TableReader& r, const ObjectNames& names, const Scene& scene);
/// Once the scene is read: every quantity an expression of a check uses is one its metric and body define, and an
/// expression of quantities fixed before the run (dt, g, m, ...) evaluates to a value its key takes.
void checkExpressions(const Scene& s, const std::vector<CheckSpec>& checks, Problems& problems);

/// Where each body's `position` and each plane's `point` was given (for the whole-scene checks' messages).
struct StartPositions {
  std::vector<SourcePos> bodies, planes;
};
/// Bytes of states one run may keep (every body at every step, for the checks): every profile of a scene is held
/// at once, twelve of them at this size are 3 GB, within a 2-core CI machine's 24 GiB at -j 2.
constexpr double kMaxTrajectoryBytes = 2.5e8;
/// Bodies that overlap one another, a plane or a static sphere at t = 0 (overlap_and_run_size.cpp), unless allowed.
void checkStart(const Scene& s, const StartPositions& at, bool allowOverlap, Problems& problems);
/// Bodies (spheres, particles) that start behind a one-sided triangle within its outline, or whose path under gravity
/// reaches one from behind or through an edge before any front contact (one_sided_triangles.cpp, docs/scenes.md).
void checkTriangleSides(const Scene& s, const StartPositions& at, Problems& problems);
/// Bytes of states all the runs of one scene may keep together: every profile at the limit of one run.
constexpr double kMaxSceneRunBytes = 12 * kMaxTrajectoryBytes;
/// Runs too large to keep in memory: the scene's own run (at `durationAt`) or, together, all the runs its checks
/// ask for (sweeps, passes, windows); refused with what they would need.
void checkRunSize(const Scene& s, const std::vector<CheckSpec>& checks, SourcePos durationAt, Problems& problems);
/// Bytes of the states of a run of `steps` steps of the scene's bodies.
double runBytes(const Scene& s, long long steps);
/// "6.4 GB", "250 MB".
std::string formatBytes(double bytes);

}  // namespace pba::crosscheck::detail
