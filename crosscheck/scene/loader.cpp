// SPDX-License-Identifier: MIT
// The TOML scene loader (docs/scenes.md, "Errors"): scene keys to pba::Scene and CheckSpec, all problems at once.
#include "crosscheck/scene/loader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "core/rigid2d/polygon.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/input_file.h"
#include "crosscheck/scene/loader_fields.h"
#include "crosscheck/scene/loader_forces.h"

namespace pba::crosscheck {

namespace {
using detail::checkBody;
using detail::checkChoice;
using detail::forEachTable;
using detail::format15;
using detail::formatShortest;
using detail::ObjectNames;
using detail::Problems;
using detail::Range;
using detail::TableReader;

const std::string kCoreTable = "core";  // not a profile: the scene file's [core] table, the key readCore reads
const std::vector<std::string> kTopKeys = {"name",
                                           "title",
                                           "note",
                                           "dimension",
                                           "gravity",
                                           "dt",
                                           "duration",
                                           "sample_every",
                                           kCoreTable,
                                           "default_material",
                                           "bodies",
                                           "planes",
                                           "static_spheres",
                                           "triangles",
                                           "materials",
                                           "damping",
                                           "point_forces",
                                           "springs",
                                           "attractions",
                                           "checks",
                                           "allow_initial_overlap"};
const std::vector<std::string> kBodyKeys = {"name", "shape",    "radius",   "size",  "vertices",
                                            "mass", "position", "velocity", "angle", "angular_velocity"};
const std::vector<std::string> kPointForceKeys = {"body", "force", "point", "frame", "until"};
const std::vector<std::string> kFrames = {"world", "body"};
const std::vector<std::string> kPlaneKeys = {"name", "point", "normal"};
const std::vector<std::string> kStaticSphereKeys = {"name", "center", "radius"};
const std::vector<std::string> kTriangleKeys = {"name", "vertices"};
const std::vector<std::string> kCoreKeys = {"collision_passes", "broad_phase"};
const std::vector<std::string> kProfileKeys = {"integrator", "formulas"};  // set by the core-* profiles instead
const std::vector<std::string> kBroadPhases = {"brute_force", "sweep_and_prune", "grid"};  // F29
const std::vector<std::string> kMaterialKeys = {"pair", "restitution", "friction"};
const std::vector<std::string> kDampingKeys = {"body", "k"};
const std::vector<std::string> kDefaultMaterialKeys = {"restitution", "friction"};
const std::vector<std::string> kShapes = {"sphere", "particle", "box", "polygon"};

constexpr Range kUnitInterval{0.0, false, 1.0};
constexpr double kMinTriangleArea = 1e-12;  // m²; below it the normal (b - a) × (c - a) is round-off
constexpr double kMinPolygonEdge = 1e-6;    // m; shorter edges have no meaningful normal for F24

using detail::PairKey;

void readIdentity(const TableReader& r, Scene& s, const std::optional<std::string>& stem) {
  if (auto v = r.string("name", true, true)) {
    s.name = *v;
    const std::string unsafe = detail::fileNameProblem(*v);
    if (!unsafe.empty()) r.report("name", unsafe);
    // The CLI finds a scene by name: `crosscheck run bounce_e08` opens scenes/bounce_e08.toml.
    if (stem && *v != *stem) r.report("name", "is '" + *v + "' but the file is '" + *stem + ".toml'; they must match");
  }
  if (auto v = r.string("title", true, true)) s.title = *v;
  if (auto v = r.string("note", true, true)) s.note = *v;
}

void readWorld(const TableReader& r, Scene& s) {
  if (auto v = r.integer("dimension", false, 2, 3, "2D or 3D")) s.dimension = static_cast<int>(*v);
  if (auto v = r.vec3("gravity", false)) s.gravity = *v;
  if (s.dimension == 2 && s.gravity.z() != 0.0)
    r.report("gravity", "has z = " + formatShortest(s.gravity.z()) + " in a 2D scene (dimension = 2): z must be 0");
  // Steps between the samples of the trajectory CSVs: a run has at most kMaxSteps steps.
  constexpr long long kMaxSampleEvery = static_cast<long long>(detail::kMaxSteps);
  if (auto v = r.integer("sample_every", false, 1, kMaxSampleEvery, "steps between samples; a run has at most 1e8"))
    s.sampleEvery = static_cast<int>(*v);
}

void readTiming(const TableReader& r, Scene& s) {
  const std::optional<double> dt = r.number("dt", true, detail::kPositive);
  const std::optional<double> duration = r.number("duration", true, detail::kPositive);
  if (dt) s.timeStep = *dt;
  if (!dt || !duration) return;
  // The run is a whole number of steps (Engine::step is exactly one dt), so duration must be n·dt.
  long long steps = 0;
  const std::string why = detail::stepsProblem(*duration, *dt, "duration", &steps);
  if (why.empty()) {
    s.stepCount = static_cast<int>(steps);
  } else if (why.rfind("is not", 0) == 0) {
    const double nearest = std::max(1.0, std::round(*duration / *dt));
    r.report("duration", why + "; the nearest valid duration is " + format15(nearest * *dt) + " s (" +
                             format15(nearest) + " steps)");
  } else {
    r.report("duration", why);
  }
}

Shape shapeOf(const std::string& name) {
  if (name == "sphere") return Shape::Sphere;
  if (name == "particle") return Shape::Particle;
  return name == "box" ? Shape::Box : Shape::Polygon;
}

BroadPhaseKind broadPhaseOf(const std::string& name) {
  return name == "brute_force"       ? BroadPhaseKind::BruteForce
         : name == "sweep_and_prune" ? BroadPhaseKind::SweepAndPrune
                                     : BroadPhaseKind::Grid;
}

ForceFrame frameOf(const std::string& name) { return name == "body" ? ForceFrame::Body : ForceFrame::World; }

/// The name of `list` that `of` maps to `value`: the keyword functions read the lists of names above, not a copy.
template <typename Enum>
std::string keywordOf(Enum value, const std::vector<std::string>& list, Enum (*of)(const std::string&)) {
  for (const std::string& name : list)
    if (of(name) == value) return name;
  PBA_ASSERT(false);  // every value of the enum has a name in its list
  return {};
}

/// A polygon's vertices: convex, either orientation (turned counter-clockwise), shifted so that their area
/// centroid is the body's origin: `position` is then the centre of mass G (uniform density).
void readVertices(const TableReader& r, Body& b) {
  std::optional<std::vector<Vec2>> v = r.vec2s("vertices", true, 3);
  if (!v) return;
  if (v->size() > detail::kMaxPolygonVertices) {
    r.report("vertices", "has " + std::to_string(v->size()) + " points, more than the limit of " +
                             std::to_string(detail::kMaxPolygonVertices) +
                             " (core's contact test costs vertices x vertices per pair and step; Box2D takes 8)");
    return;
  }
  if (rigid2d::polygonArea(*v) < 0.0) std::reverse(v->begin(), v->end());
  std::string why;
  if (!rigid2d::isConvexCounterClockwise(*v, kMinPolygonEdge, &why)) {
    r.report("vertices", "must outline a convex polygon (vertices in order around it, edges >= 1e-6 m): " + why);
    return;
  }
  if (!detail::checkPolygonValues(r, *v)) return;
  const Vec2 centroid = rigid2d::polygonCentroid(*v);
  for (Vec2& p : *v) p -= centroid;
  b.vertices = std::move(*v);
}

void readShape(const TableReader& r, Body& b) {
  const std::optional<std::string> shape = r.string("shape", true);
  const bool known =
      shape && checkChoice(*shape, r.posOfField("shape"), r.keyOf("shape"), kShapes, "shape", r.problems());
  if (known) b.shape = shapeOf(*shape);
  const bool sphere = known && b.shape == Shape::Sphere;
  const bool particle = known && b.shape == Shape::Particle;
  const bool box = known && b.shape == Shape::Box;
  const bool polygon = known && b.shape == Shape::Polygon;
  // Keys of another shape would be silently ignored: each is an error naming the shape that uses it.
  if (known && !box && r.find("size", false)) r.report("size", "is for shape = \"box\" only; remove it");
  if (known && !polygon && r.find("vertices", false))
    r.report("vertices", "is for shape = \"polygon\" only; remove it");
  if (box) {
    if (const std::optional<Vec2> size = r.vec2("size", true)) {
      if (size->x() > 0.0 && size->y() > 0.0) {
        if (detail::checkLength(r, "size", size->minCoeff()) && detail::checkLength(r, "size", size->maxCoeff()))
          b.size = *size;
      } else
        r.report("size", "both sides must be > 0, found [" + formatShortest(size->x()) + ", " +
                             formatShortest(size->y()) + "]");
    }
  }
  if (polygon) readVertices(r, b);
  if ((box || polygon) && r.find("radius", false)) {
    r.report("radius", "is for spheres; a " + *shape + " is given by its " + (box ? "size" : "vertices"));
    return;
  }
  // A particle is a sphere of radius 0 (scene.h): a radius other than 0 would be silently ignored.
  const std::optional<double> radius = r.number("radius", sphere, sphere ? detail::kPositive : Range{});
  if (!radius) return;
  if (particle && *radius != 0.0)
    r.report("radius", "must be 0 or absent for a particle, found " + formatShortest(*radius));
  else if (!known && *radius < 0.0) r.report("radius", "must be >= 0, found " + formatShortest(*radius));
  else if (!sphere || detail::checkLength(r, "radius", *radius)) b.radius = *radius;
}

/// In a 2D scene (x, y, angle about z) every z must be 0: a z component would be silently dropped by Box2D.
void requirePlanar(const TableReader& r, std::string_view key, const Vec3& v, int dimension) {
  if (dimension == 2 && v.z() != 0.0)
    r.report(key, "has z = " + formatShortest(v.z()) + " in a 2D scene (dimension = 2): z must be 0");
}

void readBody(const TableReader& r, Scene& s, ObjectNames& names) {
  r.rejectUnknown(kBodyKeys);
  Body b;
  if (auto v = r.string("name", true, true)) {
    b.name = *v;
    names.claim(r, *v, "body");
    const std::string unsafe = detail::fileNameProblem(*v);
    if (!unsafe.empty()) r.report("name", unsafe);
  }
  readShape(r, b);
  if (isRigid2D(b) && s.dimension != 2)
    r.report("shape", "boxes and polygons are 2D rigid bodies (F17-F28): the scene needs dimension = 2");
  if (auto v = r.number("mass", true, detail::kPositive)) {
    if (detail::checkMass(r, *v)) b.mass = *v;
  }
  if (auto v = r.vec3("position", true)) {
    b.position = *v;
    requirePlanar(r, "position", *v, s.dimension);
  }
  if (auto v = r.vec3("velocity", false)) {
    b.velocity = *v;
    requirePlanar(r, "velocity", *v, s.dimension);
  }
  if (auto v = r.number("angle", false)) b.angle = *v;
  if (auto v = r.number("angular_velocity", false)) b.angularVelocity = *v;
  s.bodies.push_back(b);
}

void readPlane(const TableReader& r, Scene& s, ObjectNames& names) {
  r.rejectUnknown(kPlaneKeys);
  Plane p;
  if (auto v = r.string("name", true, true)) {
    p.name = *v;
    names.claim(r, *v, "plane");
  }
  if (auto v = r.vec3("point", true)) {
    p.point = *v;
    requirePlanar(r, "point", *v, s.dimension);
  }
  if (auto v = r.vec3("normal", true)) {
    requirePlanar(r, "normal", *v, s.dimension);
    // F10 uses the unit normal; stableNorm avoids overflow for huge components.
    const double length = v->stableNorm();
    if (length > 0.0) p.normal = *v / length;
    else r.report("normal", "must be non-zero");
  }
  s.planes.push_back(p);
}

void readStaticSphere(const TableReader& r, Scene& s, ObjectNames& names) {
  r.rejectUnknown(kStaticSphereKeys);
  StaticSphere sphere;
  if (auto v = r.string("name", true, true)) {
    sphere.name = *v;
    names.claim(r, *v, "static sphere");
  }
  if (auto v = r.vec3("center", true)) sphere.center = *v;
  if (auto v = r.number("radius", true, detail::kPositive)) sphere.radius = *v;
  s.staticSpheres.push_back(sphere);
}

void readTriangle(const TableReader& r, Scene& s, ObjectNames& names) {
  r.rejectUnknown(kTriangleKeys);
  Triangle t;
  if (auto v = r.string("name", true, true)) {
    t.name = *v;
    names.claim(r, *v, "triangle");
  }
  if (auto v = r.vec3s("vertices", true, 3)) {
    t.a = (*v)[0];
    t.b = (*v)[1];
    t.c = (*v)[2];
    // The free side is the one the normal (b - a) × (c - a) points to: a degenerate triangle has none.
    const Vec3 twiceArea = (t.b - t.a).cross(t.c - t.a);
    const double area = 0.5 * twiceArea.stableNorm();
    // Triangle::normal() divides by the norm through its square: beyond a double (sides of about 1e77 m) it would be
    // 0 or NaN, a triangle no engine can use and `crosscheck scene --json` cannot print.
    if (!std::isfinite(twiceArea.squaredNorm()))
      r.report(
          "vertices",
          "too large: the length squared of (b − a) × (c − a), which gives the normal, is beyond a "
          "double (sides of about 1e77 m and more); found a side of " +
              formatShortest(std::max({(t.b - t.a).stableNorm(), (t.c - t.b).stableNorm(), (t.a - t.c).stableNorm()})) +
              " m");
    else if (!(area >= kMinTriangleArea))
      r.report("vertices", "degenerate triangle: area " + formatShortest(area) +
                               " m² is below 1e-12 m², so it has no normal; the free side is the one (b − a) × "
                               "(c − a) points to, with a, b, c the vertices in order");
  }
  s.triangles.push_back(t);
}

/// The names of the core profiles ("core, core-symplectic, core-printed"): they choose what [core] may not.
std::string coreProfiles() {
  std::vector<std::string> core;
  for (const std::string& p : profileNames())
    if (isCoreProfile(p)) core.push_back(p);
  return detail::joinNames(core);
}

void readCoreTable(const TableReader& r, Scene& s) {
  r.rejectUnknown(kCoreKeys, kProfileKeys);
  for (const std::string& key : kProfileKeys)
    if (r.find(key, false)) r.report(key, "set by the profile (" + coreProfiles() + "), not by the scene; remove it");
  if (auto v = r.integer("collision_passes", false, 1, detail::kMaxCollisionPasses, detail::kPassesWhy))
    s.core.collisionPasses = static_cast<int>(*v);
  if (auto v = r.string("broad_phase", false)) {
    if (checkChoice(*v, r.posOfField("broad_phase"), r.keyOf("broad_phase"), kBroadPhases, "broad phase", r.problems()))
      s.core.broadPhase = broadPhaseOf(*v);
  }
}

/// The optional [default_material] table: ε and μ of every pair without a [[materials]] entry.
void readDefaultMaterial(const toml::table& root, Problems& p, Scene& s) {
  const toml::node* n = root.get("default_material");
  if (!n) return;
  if (const toml::table* t = n->as_table()) {
    const TableReader r(*t, "default_material", detail::posOf(t->source()), p);
    r.rejectUnknown(kDefaultMaterialKeys);
    if (auto v = r.number("restitution", true, kUnitInterval)) s.defaultMaterial.restitution = *v;
    if (auto v = r.number("friction", false, detail::kNonNegative)) s.defaultMaterial.friction = *v;
  } else {
    p.add(detail::posOf(n->source()), "default_material",
          "expected a table ([default_material]), found " + detail::typeName(*n));
  }
}

/// The optional [core] table: the scene's choices for the in-house solver (F16 passes, F29 broad phase).
void readCore(const toml::table& root, Problems& p, Scene& s) {
  const toml::node* n = root.get(kCoreTable);
  if (!n) return;
  if (const toml::table* t = n->as_table())
    readCoreTable(TableReader(*t, kCoreTable, detail::posOf(t->source()), p), s);
  else p.add(detail::posOf(n->source()), kCoreTable, "expected a table ([core]), found " + detail::typeName(*n));
}

void readMaterial(const TableReader& r, Scene& s, const ObjectNames& names, std::map<PairKey, std::string>& seen) {
  r.rejectUnknown(kMaterialKeys);
  Material m;
  if (const std::optional<PairKey> pair = detail::readObjectPair(r, "pair", names)) {
    // One ε per unordered pair (docs/scenes.md): a second entry would make the adapters' mapping ambiguous.
    const auto found = seen.find(*pair);
    if (found != seen.end())
      r.report("pair", "the pair ('" + pair->first + "', '" + pair->second + "') is already given in " + found->second);
    else seen[*pair] = r.prefix();
    m.first = pair->first;
    m.second = pair->second;
  }
  if (auto v = r.number("restitution", true, kUnitInterval)) m.restitution = *v;
  if (auto v = r.number("friction", false, detail::kNonNegative)) m.friction = *v;
  s.materials.push_back(m);
}

/// `total` sums the entries read so far per body.
void readDamping(const TableReader& r, Scene& s, const ObjectNames& names, std::map<std::string, double>& total) {
  r.rejectUnknown(kDampingKeys);
  LinearDamping d;
  if (auto v = r.string("body", true)) {
    if (checkBody(r, "body", *v, names)) d.body = *v;
  }
  if (auto v = r.number("k", true, detail::kNonNegative)) d.k = *v;
  // F7 adds a body's entries (Scene::dampingOf): their sum must stay a number too.
  const double sum = total[d.body] += d.k;
  if (!std::isfinite(sum))
    r.report("k", "the damping on '" + d.body + "' adds up to " + formatShortest(sum) +
                      " N·s/m with its entries before this one, beyond a double");
  s.dampings.push_back(d);
}

/// A force at a point of a box or polygon (F18). The body must be a 2D rigid body: spheres do not turn.
void readPointForce(const TableReader& r, Scene& s, const ObjectNames& names) {
  r.rejectUnknown(kPointForceKeys);
  PointForce f;
  if (auto v = r.string("body", true)) {
    if (checkBody(r, "body", *v, names)) {
      f.body = *v;
      for (const Body& b : s.bodies)
        if (b.name == *v && !isRigid2D(b))
          r.report("body", "'" + *v + "' is not a box or polygon; point forces act on 2D rigid bodies only");
    }
  }
  if (auto v = r.vec2("force", true)) f.force = *v;
  if (auto v = r.vec2("point", false)) f.point = *v;
  if (auto v = r.string("frame", false)) {
    if (checkChoice(*v, r.posOfField("frame"), r.keyOf("frame"), kFrames, "frame", r.problems())) f.frame = frameOf(*v);
  }
  if (auto v = r.number("until", false, detail::kPositive)) f.until = *v;
  s.pointForces.push_back(f);
}

void readScene(const toml::table& root, const std::optional<std::string>& stem, Problems& p, SceneFile& out) {
  const TableReader top(root, "", SourcePos{1, 1}, p);  // a missing top-level key is reported at 1:1
  top.rejectUnknown(kTopKeys);
  readIdentity(top, out.scene, stem);
  readWorld(top, out.scene);
  readTiming(top, out.scene);
  readCore(root, p, out.scene);
  readDefaultMaterial(root, p, out.scene);
  // Objects first: materials, damping, springs, attractions and checks refer to them by name.
  ObjectNames names;
  Scene& s = out.scene;
  detail::StartPositions at;
  forEachTable(root, "bodies", p, [&](const TableReader& r) {
    readBody(r, s, names);
    at.bodies.push_back(r.posOfField("position"));
  });
  forEachTable(root, "planes", p, [&](const TableReader& r) {
    readPlane(r, s, names);
    at.planes.push_back(r.posOfField("point"));
  });
  forEachTable(root, "static_spheres", p, [&](const TableReader& r) { readStaticSphere(r, s, names); });
  forEachTable(root, "triangles", p, [&](const TableReader& r) { readTriangle(r, s, names); });
  std::map<PairKey, std::string> seen;
  forEachTable(root, "materials", p, [&](const TableReader& r) { readMaterial(r, s, names, seen); });
  std::map<std::string, double> dampingTotal;
  forEachTable(root, "damping", p, [&](const TableReader& r) { readDamping(r, s, names, dampingTotal); });
  forEachTable(root, "point_forces", p, [&](const TableReader& r) { readPointForce(r, s, names); });
  forEachTable(root, "springs", p, [&](const TableReader& r) { detail::readSpring(r, s, names); });
  forEachTable(root, "attractions", p, [&](const TableReader& r) { detail::readAttraction(r, s, names); });
  forEachTable(root, "checks", p, [&](const TableReader& r) { out.checks.push_back(detail::readCheck(r, names, s)); });
  // The scene as a whole, once its objects are read (only when they all read: otherwise the numbers are partial).
  if (!p.empty()) return;
  detail::checkStart(s, at, top.boolean("allow_initial_overlap", false).value_or(false), p);
  detail::checkTriangleSides(s, at, p);
  detail::checkRunSize(s, out.checks, top.posOfField("duration"), p);
  detail::checkExpressions(s, out.checks, p);
}

SceneFile parseScene(const std::string& text, const std::string& path, const std::optional<std::string>& stem) {
  Problems problems(path);
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(path));
  } catch (const toml::parse_error& e) {
    problems.add(detail::posOf(e.source()), "(syntax)", std::string(e.description()));
    throw InputError(problems.sorted());
  }
  SceneFile out;
  out.path = path;
  readScene(root, stem, problems, out);
  if (!problems.empty()) throw InputError(problems.sorted());
  return out;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

// Bytes a scene file may have: the largest of the suite (500 spheres) is 60 kB; 16 MiB holds 10^5 bodies, whose
// runs would already reach the run-size limit (checkRunSize) at a few hundred steps.
constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;

// "cannot read: …": a file that is not regular (a FIFO, /dev/zero, a folder) or over kMaxSceneBytes is never read.
std::string readSceneText(const std::string& path) {
  InputFile f = readInputFile(path, kMaxSceneBytes);
  if (f.tooLarge)
    f.problem = "the file is " + std::to_string(f.size) + " bytes; scene files are limited to 16 MiB (" +
                std::to_string(kMaxSceneBytes) + " bytes), nothing was parsed";
  if (!f.problem.empty()) throw InputError({path + ":1:1: (file): cannot read: " + f.problem});
  return std::move(f.text);
}

std::string shapeKeyword(Shape shape) { return keywordOf(shape, kShapes, shapeOf); }
std::string broadPhaseKeyword(BroadPhaseKind kind) { return keywordOf(kind, kBroadPhases, broadPhaseOf); }
std::string frameKeyword(ForceFrame frame) { return keywordOf(frame, kFrames, frameOf); }

InputError::InputError(std::vector<std::string> messages)
    : std::runtime_error(joinLines(messages)), messages_(std::move(messages)) {}

SceneFile loadSceneFile(const std::string& path) {
  const std::string text = readSceneText(path);
  const std::filesystem::path file(path);
  std::optional<std::string> stem;
  if (file.extension() == ".toml") stem = file.stem().string();
  return parseScene(text, path, stem);
}

SceneFile parseSceneText(const std::string& text, const std::string& path) {
  return parseScene(text, path, std::nullopt);
}

}  // namespace pba::crosscheck
