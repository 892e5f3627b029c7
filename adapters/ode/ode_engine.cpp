// SPDX-License-Identifier: MIT
// ODE adapter: spheres and particles among static planes, spheres and triangles, with gravity (F6), damping (F7),
// springs (F8), attraction (F9) and ε, μ per pair (F11).
#include "adapters/ode/ode_engine.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/ode/ode_collision.h"
#include "adapters/pair_forces.h"

namespace pba::adapters {
namespace {

static_assert(sizeof(dReal) == 8, "link the double-precision libode (docs/findings.md)");

/// World CFM of the textbook profile, dimensionless per step; 1e-5 or more visibly softens bounces (docs/findings.md).
constexpr double kWorldCfm = 1e-10;
/// Most dynamic bodies for which the textbook profile uses dWorldStep: its Dantzig LCP grows as the cube of the
/// contact count (measured: 25 ms per step for 200 spheres settled in a box, 100 times dWorldQuickStep), so
/// larger scenes get dWorldQuickStep.
constexpr std::size_t kDirectStepMaxBodies = 20;
/// dWorldQuickStep iterations: ODE's default (objects.cpp:72), set explicitly in the textbook profile.
constexpr int kQuickStepIterations = 20;

constexpr const char* kTextbookSettings =
    "dSweepAndPruneSpace for bodies, static spheres and triangles, sorted along the axis the scene spreads most "
    "along; planes = non-placeable dCreatePlane(n, n.p) outside the space, passed to dCollide with each body whose "
    "signed gap is below 1e-9 m; world CFM=1e-10, ERP=0.2 (default); auto-disable off; finite rotation mode on; "
    "dCreateSphere + dMassSetSphereTotal(m,r); static sphere = body-less dCreateSphere; triangle = one "
    "dCreateTriMesh per triangle (dGeomTriMeshDataBuildDouble, winding a,b,c kept, so ODE's face normal is "
    "(b-a)x(c-a); ODE pushes a sphere out along it, so one-sided); particle = 1 mm sphere against planes and "
    "triangles moved back 1 mm and static spheres shrunk 1 mm (contact at its centre; it meets a dynamic sphere at "
    "r + 1 mm); dCollide up to 4 contacts for every pair but particle-particle; contact surface zeroed, then "
    "mode=dContactBounce|dContactApprox1 (mu as a Coulomb coefficient, not ODE's default force limit), mu=scene "
    "mu, bounce=scene e (any pair: set per contact), bounce_vel=0; contact joints emptied after each step; F7 as "
    "dBodyAddForce(-k v) before each step; F8 springs and F9 attraction (corrected) as dBodyAddForce from the "
    "positions at the start of each step; dReal=double; stepper rule: dWorldStep(w,dt) (Dantzig LCP, cubic in "
    "the contacts) for at most 20 dynamic bodies, dWorldQuickStep(w,dt) (20 iterations, SOR 1.3) above";
constexpr const char* kDefaultsSettings =
    "dWorldQuickStep(w,dt) (20 iterations, SOR 1.3: defaults); spaces, shapes and particle as 'ode'; world at "
    "ODE's defaults (CFM=1e-10 in double, ERP=0.2, auto-disable off, infinitesimal rotation update); ODE has no "
    "contact defaults, so the surface is demo_boxstack's (not its world tweaks): mode=dContactBounce|"
    "dContactSoftCFM, mu=dInfinity (scene mu ignored), bounce=scene e, bounce_vel=0.1 m/s, soft_cfm=0.01; F7 as "
    "dBodySetLinearDamping(k*dt/m) (ODE damps per step, after the position update, only while |v| > 0.01 m/s, "
    "the default threshold); F8 and F9 as in 'ode' (ODE has neither); dReal=double";
/// settings() suffix of an ODE engine built with WallShape::Boxes (bench only).
constexpr const char* kBoxWallsSettings =
    "; walls as users build them: each plane a body-less dCreateBox in the space, 1 m thick behind the plane, "
    "reaching 1 m past the bodies' bounding box";

/// ODE's messages (e.g. "LCP internal error" when dWorldStep meets a degenerate row of touching contacts): the
/// first of each number is printed, the repeats counted silently, so a run's log stays readable.
void onOdeMessage(int num, const char* msg, va_list ap) {
  static std::set<int> seen;
  if (!seen.insert(num).second) return;
  std::fprintf(stderr, "ODE message %d: ", num);
  std::vfprintf(stderr, msg, ap);
  std::fprintf(stderr, " (repeats of this message are not printed)\n");
}

/// ODE's global data is set up once per process, and its collision data (the trimesh colliders' cache) once per
/// thread that collides; dCloseODE is never called here (it would end every engine).
void initOde() {
  static const bool isDouble = [] {
    dInitODE2(0);
    dSetMessageHandler(onOdeMessage);
    return dCheckConfiguration("ODE_double_precision") == 1;
  }();
  if (!isDouble) throw std::runtime_error("ode: libode is not the double-precision build (dCheckConfiguration)");
  thread_local const bool threadData = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!threadData) throw std::runtime_error("ode: dAllocateODEDataForThread failed");
}

/// Heaviest body ODE takes at time step dt, kg. The world CFM softens every contact: ODE solves it with
/// 1/m + CFM/dt where F11 has 1/m, so a heavy body sinks into what it rests on (measured, a ball dropped 1.5 m at
/// dt = 1e-3 s: 5 mm deeper at m CFM/dt = 1e-3, 0.45 m at 0.1). ODE takes m CFM/dt <= 1e-4.
constexpr double kMaxMassCfmPerStep = 1e-4;

std::string shortest(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

bool checkMasses(const Scene& s, std::string* why) {
  // Without anything to touch there is no contact to give way: a heavy body in free flight or on springs is fine.
  if (s.planes.empty() && s.staticSpheres.empty() && s.triangles.empty() && s.bodies.size() < 2) return true;
  const double heaviest = kMaxMassCfmPerStep * s.timeStep / kWorldCfm;
  for (const Body& b : s.bodies) {
    if (b.mass <= heaviest) continue;
    if (why)
      *why = "body '" + b.name + "' of " + shortest(b.mass) +
             " kg is too heavy for ODE's world CFM = " + shortest(kWorldCfm) + " at dt = " + shortest(s.timeStep) +
             " s: its contacts would give way (ODE takes m CFM / dt <= 1e-4, here m <= " + shortest(heaviest) + " kg)";
    return false;
  }
  return true;
}

struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
struct GroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};

class OdeEngine final : public Engine {
 public:
  OdeEngine(EngineProfile profile, std::string name, WallShape walls)
      : profile_(profile), name_(std::move(name)), walls_(walls) {}
  ~OdeEngine() override { clear(); }

  std::string name() const override { return name_; }
  /// ODE fills the contact surface per contact, so any ε and μ per pair can be expressed.
  bool supports(const Scene& scene, std::string* whyNot) const override {
    return checkSceneShapes(scene, whyNot) && checkMasses(scene, whyNot);
  }
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override;

 private:
  bool textbook() const { return profile_ == EngineProfile::Textbook; }
  void clear();
  void createWorld(const Vec3& gravity);
  void addBody(const Body& b, std::size_t i, double k);

  EngineProfile profile_;
  std::string name_;  // the profile name the harness gave it
  WallShape walls_;
  double dt_ = 0.0;         ///< s
  bool quickStep_ = false;  ///< this scene's stepper: dWorldQuickStep, else dWorldStep
  bool loaded_ = false;
  std::vector<double> k_;                   ///< F7 coefficient per body for dBodyAddForce, N·s/m (Textbook)
  std::vector<dBodyID> bodies_;             ///< scene order; owned by world_
  std::unique_ptr<PairForces> pairForces_;  ///< F8, F9 (both profiles)
  // Destroyed bottom-up: contact joints, then the geometry with its space, then the world with its bodies.
  std::unique_ptr<dxWorld, WorldDeleter> world_;
  std::unique_ptr<OdeCollision> collision_;
  std::unique_ptr<dxJointGroup, GroupDeleter> group_;
};

std::string OdeEngine::settings() const {
  const std::string profile = std::string(textbook() ? kTextbookSettings : kDefaultsSettings) +
                              (walls_ == WallShape::Boxes ? kBoxWallsSettings : "");
  if (!loaded_) return profile + "; no scene loaded";
  const std::string stepper = quickStep_ ? "dWorldQuickStep(w,dt), 20 iterations" : "dWorldStep(w,dt)";
  return profile + "; this scene (" + std::to_string(bodies_.size()) + " dynamic bodies): " + stepper +
         ", sweep and prune axes " + collision_->axes().name;
}

void OdeEngine::clear() {
  group_.reset();
  collision_.reset();
  world_.reset();
  bodies_.clear();
  k_.clear();
  pairForces_.reset();
  loaded_ = false;
}

void OdeEngine::load(const Scene& scene) {
  std::string why;
  if (!supports(scene, &why)) throw std::invalid_argument(name() + ": " + why);
  initOde();
  clear();
  dt_ = scene.timeStep;
  quickStep_ = !textbook() || scene.bodies.size() > kDirectStepMaxBodies;
  createWorld(scene.gravity);
  collision_ = std::make_unique<OdeCollision>(scene, textbook(), walls_);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) addBody(scene.bodies[i], i, scene.dampingOf(i));
  if (scene.hasPairForces()) pairForces_ = std::make_unique<PairForces>(scene);
  loaded_ = true;
}

void OdeEngine::createWorld(const Vec3& gravity) {
  // dWorldQuickStep shuffles its constraints with ODE's one global random generator (quickstep.cpp,
  // RANDOMLY_REORDER_CONSTRAINTS), so a run would depend on every ODE run before it in the process. Seeded here,
  // each run is the same whatever ran before it (and in whichever worker process of `crosscheck run -j N`).
  dRandSetSeed(0);
  world_.reset(dWorldCreate());
  group_.reset(dJointGroupCreate(0));
  dWorldSetGravity(world_.get(), gravity.x(), gravity.y(), gravity.z());  // F6
  if (!textbook()) return;                                                // Defaults: ODE's own world values
  dWorldSetCFM(world_.get(), kWorldCfm);
  dWorldSetAutoDisableFlag(world_.get(), 0);  // already ODE's default; stated so a reader need not check
  dWorldSetQuickStepNumIterations(world_.get(), kQuickStepIterations);
}

void OdeEngine::addBody(const Body& b, std::size_t i, double k) {
  dBodyID body = dBodyCreate(world_.get());
  dMass m;
  dMassSetSphereTotal(&m, b.mass, collisionRadius(b));
  dBodySetMass(body, &m);
  dBodySetPosition(body, b.position.x(), b.position.y(), b.position.z());
  dBodySetLinearVel(body, b.velocity.x(), b.velocity.y(), b.velocity.z());
  dBodySetAngularVel(body, 0.0, 0.0, b.angularVelocity);
  if (textbook()) {
    dBodySetFiniteRotationMode(body, 1);  // exact rotation update (docs/findings.md)
    k_.push_back(k);
  } else {
    // F7 through ODE's damping v *= (1 - scale) once per step (docs/findings.md), so the scale depends on dt.
    dBodySetLinearDamping(body, k * dt_ / b.mass);
    k_.push_back(0.0);
  }
  collision_->addBody(body, b, i);
  bodies_.push_back(body);
}

void OdeEngine::step() {
  if (!world_) throw std::logic_error(name() + ": step() before load()");
  // F7 (Textbook): F = -k v from the velocity at the start of the step; ODE zeroes forces after each step.
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (k_[i] == 0.0) continue;
    const dReal* v = dBodyGetLinearVel(bodies_[i]);
    dBodyAddForce(bodies_[i], -k_[i] * v[0], -k_[i] * v[1], -k_[i] * v[2]);
  }
  if (pairForces_) {  // F8, F9 from the positions at the start of the step, like F7
    std::vector<Vec3> x;
    for (dBodyID b : bodies_) x.push_back(Vec3(dBodyGetPosition(b)[0], dBodyGetPosition(b)[1], dBodyGetPosition(b)[2]));
    const std::vector<Vec3> f = pairForces_->at(x);
    for (std::size_t i = 0; i < bodies_.size(); ++i) dBodyAddForce(bodies_[i], f[i].x(), f[i].y(), f[i].z());
  }
  collision_->collide(world_.get(), group_.get());
  const int ok = quickStep_ ? dWorldQuickStep(world_.get(), dt_) : dWorldStep(world_.get(), dt_);
  dJointGroupEmpty(group_.get());  // contact joints live for one step
  if (!ok) throw std::runtime_error(name() + ": the world step failed (ODE ran out of memory)");
}

std::vector<BodyState> OdeEngine::state() const {
  std::vector<BodyState> out;
  out.reserve(bodies_.size());
  for (dBodyID b : bodies_) {
    const dReal* x = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    BodyState s;
    s.position = Vec3(x[0], x[1], x[2]);
    s.velocity = Vec3(v[0], v[1], v[2]);
    s.angularVelocity = dBodyGetAngularVel(b)[2];
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::unique_ptr<pba::Engine> makeOdeEngine(EngineProfile profile, std::string name, WallShape walls) {
  return std::make_unique<OdeEngine>(profile, std::move(name), walls);
}

std::unique_ptr<pba::Engine> makeOdeEngine(EngineProfile profile, std::string name) {
  return makeOdeEngine(profile, std::move(name), WallShape::Planes);
}

}  // namespace pba::adapters
