// SPDX-License-Identifier: MIT
// A student's solver, written from the course's formulas (docs/formulas.md, F1-F29) and the solver protocol
// (docs/solver-protocol.md): it reads a scene's JSON (`crosscheck scene NAME --json`), steps it as the course's
// loop F5 does, and prints the trajectory CSV that `crosscheck verify` grades (docs/verify.md, "The CSV").
//
//   solve [--symplectic] [--mistake NAME]... scene.json > trajectory.csv
//
// It needs nothing but a C++17 compiler (README.md). Particles and spheres: weight, damping, springs, attractions,
// planes, static spheres, triangles and sphere pairs. Boxes and polygons in 2D: weight, damping, point forces,
// planes and polygon pairs. Anything else: exit 3 with the reason on stderr (the judge shows n/a).
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "json_reader.h"

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Vectors

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
Vec3& operator+=(Vec3& a, Vec3 b) { return a = a + b; }
Vec3& operator-=(Vec3& a, Vec3 b) { return a = a - b; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

struct Vec2 {
  double x = 0.0, y = 0.0;
};
Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
Vec2& operator+=(Vec2& a, Vec2 b) { return a = a + b; }
Vec2& operator-=(Vec2& a, Vec2 b) { return a = a - b; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }                               // a × b in 2D, a scalar
Vec2 cross(double w, Vec2 r) { return {-w * r.y, w * r.x}; }                                 // ω × r
Vec2 rotate(double c, double s, Vec2 p) { return {c * p.x + -s * p.y, s * p.x + c * p.y}; }  // R(θ) p

// ---------------------------------------------------------------------------------------------------------------
// Switches

struct Options {
  bool symplectic = false;  // x += v_new dt (semi-implicit Euler) instead of F4's x += v_old dt
  // The classic mistakes a student makes, to see `crosscheck verify` catch and name them (docs/verify.md, hints).
  bool noCorrection = false, wholeRestitution = false, depthCorrection = false, eForOnePlusE = false;
  bool noRadius = false, separatingImpulse = false, forceNotOverMass = false, gravitySign = false;
  bool angularSign = false, noInverseInertia = false, cornerInertia = false;
  std::string scenePath;  // empty: the JSON is read from stdin
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Unsupported : std::runtime_error {  // exit 3: "I do not support this scene"
  using std::runtime_error::runtime_error;
};

const char* const kUsage =
    "usage: solve [--symplectic] [--mistake NAME]... [scene.json]\n"
    "  reads the scene's JSON (the file, or stdin without one) and prints the trajectory CSV on stdout.\n"
    "  --symplectic    semi-implicit Euler: x += v_new dt, theta += omega_new dt (verify --as core-symplectic)\n"
    "  --mistake NAME  make a classic mistake (repeatable): no-correction, whole-restitution, depth-correction,\n"
    "                  e-for-one-plus-e, no-radius, separating-impulse, force-not-over-mass, gravity-sign,\n"
    "                  angular-sign, no-inverse-inertia, corner-inertia, new-velocity\n"
    "  The same switches are also read from a file named `options` beside the executable.\n";

void setMistake(Options& o, const std::string& name) {
  struct Row {
    const char* name;
    bool Options::*flag;
  };
  static const Row rows[] = {
      {"no-correction", &Options::noCorrection},
      {"whole-restitution", &Options::wholeRestitution},
      {"depth-correction", &Options::depthCorrection},
      {"e-for-one-plus-e", &Options::eForOnePlusE},
      {"no-radius", &Options::noRadius},
      {"separating-impulse", &Options::separatingImpulse},
      {"force-not-over-mass", &Options::forceNotOverMass},
      {"gravity-sign", &Options::gravitySign},
      {"angular-sign", &Options::angularSign},
      {"no-inverse-inertia", &Options::noInverseInertia},
      {"corner-inertia", &Options::cornerInertia},
      {"new-velocity", &Options::symplectic},  // the symplectic update while claiming F4
  };
  for (const Row& r : rows)
    if (name == r.name) {
      o.*(r.flag) = true;
      return;
    }
  throw UsageError("unknown mistake '" + name + "'");
}

/// Reads switches from `words`; a word that is not a switch is the scene's path when `pathAllowed`.
void readSwitches(const std::vector<std::string>& words, bool pathAllowed, Options& o) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "--symplectic") {
      o.symplectic = true;
    } else if (w == "--mistake") {
      if (i + 1 == words.size()) throw UsageError("--mistake needs a name");
      setMistake(o, words[++i]);
    } else if (w.rfind("--mistake=", 0) == 0) {
      setMistake(o, w.substr(10));
    } else if (w == "--help" || w == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (!w.empty() && w[0] == '-' && w != "-") {
      throw UsageError("unknown switch '" + w + "'");
    } else if (pathAllowed) {
      o.scenePath = w == "-" ? "" : w;  // the last one wins: run --solver appends the scene's path
    } else {
      throw UsageError("the options file holds '" + w + "', which is not a switch");
    }
  }
}

/// The words of the file `options` in the executable's folder (found through /proc/self/exe), # to end of line a
/// comment: the sandbox of `crosscheck grade` runs `<folder>/solve scene.json` with an empty environment.
std::vector<std::string> optionsFileWords() {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return {};
  std::string path(exe, static_cast<std::size_t>(n));
  path = path.substr(0, path.rfind('/') + 1) + "options";
  std::ifstream in(path);
  std::vector<std::string> words;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line.substr(0, line.find('#')));
    for (std::string w; fields >> w;) words.push_back(w);
  }
  return words;
}

// ---------------------------------------------------------------------------------------------------------------
// The scene (docs/solver-protocol.md, "The format")

struct Body {
  std::string name, shape;
  double radius = 0.0, mass = 1.0, inertia = 0.0, damping = 0.0;
  Vec3 position, velocity;
  double angle = 0.0, angularVelocity = 0.0;
  std::vector<Vec2> outline;  // box, polygon: counter-clockwise, about G
};

struct PointForce {
  std::size_t body = 0;
  Vec2 force, point;
  bool bodyFrame = false;
  double until = 0.0;
};

struct Plane {
  Vec3 point, normal;
};
struct StaticSphere {
  Vec3 center;
  double radius = 0.0;
};
struct Triangle {
  Vec3 a, b, c, normal;
};
struct Spring {
  bool anchored = false;
  std::size_t first = 0, second = 0;  // x1 (unused when anchored) and x2
  Vec3 anchor;
  double k = 0.0, restLength = 0.0;
};
struct Attraction {
  std::size_t first = 0, second = 0;
  double G = 0.0;
};

struct Scene {
  int dimension = 3;
  Vec3 gravity;
  double dt = 0.0;
  long long stepCount = 0;
  int collisionPasses = 1;
  double defaultRestitution = 1.0;
  std::vector<Body> bodies;
  std::vector<PointForce> pointForces;
  std::vector<Plane> planes;
  std::vector<StaticSphere> staticSpheres;
  std::vector<Triangle> triangles;
  std::vector<Spring> springs;
  std::vector<Attraction> attractions;
  std::vector<double> pairRestitution;    // [i * n + j], i < j
  std::vector<double> staticRestitution;  // [i * statics + k]: planes, then static spheres, then triangles
  bool rigid() const { return !bodies.empty() && (bodies[0].shape == "box" || bodies[0].shape == "polygon"); }
  std::size_t statics() const { return planes.size() + staticSpheres.size() + triangles.size(); }
};

Vec3 vec3(const json::Value& v) { return {v[0].asNumber(), v[1].asNumber(), v[2].asNumber()}; }
Vec2 vec2(const json::Value& v) { return {v[0].asNumber(), v[1].asNumber()}; }

std::size_t bodyIndex(const std::unordered_map<std::string, std::size_t>& index, const std::string& name) {
  const auto it = index.find(name);
  if (it == index.end()) throw std::runtime_error("the scene names an unknown body '" + name + "'");
  return it->second;
}

Body readBody(const json::Value& b, std::size_t index, std::vector<PointForce>& pointForces) {
  Body body;
  body.name = b["name"].asString();
  body.shape = b["shape"].asString();
  body.mass = b["mass"].asNumber();
  body.position = vec3(b["position"]);
  body.velocity = vec3(b["velocity"]);
  body.damping = b["damping"].asNumber();
  if (body.shape == "particle" || body.shape == "sphere") {
    body.radius = b["radius"].asNumber();
    return body;
  }
  if (body.shape != "box" && body.shape != "polygon") throw Unsupported("a body of shape '" + body.shape + "'");
  body.inertia = b["inertia"].asNumber();
  body.angle = b["angle"].asNumber();
  body.angularVelocity = b["angular_velocity"].asNumber();
  for (const json::Value& v : b["vertices"].items) body.outline.push_back(vec2(v));
  if (b.has("point_forces"))
    for (const json::Value& f : b["point_forces"].items)
      pointForces.push_back(
          {index, vec2(f["force"]), vec2(f["point"]), f["frame"].asString() == "body", f["until"].asNumber()});
  return body;
}

void readStatics(const json::Value& doc, Scene& s) {
  for (const json::Value& p : doc["planes"].items) s.planes.push_back({vec3(p["point"]), vec3(p["normal"])});
  for (const json::Value& p : doc["static_spheres"].items)
    s.staticSpheres.push_back({vec3(p["center"]), p["radius"].asNumber()});
  for (const json::Value& p : doc["triangles"].items) {
    const json::Value& v = p["vertices"];
    s.triangles.push_back({vec3(v[0]), vec3(v[1]), vec3(v[2]), vec3(p["normal"])});
  }
}

void readLinks(const json::Value& doc, const std::unordered_map<std::string, std::size_t>& index, Scene& s) {
  for (const json::Value& p : doc["springs"].items) {
    Spring sp;
    sp.k = p["k"].asNumber();
    sp.restLength = p["rest_length"].asNumber();
    const json::Value& ends = p["bodies"];
    sp.anchored = ends.size() == 1;
    if (sp.anchored) {
      sp.anchor = vec3(p["anchor"]);
      sp.second = bodyIndex(index, ends[0].asString());
    } else {
      sp.first = bodyIndex(index, ends[0].asString());
      sp.second = bodyIndex(index, ends[1].asString());
    }
    s.springs.push_back(sp);
  }
  for (const json::Value& p : doc["attractions"].items) {
    const json::Value& ends = p["bodies"];
    s.attractions.push_back(
        {bodyIndex(index, ends[0].asString()), bodyIndex(index, ends[1].asString()), p["G"].asNumber()});
  }
}

/// ε of every pair from `contacts` (each pair once; a pair not listed keeps the default material's).
void readContacts(const json::Value& doc, const std::unordered_map<std::string, std::size_t>& index, Scene& s) {
  std::unordered_map<std::string, std::size_t> staticIndex;  // a static object's place in staticRestitution
  std::size_t k = 0;
  for (const char* kind : {"planes", "static_spheres", "triangles"})
    for (const json::Value& p : doc[kind].items) staticIndex[p["name"].asString()] = k++;
  const std::size_t n = s.bodies.size(), statics = s.statics();
  s.pairRestitution.assign(n * n, s.defaultRestitution);
  s.staticRestitution.assign(n * statics, s.defaultRestitution);
  for (const json::Value& c : doc["contacts"].items) {
    const std::size_t i = bodyIndex(index, c["body"].asString());
    const std::string& other = c["other"].asString();
    const double e = c["restitution"].asNumber();
    if (c["other_kind"].asString() == "body") {
      const std::size_t j = bodyIndex(index, other);
      s.pairRestitution[i * n + j] = s.pairRestitution[j * n + i] = e;
    } else {
      const auto it = staticIndex.find(other);
      if (it == staticIndex.end()) throw std::runtime_error("a contact names an unknown object '" + other + "'");
      s.staticRestitution[i * statics + it->second] = e;
    }
  }
}

void checkSupported(const Scene& s) {
  if (s.bodies.empty()) return;
  const bool rigid = s.rigid();
  for (const Body& b : s.bodies) {
    const bool bodyRigid = b.shape == "box" || b.shape == "polygon";
    if (bodyRigid != rigid) throw Unsupported("a scene that mixes boxes or polygons with particles or spheres");
  }
  if (!rigid) return;
  if (s.dimension != 2) throw Unsupported("boxes and polygons in a 3D scene");
  if (!s.staticSpheres.empty()) throw Unsupported("static spheres against boxes and polygons");
  if (!s.triangles.empty()) throw Unsupported("triangles against boxes and polygons");
  if (!s.springs.empty() || !s.attractions.empty()) throw Unsupported("springs or attractions on boxes and polygons");
}

Scene readScene(const std::string& text) {
  const json::Value doc = json::parse(text);
  if (doc["schema_version"].asInteger() != 1) throw Unsupported("a schema_version other than 1");
  Scene s;
  s.dimension = static_cast<int>(doc["dimension"].asInteger());
  s.gravity = vec3(doc["gravity"]);
  s.dt = doc["dt"].asNumber();
  s.stepCount = doc["step_count"].asInteger();
  s.collisionPasses = static_cast<int>(doc["solver"]["collision_passes"].asInteger());
  s.defaultRestitution = doc["default_material"]["restitution"].asNumber();
  std::unordered_map<std::string, std::size_t> index;
  for (const json::Value& b : doc["bodies"].items) {
    index[b["name"].asString()] = s.bodies.size();
    s.bodies.push_back(readBody(b, s.bodies.size(), s.pointForces));
  }
  readStatics(doc, s);
  readLinks(doc, index, s);
  readContacts(doc, index, s);
  checkSupported(s);
  return s;
}

// ---------------------------------------------------------------------------------------------------------------
// The CSV (docs/verify.md, "The CSV"): every step, every value with 17 significant digits

class CsvWriter {
 public:
  ~CsvWriter() { flush(); }
  void text(const char* s) { buffer_ += s; }
  void text(const std::string& s) { buffer_ += s; }
  void number(double x) {  // what printf's "%.17g" writes, faster
    char digits[32];
    const auto r = std::to_chars(digits, digits + sizeof digits, x, std::chars_format::general, 17);
    buffer_.append(digits, r.ptr);
  }
  void endLine() {
    buffer_ += '\n';
    if (buffer_.size() > (1u << 20)) flush();
  }
  void flush() {
    if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), stdout) != buffer_.size())
      throw std::runtime_error("cannot write the CSV on stdout");
    buffer_.clear();
  }

 private:
  std::string buffer_;
};

// ---------------------------------------------------------------------------------------------------------------
// Particles and spheres (F4-F16)

struct Point {
  Vec3 position, velocity;
  double invMass = 1.0, radius = 0.0;
};

class PointWorld {
 public:
  PointWorld(const Scene& scene, const Options& o) : scene_(scene), o_(o) {
    for (const Body& b : scene.bodies) points_.push_back({b.position, b.velocity, 1.0 / b.mass, b.radius});
    gravity_ = o.gravitySign ? -scene.gravity : scene.gravity;  // the mistake: the weight pulls up
  }

  void step() {
    previous_.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) previous_[i] = points_[i].position;  // x(t), for triangles
    computeForces();
    integrate();
    for (int pass = 0; pass < scene_.collisionPasses; ++pass) {  // F16
      if (points_.size() > 1) resolvePairs();
      resolveStatics();
    }
  }

  void write(CsvWriter& out, double t) const {
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const Point& p = points_[i];
      out.number(t);
      out.text(",");
      out.text(scene_.bodies[i].name);
      for (double v : {p.position.x, p.position.y, p.position.z, p.velocity.x, p.velocity.y, p.velocity.z}) {
        out.text(",");
        out.number(v);
      }
      out.endLine();
    }
  }

 private:
  const Scene& scene_;
  const Options& o_;
  std::vector<Point> points_;
  std::vector<Vec3> previous_, forces_;
  std::vector<std::pair<std::size_t, std::size_t>> candidates_;
  Vec3 gravity_;

  double correctionRestitution(double e) const {
    if (o_.depthCorrection) return 0.0;  // the mistake: moved out by D instead of (1 + ε) D
    return o_.eForOnePlusE ? e - 1.0 : e;
  }

  void computeForces() {  // F6-F9 at t
    const std::size_t n = points_.size();
    forces_.assign(n, Vec3{});
    for (std::size_t i = 0; i < n; ++i) {
      const double mass = 1.0 / points_[i].invMass;
      forces_[i] = mass * gravity_ + -scene_.bodies[i].damping * points_[i].velocity;  // F6, F7
    }
    for (const Spring& s : scene_.springs) {  // F8 (corrected): on x2, -k (|x2 - x1| - l_rest) u
      const Vec3 x1 = s.anchored ? s.anchor : points_[s.first].position;
      const Vec3 d = points_[s.second].position - x1;
      const double r = norm(d);
      const Vec3 f = r == 0.0 ? Vec3{} : (-s.k * (r - s.restLength) / r) * d;
      forces_[s.second] += f;
      if (!s.anchored) forces_[s.first] -= f;
    }
    for (const Attraction& a : scene_.attractions) {  // F9 (corrected): on x2, -G m1 m2 (x2 - x1)/|x2 - x1|^3
      const double Gm1m2 = a.G * scene_.bodies[a.first].mass * scene_.bodies[a.second].mass;
      const Vec3 d = points_[a.second].position - points_[a.first].position;
      const double r = norm(d);
      const Vec3 f = (-Gm1m2 / (r * r * r)) * d;
      forces_[a.second] += f;
      forces_[a.first] -= f;
    }
  }

  void integrate() {
    const double dt = scene_.dt;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      Point& p = points_[i];
      const Vec3 force = o_.forceNotOverMass ? forces_[i] / p.invMass : forces_[i];  // the mistake: v += F dt
      if (o_.symplectic) {
        p.velocity += (p.invMass * dt) * force;
        p.position += dt * p.velocity;
      } else {  // F4: the position moves with the old velocity
        p.position += dt * p.velocity;
        p.velocity += (p.invMass * dt) * force;
      }
    }
  }

  void resolvePairs() {
    // The pairs whose spheres touch at the start of the pass (a cheap squared test), then each one in the order of
    // `contacts` with the exact test: a correction in this pass moves bodies the next pair sees (F16).
    candidates_.clear();
    const std::size_t n = points_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec3 d = points_[i].position - points_[j].position;
        const double reach = points_[i].radius + points_[j].radius;
        if ((d.x * d.x + d.y * d.y) + d.z * d.z <= reach * reach) candidates_.emplace_back(i, j);
      }
    for (const auto& [i, j] : candidates_) resolvePair(i, j);
  }

  void resolvePair(std::size_t i, std::size_t j) {
    Point& a = points_[i];
    Point& b = points_[j];
    if (a.radius == 0.0 && b.radius == 0.0) return;                        // two points never meet
    const double D = norm(b.position - a.position) - a.radius - b.radius;  // F13: overlap when D < 0
    if (!(D < 0.0)) return;
    const double e = scene_.pairRestitution[i * points_.size() + j];
    // F14, N = p2 - p1 not normalised, only while approaching (the mistake applies it anyway).
    const Vec3 N = b.position - a.position;
    const double approach = dot(b.velocity - a.velocity, N);
    if (!(approach >= 0.0) || o_.separatingImpulse) {  // approach < 0 (NaN too, as core)
      const double eImpulse = o_.eForOnePlusE ? e - 1.0 : e;
      const double j14 = -(1.0 + eImpulse) * approach / ((a.invMass + b.invMass) * dot(N, N));
      a.velocity -= (j14 * a.invMass) * N;
      b.velocity += (j14 * b.invMass) * N;
    }
    if (o_.noCorrection) return;
    // F15 (corrected): p1 += (1 + ε) m2/(m1 + m2) D n, p2 -= (1 + ε) m1/(m1 + m2) D n, n = N/|N|.
    const double nn = dot(N, N);
    if (nn == 0.0) return;
    const Vec3 unit = N / std::sqrt(nn);
    const double ec = correctionRestitution(e);
    const double w1 = a.invMass / (a.invMass + b.invMass), w2 = 1.0 - w1;
    a.position += ((1.0 + ec) * w1 * D) * unit;
    b.position -= ((1.0 + ec) * w2 * D) * unit;
  }

  /// F11 (only while approaching) and F12, s < 0 the depth along n.
  void respondStatic(Point& p, Vec3 n, double s, double e) {
    if (dot(p.velocity, n) < 0.0 || o_.separatingImpulse) {
      if (o_.wholeRestitution) {
        p.velocity = -e * p.velocity;  // the mistake: -ε v instead of v_T - ε v_N
      } else {
        const Vec3 vN = dot(p.velocity, n) * n, vT = p.velocity - vN;  // F11
        p.velocity = vT - e * vN;
      }
    }
    if (o_.noCorrection) return;
    p.position = p.position + (1.0 + correctionRestitution(e)) * (-s * n);  // F12: x += (1 + ε)(H - x)
  }

  void resolveStatics() {
    const std::size_t statics = scene_.statics();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      Point& p = points_[i];
      const double* e = scene_.staticRestitution.data() + i * statics;  // no element when there is no static
      const double r = o_.noRadius ? 0.0 : p.radius;  // the mistake: the centre tested, not the surface
      for (const Plane& pl : scene_.planes) {         // F10: behind the plane at t + dt
        const double s = dot(p.position - pl.point, pl.normal) - r;
        if (s < 0.0) respondStatic(p, pl.normal, s, *e);
        ++e;
      }
      for (const StaticSphere& sp : scene_.staticSpheres) {  // the centre against R + r
        const Vec3 d = p.position - sp.center;
        const double len = norm(d);
        const Vec3 n = len > 0.0 ? d / len : Vec3{0.0, 1.0, 0.0};
        const double s = len - sp.radius - r;
        if (s < 0.0) respondStatic(p, n, s, *e);
        ++e;
      }
      for (const Triangle& t : scene_.triangles) {  // F10 crossing of its plane, then the inside test
        const double before = dot(previous_[i] - t.a, t.normal) - r;
        const double after = dot(p.position - t.a, t.normal) - r;
        if (before >= 0.0 && after < 0.0 && insideTriangle(p.position, t)) respondStatic(p, t.normal, after, *e);
        ++e;
      }
    }
  }

  static bool insideTriangle(Vec3 p, const Triangle& t) {  // on the inner side of the three edges
    const Vec3 n = cross(t.b - t.a, t.c - t.a);
    return dot(cross(t.b - t.a, p - t.a), n) >= 0.0 && dot(cross(t.c - t.b, p - t.b), n) >= 0.0 &&
           dot(cross(t.a - t.c, p - t.c), n) >= 0.0;
  }
};

// ---------------------------------------------------------------------------------------------------------------
// Boxes and polygons in 2D (F17-F28)

struct Rigid {
  Vec2 position, velocity;
  double angle = 0.0, angularVelocity = 0.0, invMass = 1.0, invInertia = 1.0;
  std::vector<Vec2> outline, world;  // about G in the body's frame, and in the world at the current state
  double boundingRadius = 0.0;
  Vec2 lo, hi;  // the world outline's bounding box

  Vec2 pointVelocity(Vec2 p) const { return velocity + cross(angularVelocity, p - position); }  // F17
  void refresh() {
    const double c = std::cos(angle), s = std::sin(angle);
    world.resize(outline.size());
    for (std::size_t k = 0; k < outline.size(); ++k) world[k] = position + rotate(c, s, outline[k]);
    lo = hi = world[0];
    for (const Vec2& v : world) {
      lo = {std::fmin(lo.x, v.x), std::fmin(lo.y, v.y)};
      hi = {std::fmax(hi.x, v.x), std::fmax(hi.y, v.y)};
    }
  }
};

struct PolygonContact {
  bool overlap = false;
  double depth = 0.0;  // along normal, which points from the second polygon to the first
  Vec2 normal, point;
};

// F24: the outward unit normal of edge (v_k, v_k+1) of a counter-clockwise outline.
Vec2 edgeNormal(const std::vector<Vec2>& v, std::size_t k) {
  const Vec2 e = v[(k + 1) % v.size()] - v[k];
  const Vec2 out{e.y, -e.x};
  return out / norm(out);
}

void project(const std::vector<Vec2>& v, Vec2 u, double& lo, double& hi) {
  lo = hi = dot(v[0], u);
  for (const Vec2& p : v) lo = std::min(lo, dot(p, u)), hi = std::max(hi, dot(p, u));
}

/// F24, F26: the axis of smallest overlap over the edge normals of a, then of b (a wins a tie).
void smallestOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, PolygonContact& c) {
  c.depth = HUGE_VAL;
  for (const std::vector<Vec2>* edges : {&a, &b})
    for (std::size_t k = 0; k < edges->size(); ++k) {
      const Vec2 u = edgeNormal(*edges, k);
      double loA, hiA, loB, hiB;
      project(a, u, loA, hiA);
      project(b, u, loB, hiB);
      const double plus = hiB - loA, minus = hiA - loB;  // a moved along +u, or along -u, to separate
      if (plus < c.depth) c.depth = plus, c.normal = u;
      if (minus < c.depth) c.depth = minus, c.normal = -u;
    }
}

bool containsPoint(const std::vector<Vec2>& v, Vec2 p, double tolerance) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 e = v[(k + 1) % v.size()] - v[k];
    if (cross(e, p - v[k]) < -tolerance * norm(e)) return false;
  }
  return true;
}

/// F26: the mean of the vertices of each polygon inside the other (or, for two bars crossing, of the points where
/// their edges cross).
Vec2 contactPoint(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Vec2 lo = a[0], hi = a[0];
  for (const std::vector<Vec2>* poly : {&a, &b})
    for (const Vec2& p : *poly)
      lo = {std::fmin(lo.x, p.x), std::fmin(lo.y, p.y)}, hi = {std::fmax(hi.x, p.x), std::fmax(hi.y, p.y)};
  const double tolerance = 1e-12 * std::fmax(hi.x - lo.x, hi.y - lo.y);
  Vec2 sum;
  int count = 0;
  for (const Vec2& p : a)
    if (containsPoint(b, p, tolerance)) sum += p, ++count;
  for (const Vec2& p : b)
    if (containsPoint(a, p, tolerance)) sum += p, ++count;
  if (count == 0)
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Vec2 p = a[i], r = a[(i + 1) % a.size()] - p;
      for (std::size_t k = 0; k < b.size(); ++k) {
        const Vec2 q = b[k], s = b[(k + 1) % b.size()] - q;
        const double denom = cross(r, s);
        if (denom == 0.0) continue;
        const double t = cross(q - p, s) / denom, w = cross(q - p, r) / denom;
        if (t < 0.0 || t > 1.0 || w < 0.0 || w > 1.0) continue;
        sum += p + t * r, ++count;
      }
    }
  return count > 0 ? sum / double(count) : 0.5 * (a[0] + b[0]);
}

class RigidWorld {
 public:
  RigidWorld(const Scene& scene, const Options& o) : scene_(scene), o_(o) {
    for (const Body& b : scene.bodies) {
      Rigid r;
      r.position = {b.position.x, b.position.y};
      r.velocity = {b.velocity.x, b.velocity.y};
      r.angle = b.angle, r.angularVelocity = b.angularVelocity;
      r.outline = b.outline;
      double inertia = b.inertia;                                                // F19 about G, as the scene gives it
      if (o.cornerInertia) inertia += b.mass * dot(b.outline[0], b.outline[0]);  // the mistake: about vertex 0
      r.invMass = 1.0 / b.mass, r.invInertia = 1.0 / inertia;
      for (const Vec2& v : r.outline) r.boundingRadius = std::fmax(r.boundingRadius, norm(v));
      r.refresh();
      bodies_.push_back(r);
    }
    for (const Plane& p : scene.planes) {
      const Vec2 n{p.normal.x, p.normal.y};
      planes_.push_back({{p.point.x, p.point.y}, n / norm(n)});
    }
    const Vec3 g = o.gravitySign ? -scene.gravity : scene.gravity;
    gravity_ = {g.x, g.y};
  }

  void step() {
    computeForces();
    integrate();
    ++steps_;
    for (int pass = 0; pass < scene_.collisionPasses; ++pass) {  // F16
      if (bodies_.size() > 1) resolvePairs();
      resolvePlanes();
    }
  }

  void write(CsvWriter& out, double t) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const Rigid& b = bodies_[i];
      out.number(t);
      out.text(",");
      out.text(scene_.bodies[i].name);
      for (double v : {b.position.x, b.position.y, 0.0, b.velocity.x, b.velocity.y, 0.0, b.angle, b.angularVelocity}) {
        out.text(",");
        out.number(v);
      }
      out.endLine();
    }
  }

 private:
  struct Plane2 {
    Vec2 point, normal;
  };
  const Scene& scene_;
  const Options& o_;
  std::vector<Rigid> bodies_;
  std::vector<Plane2> planes_;
  std::vector<Vec2> forces_;
  std::vector<double> torques_;
  std::vector<std::pair<std::size_t, std::size_t>> candidates_;
  Vec2 gravity_;
  long long steps_ = 0;

  void computeForces() {  // F6, F7 at G; point forces with their moments about G (F18)
    const std::size_t n = bodies_.size();
    forces_.assign(n, Vec2{});
    torques_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      forces_[i] = gravity_ / bodies_[i].invMass - scene_.bodies[i].damping * bodies_[i].velocity;
    const double t = static_cast<double>(steps_) * scene_.dt;  // the start of this step
    for (const PointForce& f : scene_.pointForces) {
      if (!(t < f.until)) continue;
      const Rigid& b = bodies_[f.body];
      const double c = std::cos(b.angle), s = std::sin(b.angle);
      const Vec2 F = f.bodyFrame ? rotate(c, s, f.force) : f.force;
      const Vec2 at = b.position + rotate(c, s, f.point);
      forces_[f.body] += F;
      torques_[f.body] += cross(at - b.position, F);  // F18: r × F
    }
  }

  void integrate() {  // F20, F21 with F4 (or semi-implicit Euler)
    const double dt = scene_.dt;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      Rigid& b = bodies_[i];
      const Vec2 force = o_.forceNotOverMass ? forces_[i] / b.invMass : forces_[i];
      const double torque = o_.noInverseInertia ? torques_[i] / b.invInertia : torques_[i];
      if (o_.symplectic) {
        b.velocity += (b.invMass * dt) * force;
        b.angularVelocity += torque * b.invInertia * dt;
        b.position += dt * b.velocity;
        b.angle += b.angularVelocity * dt;
      } else {
        b.position += dt * b.velocity;
        b.angle += b.angularVelocity * dt;
        b.velocity += (b.invMass * dt) * force;
        b.angularVelocity += torque * b.invInertia * dt;  // F20: M = I_G dω/dt
      }
      b.refresh();
    }
  }

  /// The mistakes of F23/F27's angular update: the opposite sign, or the change without 1/I.
  void mistakenSpin(Rigid& b, double before) const {
    const double change = b.angularVelocity - before;
    if (o_.angularSign) b.angularVelocity = before - change;
    if (o_.noInverseInertia) b.angularVelocity = before + change / b.invInertia;
  }

  /// F23, F27 act only while approaching; the mistake acts on a separating contact too, as if along -n.
  Vec2 impulseNormal(Vec2 n, double vn) const { return o_.separatingImpulse && vn >= 0.0 ? -n : n; }
  double impulseRestitution(double e) const { return o_.eForOnePlusE ? e - 1.0 : e; }

  void resolvePairs() {
    // The bounding circles that touch at the start of the pass, then in order the bounding boxes and F24.
    candidates_.clear();
    const std::size_t n = bodies_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec2 d = bodies_[i].position - bodies_[j].position;
        const double reach = bodies_[i].boundingRadius + bodies_[j].boundingRadius;
        if (d.x * d.x + d.y * d.y <= reach * reach) candidates_.emplace_back(i, j);
      }
    for (const auto& [i, j] : candidates_) resolvePair(i, j);
  }

  void resolvePair(std::size_t i, std::size_t j) {
    Rigid& b1 = bodies_[i];
    Rigid& b2 = bodies_[j];
    if (b1.lo.x > b2.hi.x || b1.lo.y > b2.hi.y || b2.lo.x > b1.hi.x || b2.lo.y > b1.hi.y) return;
    PolygonContact c;
    smallestOverlap(b1.world, b2.world, c);  // F24
    if (!(c.depth > 0.0)) return;
    c.point = contactPoint(b1.world, b2.world);  // F26
    const double spin1 = b1.angularVelocity, spin2 = b2.angularVelocity;
    const double vnSeen = dot(b1.pointVelocity(c.point) - b2.pointVelocity(c.point), c.normal);
    const Vec2 n = impulseNormal(c.normal, vnSeen);
    // F27 (corrected), n from body 2 to body 1, only while approaching.
    const double vn = dot(b1.pointVelocity(c.point) - b2.pointVelocity(c.point), n);
    if (!(vn >= 0.0)) {
      const double r1n = cross(c.point - b1.position, n), r2n = cross(c.point - b2.position, n);
      const double k = b1.invMass + b2.invMass + r1n * r1n * b1.invInertia + r2n * r2n * b2.invInertia;
      const double j27 = -(1.0 + impulseRestitution(scene_.pairRestitution[i * bodies_.size() + j])) * vn / k;
      b1.velocity += (j27 * b1.invMass) * n;
      b2.velocity -= (j27 * b2.invMass) * n;
      b1.angularVelocity += j27 * r1n * b1.invInertia;
      b2.angularVelocity -= j27 * r2n * b2.invInertia;
    }
    mistakenSpin(b1, spin1);
    mistakenSpin(b2, spin2);
    if (!o_.noCorrection) {  // F28 (corrected): the lighter body moves more
      const double w1 = b1.invMass / (b1.invMass + b2.invMass);
      b1.position += (w1 * c.depth) * c.normal;
      b2.position -= ((1.0 - w1) * c.depth) * c.normal;
    }
    b1.refresh();
    b2.refresh();
  }

  void resolvePlanes() {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      Rigid& b = bodies_[i];
      for (std::size_t k = 0; k < planes_.size(); ++k) {
        // F22: the vertices behind the plane; the contact is their mean, the depth the deepest one's.
        const Plane2& pl = planes_[k];
        Vec2 sum;
        int count = 0;
        double depth = 0.0;
        for (const Vec2& p : b.world) {
          const double s = dot(p - pl.point, pl.normal);
          if (s >= 0.0) continue;
          sum += p, ++count;
          if (-s > depth) depth = -s;
        }
        if (count == 0) continue;
        const Vec2 point = sum / double(count);
        const double e = scene_.staticRestitution[i * planes_.size() + k];
        respondPlane(b, point, pl.normal, e);
        if (!o_.noCorrection) b.position += depth * pl.normal;  // pushed out by the depth (F28, plane of mass ∞)
        b.refresh();
      }
    }
  }

  void respondPlane(Rigid& b, Vec2 point, Vec2 planeNormal, double e) {
    const double spin = b.angularVelocity;
    const Vec2 n = impulseNormal(planeNormal, dot(b.pointVelocity(point), planeNormal));
    const double vn = dot(b.pointVelocity(point), n);
    if (!(vn >= 0.0)) {  // F23 (corrected), only while approaching
      const double rn = cross(point - b.position, n);
      const double j23 = -(1.0 + impulseRestitution(e)) * vn / (b.invMass + rn * rn * b.invInertia);
      b.velocity += (j23 * b.invMass) * n;
      b.angularVelocity += j23 * rn * b.invInertia;  // (GP × j n)/I_G
    }
    mistakenSpin(b, spin);
  }
};

// ---------------------------------------------------------------------------------------------------------------

std::string readInput(const std::string& path) {
  std::ostringstream text;
  if (path.empty()) {
    text << std::cin.rdbuf();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("cannot open '" + path + "'");
    text << in.rdbuf();
  }
  return text.str();
}

template <typename World>
void run(const Scene& scene, const Options& o, const char* header) {
  World world(scene, o);
  CsvWriter out;
  out.text(header);
  for (long long k = 0;; ++k) {
    world.write(out, static_cast<double>(k) * scene.dt);  // t = k dt
    if (k == scene.stepCount) break;
    world.step();
  }
  out.flush();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    readSwitches(optionsFileWords(), false, options);
    readSwitches(std::vector<std::string>(argv + 1, argv + argc), true, options);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "solve: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    const Scene scene = readScene(readInput(options.scenePath));
    if (scene.rigid()) run<RigidWorld>(scene, options, "t,body,x,y,z,vx,vy,vz,angle,omega\n");
    else run<PointWorld>(scene, options, "t,body,x,y,z,vx,vy,vz\n");
  } catch (const Unsupported& e) {
    std::fprintf(stderr, "solve: not supported: %s\n", e.what());
    return 3;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "solve: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solve: %s\n", e.what());
    return 1;
  }
  return 0;
}
