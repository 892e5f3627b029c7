// SPDX-License-Identifier: MIT
// Chipmunk2D adapter: circles, boxes and convex polygons (F17–F20) among planes (segments) and static circles, with
// gravity (F6), damping (F7), point forces (F18) and ε per pair (F11).
#include "adapters/chipmunk/chipmunk_engine.h"

#include <chipmunk/chipmunk.h>
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/chipmunk/chipmunk_scene.h"

namespace pba::adapters {
namespace {

static_assert(sizeof(cpFloat) == sizeof(double), "the adapter expects Chipmunk's double build (CP_USE_DOUBLES)");

// The textbook's solver settings (docs/profiles.md has the reasons, tests/adapters/chipmunk_test.cpp the facts).
/// The impulse passes over every contact per step (default 10): a stack of three boxes converges to rest only at
/// about 100 (measured: at 10 the top box slides 9.6 cm in 5 s, at 30 it turns 1e-3 rad, at 100 nothing moves).
constexpr int kTextbookIterations = 100;
constexpr double kTextbookSlop = 0.0;  ///< m: no overlap is left uncorrected (default 0.1)
constexpr double kTextbookBias = 0.0;  ///< the overlap left after 1 s: 0, so the whole depth goes in one step

constexpr const char* kTextbookSettings =
    "cpSpaceStep(space,dt) once per step(); double (cpFloat, CP_USE_DOUBLES); positions then velocities within a "
    "step (the state after a step is explicit Euler's, F4); 100 iterations; collisionSlop 0; collisionBias 0 (the "
    "bias velocity removes the whole overlap in the next position update); sleeping off (sleepTimeThreshold "
    "INFINITY, the default); body = cpBodyNew(m, I) at G (cog 0), I = cpMomentForBox (F19), cpMomentForPoly, "
    "cpMomentForCircle (disc); box = cpBoxShapeNew(l,h,0), polygon = cpPolyShapeNewRaw (vertices as given), "
    "sphere = cpCircleShapeNew(r); no skin (radius 0); plane = static cpSegmentShapeNew of +-1000 m, radius 0; "
    "static sphere = static circle; friction 0 and elasticity 1 on every shape, and a preSolve handler that sets "
    "each arbiter's restitution to its pair's scene e (instead of Chipmunk's product e_a e_b); no restitution "
    "threshold (Chipmunk has none); F7 as cpBodyApplyForceAtWorldPoint(-k v) before each step; point force as "
    "cpBodyApplyForceAtWorldPoint (world axes) or AtLocalPoint (body axes) before each step that starts before "
    "its 'until'; Chipmunk clears the forces after each step";
constexpr const char* kDefaultsSettings =
    "cpSpaceStep(space,dt) once per step(); double; shapes, masses, segments (+-1000 m) and state as 'chipmunk'; "
    "Chipmunk's defaults: 10 iterations, collisionSlop 0.1 m, collisionBias pow(1 - 0.1, 60) (10 % of the overlap "
    "left after each 1/60 s), friction 0, sleeping off; elasticity the scene's e of each body's pair with the "
    "first static object on the body's shape and 1 on the statics, multiplied by Chipmunk (e_a e_b); F7 as a "
    "velocity function with Chipmunk's damping law v *= pow(exp(-k/m), dt) per step; point forces as in "
    "'chipmunk'";

/// The scene's pair materials by the object id each shape carries in its user data.
struct PairMaterials {
  explicit PairMaterials(const Scene& s) : index(s) {
    const ObjectIds ids(s);
    for (std::size_t id = 0; id < ids.size(); ++id) nameIds.push_back(index.nameId(ObjectIds::name(s, id)));
  }
  const Material& pair(std::size_t a, std::size_t b) const { return index.pair(nameIds[a], nameIds[b]); }
  MaterialIndex index;
  std::vector<int> nameIds;  ///< per object id
};

std::size_t objectId(const cpShape* shape) { return reinterpret_cast<std::uintptr_t>(cpShapeGetUserData(shape)); }

/// The textbook's preSolve: F11 with the pair's ε, replacing Chipmunk's product of the shapes' elasticities.
cpBool setPairRestitution(cpArbiter* arbiter, cpSpace* /*space*/, cpDataPointer data) {
  CP_ARBITER_GET_SHAPES(arbiter, a, b);
  const auto* materials = static_cast<const PairMaterials*>(data);
  cpArbiterSetRestitution(arbiter, materials->pair(objectId(a), objectId(b)).restitution);
  return cpTrue;  // the contact is processed
}

/// The defaults' F7: Chipmunk's own velocity update with the body's damping (its user data) in place of the
/// space's: v = v pow(exp(-k/m), dt) + (g + F/m) dt.
void dampedVelocity(cpBody* body, cpVect gravity, cpFloat /*damping*/, cpFloat dt) {
  const double rate = *static_cast<const double*>(cpBodyGetUserData(body));  // k/m, 1/s
  cpBodyUpdateVelocity(body, gravity, std::pow(std::exp(-rate), dt), dt);
}

cpVect toCp(const Vec2& v) { return cpv(v.x(), v.y()); }
cpVect toCp(const Vec3& v) { return cpv(v.x(), v.y()); }
Vec3 fromCp(const cpVect& v) { return Vec3(v.x, v.y, 0.0); }

/// A point force of the scene, with its body's index.
struct BodyForce {
  std::size_t body;
  PointForce force;
};

/// A new space. Debian's libchipmunk is a debug build whose first cpSpaceInit of a process prints a two-line banner to
/// stdout ("Initializing cpSpace - Chipmunk v7.0.3 (Debug Enabled)"), which would change the output of `crosscheck`
/// with the number of jobs; that first call runs with stdout pointed at /dev/null (the banner is printed once only).
cpSpace* newSpace() {
  static std::once_flag banner;
  std::call_once(banner, [] {
    std::fflush(stdout);
    const int saved = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    const bool silenced = saved >= 0 && null >= 0 && ::dup2(null, STDOUT_FILENO) >= 0;
    cpSpaceFree(cpSpaceNew());
    std::fflush(stdout);  // the banner leaves stdio's buffer while stdout is still /dev/null
    if (silenced) ::dup2(saved, STDOUT_FILENO);
    if (null >= 0) ::close(null);
    if (saved >= 0) ::close(saved);
  });
  return cpSpaceNew();
}

struct SpaceDeleter {
  void operator()(cpSpace* space) const { cpSpaceFree(space); }
};

class ChipmunkEngine final : public Engine {
 public:
  ChipmunkEngine(EngineProfile profile, std::string name) : profile_(profile), name_(std::move(name)) {}
  ~ChipmunkEngine() override { clear(); }

  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override { return checkChipmunkScene(scene, whyNot); }
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override { return textbook() ? kTextbookSettings : kDefaultsSettings; }

 private:
  bool textbook() const { return profile_ == EngineProfile::Textbook; }
  void clear();
  void setUpSpace(const Scene& scene);
  void addStatics(const Scene& scene);
  void addShape(cpShape* shape, std::size_t id, double elasticity);
  void addBody(const Scene& scene, std::size_t i);
  cpShape* buildShape(const Body& b, cpBody* body, double* moment) const;
  double defaultsElasticity(const Scene& scene, std::size_t i) const;

  EngineProfile profile_;
  std::string name_;
  double dt_ = 0.0;
  std::int64_t steps_ = 0;
  std::vector<double> k_;     ///< F7 coefficient per body, N·s/m (Textbook: a force)
  std::vector<double> rate_;  ///< k/m per body, 1/s (Defaults: the velocity function's user data)
  std::vector<BodyForce> forces_;
  std::unique_ptr<PairMaterials> materials_;
  std::unique_ptr<cpSpace, SpaceDeleter> space_;
  std::vector<cpBody*> bodies_;   ///< scene order; freed in clear()
  std::vector<cpShape*> shapes_;  ///< every shape, freed in clear()
};

void ChipmunkEngine::clear() {
  for (cpShape* s : shapes_) {
    cpSpaceRemoveShape(space_.get(), s);
    cpShapeFree(s);
  }
  for (cpBody* b : bodies_) {
    cpSpaceRemoveBody(space_.get(), b);
    cpBodyFree(b);
  }
  shapes_.clear();
  bodies_.clear();
  space_.reset();
  materials_.reset();
  k_.clear();
  forces_.clear();
  steps_ = 0;
}

void ChipmunkEngine::setUpSpace(const Scene& scene) {
  space_.reset(newSpace());
  cpSpace* space = space_.get();
  cpSpaceSetGravity(space, toCp(scene.gravity));  // F6
  if (textbook()) {
    cpSpaceSetIterations(space, kTextbookIterations);
    cpSpaceSetCollisionSlop(space, kTextbookSlop);
    cpSpaceSetCollisionBias(space, kTextbookBias);
    cpCollisionHandler* handler = cpSpaceAddDefaultCollisionHandler(space);
    handler->preSolveFunc = setPairRestitution;
    handler->userData = materials_.get();
  }  // Defaults: cpSpaceNew's 10 iterations, slop 0.1f m, bias powf(0.9f, 60) (chipmunk_test.cpp measures them)
  cpSpaceSetSleepTimeThreshold(space, INFINITY);  // sleeping off: Chipmunk's default
}

void ChipmunkEngine::load(const Scene& scene) {
  std::string why;
  if (!supports(scene, &why)) throw std::invalid_argument(name() + ": " + why);
  clear();
  dt_ = scene.timeStep;
  materials_ = std::make_unique<PairMaterials>(scene);
  setUpSpace(scene);
  addStatics(scene);
  rate_.assign(scene.bodies.size(), 0.0);  // sized once: the velocity functions keep pointers into it
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) addBody(scene, i);
  for (const PointForce& f : scene.pointForces)
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      if (scene.bodies[i].name == f.body) forces_.push_back({i, f});
}

void ChipmunkEngine::addShape(cpShape* shape, std::size_t id, double elasticity) {
  cpShapeSetUserData(shape, reinterpret_cast<cpDataPointer>(static_cast<std::uintptr_t>(id)));
  cpShapeSetFriction(shape, 0.0);  // μ 0: the course is frictionless (Chipmunk's default is 0 too)
  cpShapeSetElasticity(shape, elasticity);
  cpSpaceAddShape(space_.get(), shape);
  shapes_.push_back(shape);
}

void ChipmunkEngine::addStatics(const Scene& scene) {
  const ObjectIds ids(scene);
  cpBody* ground = cpSpaceGetStaticBody(space_.get());
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    // F10 in 2D: the plane is the line through its point along t ⊥ n; a segment is two-sided.
    const Plane& p = scene.planes[j];
    const Vec2 n = p.normal.head<2>().normalized();
    const Vec2 t(-n.y(), n.x());
    const Vec2 o = p.point.head<2>();
    addShape(
        cpSegmentShapeNew(ground, toCp(Vec2(o - kSegmentHalfLength * t)), toCp(Vec2(o + kSegmentHalfLength * t)), 0.0),
        ids.plane(j), 1.0);
  }
  for (std::size_t j = 0; j < scene.staticSpheres.size(); ++j) {
    const StaticSphere& q = scene.staticSpheres[j];
    addShape(cpCircleShapeNew(ground, q.radius, toCp(q.center)), ids.sphere(j), 1.0);
  }
}

double ChipmunkEngine::defaultsElasticity(const Scene& scene, std::size_t i) const {
  // One ε per body shape, statics 1: Chipmunk's product then gives it to the pair with the first static.
  const ObjectIds ids(scene);
  if (!scene.planes.empty()) return materials_->pair(i, ids.plane(0)).restitution;
  if (!scene.staticSpheres.empty()) return materials_->pair(i, ids.sphere(0)).restitution;
  return scene.defaultMaterial.restitution;
}

cpShape* ChipmunkEngine::buildShape(const Body& b, cpBody* body, double* moment) const {
  if (b.shape == Shape::Sphere) {
    *moment = cpMomentForCircle(b.mass, 0.0, b.radius, cpvzero);  // a disc: m r²/2
    return cpCircleShapeNew(body, b.radius, cpvzero);
  }
  if (b.shape == Shape::Box) {
    *moment = cpMomentForBox(b.mass, b.size.x(), b.size.y());  // F19: m (l² + h²)/12
    return cpBoxShapeNew(body, b.size.x(), b.size.y(), 0.0);
  }
  std::vector<cpVect> points;
  for (const Vec2& v : b.vertices) points.push_back(toCp(v));
  const int count = static_cast<int>(points.size());
  *moment = cpMomentForPoly(b.mass, count, points.data(), cpvzero, 0.0);  // uniform density about the centroid G
  return cpPolyShapeNewRaw(body, count, points.data(), 0.0);
}

void ChipmunkEngine::addBody(const Scene& scene, std::size_t i) {
  const Body& b = scene.bodies[i];
  double moment = 0.0;
  cpBody* body = cpBodyNew(b.mass, 1.0);
  cpShape* shape = buildShape(b, body, &moment);
  cpBodySetMoment(body, moment);
  cpBodySetPosition(body, toCp(b.position));  // the body origin is G: outlines are centred on it
  cpBodySetVelocity(body, toCp(b.velocity));
  cpBodySetAngle(body, b.angle);
  cpBodySetAngularVelocity(body, b.angularVelocity);
  const double k = scene.dampingOf(i);
  k_.push_back(textbook() ? k : 0.0);
  if (!textbook() && k > 0.0) {
    rate_[i] = k / b.mass;
    cpBodySetUserData(body, &rate_[i]);
    cpBodySetVelocityUpdateFunc(body, dampedVelocity);
  }
  cpSpaceAddBody(space_.get(), body);
  bodies_.push_back(body);
  addShape(shape, i, textbook() ? 1.0 : defaultsElasticity(scene, i));
}

void ChipmunkEngine::step() {
  if (!space_) throw std::logic_error(name() + ": step() before load()");
  const double t = static_cast<double>(steps_) * dt_;  // time at the start of this step
  for (std::size_t i = 0; i < bodies_.size(); ++i) {   // F7 (Textbook): -k v from the velocity at the step's start
    if (k_[i] == 0.0) continue;
    const cpVect v = cpBodyGetVelocity(bodies_[i]);
    cpBodyApplyForceAtWorldPoint(bodies_[i], cpvmult(v, -k_[i]), cpBodyGetPosition(bodies_[i]));
  }
  for (const BodyForce& f : forces_) {  // F18: a force at a material point also gives the moment (p - G) × F
    if (!(f.force.until > t)) continue;
    cpBody* body = bodies_[f.body];
    if (f.force.frame == ForceFrame::Body) cpBodyApplyForceAtLocalPoint(body, toCp(f.force.force), toCp(f.force.point));
    else cpBodyApplyForceAtWorldPoint(body, toCp(f.force.force), cpBodyLocalToWorld(body, toCp(f.force.point)));
  }
  cpSpaceStep(space_.get(), dt_);  // exactly one step of dt: Chipmunk has no accumulator
  ++steps_;
}

std::vector<BodyState> ChipmunkEngine::state() const {
  std::vector<BodyState> out;
  out.reserve(bodies_.size());
  for (const cpBody* b : bodies_) {
    BodyState s;
    s.position = fromCp(cpBodyGetPosition(b));
    s.velocity = fromCp(cpBodyGetVelocity(b));
    s.angle = cpBodyGetAngle(b);
    s.angularVelocity = cpBodyGetAngularVelocity(b);
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::unique_ptr<pba::Engine> makeChipmunkEngine(EngineProfile profile, std::string name) {
  return std::make_unique<ChipmunkEngine>(profile, std::move(name));
}

}  // namespace pba::adapters
