// SPDX-License-Identifier: MIT
// DART adapter: spheres and particles among static planes and spheres, with gravity (F6), damping (F7), springs
// (F8), attraction (F9) and ε per pair (F11) through DART's product rule. Every DART header is included here only.
#include "adapters/dart/dart_engine.h"

#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/PgsBoxedLcpSolver.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/PlaneShape.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "adapters/bullet/product_rule.h"
#include "adapters/pair_forces.h"

namespace pba::adapters {
namespace {

namespace dd = dart::dynamics;
namespace dc = dart::collision;
using ContactParams = dart::constraint::ContactConstraint;

static_assert(std::is_same_v<decltype(Eigen::Vector3d::Zero()(0)), double>, "DART keeps its state in double");

/// DART 6.12's contact parameters (ContactConstraint.cpp: DART_ERP, DART_MAX_ERV, DART_CFM). They are static members
/// of ContactConstraint, shared by every world in the process, so step() sets them before each world step.
constexpr double kDartErp = 0.01;     ///< fraction of the depth per step turned into separating velocity
constexpr double kDartMaxErv = 1e-3;  ///< m/s: the most that penetration correction adds
constexpr double kDartCfm = 1e-5;     ///< relative: A_ii (1 + CFM), the impulse scaled by 1/(1 + CFM)
/// The smallest CFM DART's setter takes without a warning (ContactConstraint::setConstraintForceMixing): an impulse
/// 1e-9 short, against 1e-5 at the default (measured: v 2e-5 m/s off in a head-on hit at 2 m/s).
constexpr double kTextbookCfm = 1e-9;
/// Most dynamic bodies for which the textbook profile keeps DART's Dantzig LCP (exact, cubic in the contacts of one
/// island); larger scenes get DART's projected Gauss-Seidel (measured: docs/findings.md, DART).
constexpr std::size_t kDantzigMaxBodies = 20;

constexpr const char* kTextbookSettings =
    "World::step() once per dt (semi-implicit Euler, double); FCLCollisionDetector with setPrimitiveShapeType("
    "PRIMITIVE) (analytic sphere-sphere and sphere-box) and DART contact points; plane = BoxShape of 1e4 m on a "
    "WeldJoint skeleton, its top face the plane (FCL's broad phase fails on halfspaces); static sphere = SphereShape "
    "on a WeldJoint skeleton; sphere = SphereShape on a FreeJoint, inertia 2/5 m r^2; particle = 1 mm sphere "
    "against planes moved back 1 mm and static spheres shrunk 1 mm; no particle-particle contacts (collision "
    "filter); restitution per shape from the product rule (DART uses e_a e_b), friction per shape = the scene's "
    "(DART takes the min); CFM=1e-9; ERP=0.01, max ERV=1e-3 m/s, error allowance 0 (DART's defaults, set "
    "explicitly); DART's fixed bounce threshold (no bounce when e v_in <= 0.1 m/s) cannot be changed; no sleeping "
    "(DART has none); F7, F8 and F9 as addExtForce from the state at the start of each step; LCP rule: "
    "DantzigBoxedLcpSolver (PGS fallback) for at most 20 dynamic bodies, PgsBoxedLcpSolver (30 iterations, "
    "DART's default option) without fallback above";
constexpr const char* kDefaultsSettings =
    "World::step() once per dt; the World's own collision detector: FCL with primitives as meshes (a sphere is a "
    "triangulated ball); plane = PlaneShape(n, n.p), which DART's FCL turns into a thin 1000 m box mesh; spheres, "
    "static spheres and particle as 'dart'; restitution per shape from the product rule (DART's default is 0: "
    "nothing bounces); friction 1 per shape (DART's default; min rule); CFM=1e-5, ERP=0.01, max ERV=1e-3 m/s "
    "(defaults); DantzigBoxedLcpSolver with PGS fallback (default) for every scene; F7 as the FreeJoint's damping "
    "coefficient k on its three linear dofs (DART's damping, implicit in the step); F8 and F9 as in 'dart'";

/// More than kDantzigMaxBodies bodies under gravity: they come to rest on each other in one island of contacts.
bool isPile(const Scene& s) { return s.bodies.size() > kDantzigMaxBodies && s.gravity != Vec3::Zero(); }

/// What a collision object stands for: which pairs may touch is decided by these roles (F10 for particles).
enum class Role { Sphere, Particle, StaticForSpheres, StaticForParticles };

/// Suffix of a static object's skeleton name: DART renames (and reports) a duplicate name, and a scene with
/// particles has each static twice.
const char* copyName(Role role) { return role == Role::StaticForParticles ? " (moved back for particles)" : ""; }

/// m: side of the box that stands for a plane. FCL's broad phase (DynamicAABBTreeCollisionManager) recurses without
/// end on the infinite bounds of a halfspace (measured: a stack overflow in HierarchyTree::topdown_0 with 200
/// spheres and 1, 2 or 5 planes), so a plane is this box behind it: 10 km of plane around its point, 10 km deep.
constexpr double kPlaneBox = 1e4;

/// DART's collision filter for a scene: spheres meet everything for spheres and each other and particles, particles
/// meet the statics moved back for them, and statics never meet statics. O(1) per pair.
class SceneFilter final : public dc::CollisionFilter {
 public:
  void add(const dd::ShapeFrame* frame, Role role) { roles_[frame] = role; }
  bool ignoresCollision(const dc::CollisionObject* a, const dc::CollisionObject* b) const override {
    return !touches(roles_.at(a->getShapeFrame()), roles_.at(b->getShapeFrame()));
  }

 private:
  static bool touches(Role a, Role b) {
    if (a > b) std::swap(a, b);
    if (a == Role::Sphere) return b != Role::StaticForParticles;
    return a == Role::Particle && b == Role::StaticForParticles;
  }
  std::unordered_map<const dd::ShapeFrame*, Role> roles_;
};

/// The scene's restitution per object (ObjectIds order) whose products give every pair its ε (DART multiplies the
/// two shapes' coefficients, ContactConstraint.cpp), and one friction for all objects (DART takes the min of the
/// two), or false with the reason.
bool perObjectMaterials(const Scene& s, std::vector<double>* restitution, double* friction, std::string* why) {
  const MaterialIndex index(s);
  std::vector<double> e;
  if (!factorAsProduct(s, index, &Material::restitution, "restitution", &e, why)) return false;
  for (const Material& m : s.materials)
    if (m.friction != s.defaultMaterial.friction) {
      if (why)
        *why =
            "DART combines friction as the min of the two shapes' coefficients; this adapter gives every shape "
            "one value, and the scene's pairs ask for different ones";
      return false;
    }
  if (restitution) *restitution = std::move(e);
  if (friction) *friction = s.defaultMaterial.friction;
  return true;
}

void setMaterial(dd::ShapeNode* node, double restitution, double friction) {
  node->getDynamicsAspect()->setRestitutionCoeff(restitution);
  node->getDynamicsAspect()->setFrictionCoeff(friction);
}

/// A skeleton of one body welded to the world at `at`, carrying `shape`.
dd::ShapeNode* addStatic(dart::simulation::World& world, const std::string& name, dd::ShapePtr shape,
                         const Eigen::Isometry3d& at) {
  dd::SkeletonPtr skel = dd::Skeleton::create(name);
  auto pair = skel->createJointAndBodyNodePair<dd::WeldJoint>();
  pair.first->setTransformFromParentBodyNode(at);
  world.addSkeleton(skel);
  return pair.second->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(std::move(shape));
}

class DartEngine final : public Engine {
 public:
  DartEngine(EngineProfile profile, std::string name) : profile_(profile), name_(std::move(name)) {}

  std::string name() const override { return name_; }
  /// Triangles are refused: DART 6.12's MeshShape takes an assimp scene (a loaded file), not three vertices.
  bool supports(const Scene& scene, std::string* whyNot) const override {
    if (!checkSceneShapes(scene, whyNot)) return false;
    if (!scene.triangles.empty()) {
      if (whyNot)
        *whyNot =
            "DART 6.12 has no triangle shape: its MeshShape is built from an assimp aiScene (a loaded mesh "
            "file), not from three vertices";
      return false;
    }
    if (textbook() && isPile(scene)) {
      if (whyNot)
        *whyNot =
            "a pile (more than 20 bodies under gravity): DART's result there follows the order of its "
            "contacts, which follows heap addresses (measured: two suite runs of box_settle gave a deepest "
            "overlap of 7.7 and 13.4 mm), so its report would change run to run; it also takes 57 s (16 ms a "
            "step with PGS on the dense matrix of the pile)";
      return false;
    }
    if (!textbook() && scene.bodies.size() > kDantzigMaxBodies) {
      if (whyNot)
        *whyNot =
            "DART as shipped (Dantzig LCP on FCL's meshes) needs about 0.14 s a step for box_settle's 200 "
            "spheres (measured: 7 min for the scene); this informational profile runs scenes of at most 20 "
            "bodies";
      return false;
    }
    return perObjectMaterials(scene, nullptr, nullptr, whyNot);
  }
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override;

 private:
  bool textbook() const { return profile_ == EngineProfile::Textbook; }
  void createWorld(const Scene& scene);
  void addBody(const Body& b, double restitution, double friction, double k);
  void addStatics(const Scene& scene, const std::vector<double>& e, double friction);
  void addPlane(const Plane& p, double back, Role role, double e, double friction);
  void addForces();

  EngineProfile profile_;
  std::string name_;
  bool pgs_ = false;      ///< this scene's LCP solver: PGS, else Dantzig
  bool stepped_ = false;  ///< step() was called since load()
  std::shared_ptr<dart::simulation::World> world_;
  std::shared_ptr<SceneFilter> filter_;
  std::vector<dd::BodyNode*> bodies_;  ///< scene order; owned by world_
  std::vector<double> k_;              ///< F7 coefficient per body for addExtForce, N·s/m (Textbook)
  std::unique_ptr<PairForces> pairForces_;
};

std::string DartEngine::settings() const {
  const std::string profile = textbook() ? kTextbookSettings : kDefaultsSettings;
  if (!world_) return profile + "; no scene loaded";
  return profile + "; this scene (" + std::to_string(bodies_.size()) +
         " dynamic bodies): " + (pgs_ ? "PgsBoxedLcpSolver" : "DantzigBoxedLcpSolver");
}

/// Calls `f` with std::cerr caught: what DART wrote there is written on unless it holds `known`, a warning of
/// DART's whose cause is measured and documented (anything else DART writes then still is).
template <class F>
void withoutKnownWarning(const char* known, F&& f) {
  std::ostringstream said;
  std::streambuf* const stderrBuf = std::cerr.rdbuf(said.rdbuf());
  try {
    f();
  } catch (...) {
    std::cerr.rdbuf(stderrBuf);
    std::cerr << said.str();
    throw;
  }
  std::cerr.rdbuf(stderrBuf);
  if (said.str().find(known) == std::string::npos) std::cerr << said.str();
}

/// FCL with analytic primitives and DART's contact points. DART warns on stderr that FCL's primitives are
/// incomplete; sphere-sphere and sphere-box are analytic and measured right (docs/findings.md, DART), so that one
/// warning is not printed.
std::shared_ptr<dc::FCLCollisionDetector> primitiveFcl() {
  auto fcl = dc::FCLCollisionDetector::create();
  withoutKnownWarning("primitive shape collision feature",
                      [&] { fcl->setPrimitiveShapeType(dc::FCLCollisionDetector::PRIMITIVE); });
  fcl->setContactPointComputationMethod(dc::FCLCollisionDetector::DART);
  return fcl;
}

void DartEngine::createWorld(const Scene& scene) {
  world_ = dart::simulation::World::create(name_);
  world_->setTimeStep(scene.timeStep);
  world_->setGravity(scene.gravity);  // F6
  dart::constraint::ConstraintSolver* solver = world_->getConstraintSolver();
  if (textbook()) solver->setCollisionDetector(primitiveFcl());  // Defaults: the World's FCL, primitives as meshes
  pgs_ = textbook() && scene.bodies.size() > kDantzigMaxBodies;
  if (pgs_) {
    auto* boxed = static_cast<dart::constraint::BoxedLcpConstraintSolver*>(solver);
    boxed->setBoxedLcpSolver(std::make_shared<dart::constraint::PgsBoxedLcpSolver>());
    // Without this, every step PGS stops short of its tolerance falls back to Dantzig on the whole island
    // (measured: 16 ms a step for 200 spheres in the box of 5 planes, 90 % of it in Dantzig's dSolveL1).
    boxed->setSecondaryBoxedLcpSolver(nullptr);
  }
  filter_ = std::make_shared<SceneFilter>();
  solver->getCollisionOption().collisionFilter = filter_;
}

void DartEngine::load(const Scene& scene) {
  std::string why;
  if (!supports(scene, &why)) throw std::invalid_argument(name() + ": " + why);
  std::vector<double> e;
  double friction = 0.0;
  perObjectMaterials(scene, &e, &friction, nullptr);
  if (!textbook()) friction = 1.0;  // DART's default DynamicsAspect friction
  bodies_.clear();
  k_.clear();
  pgs_ = false;
  stepped_ = false;
  createWorld(scene);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) addBody(scene.bodies[i], e[i], friction, scene.dampingOf(i));
  addStatics(scene, e, friction);
  pairForces_ = scene.hasPairForces() ? std::make_unique<PairForces>(scene) : nullptr;
}

void DartEngine::addBody(const Body& b, double restitution, double friction, double k) {
  dd::SkeletonPtr skel = dd::Skeleton::create(b.name);
  auto pair = skel->createJointAndBodyNodePair<dd::FreeJoint>();
  dd::FreeJoint* joint = pair.first;
  dd::BodyNode* body = pair.second;
  const double r = collisionRadius(b);
  body->setInertia(dd::Inertia(b.mass, Eigen::Vector3d::Zero(), 0.4 * b.mass * r * r * Eigen::Matrix3d::Identity()));
  dd::ShapeNode* node =
      body->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(std::make_shared<dd::SphereShape>(r));
  setMaterial(node, restitution, friction);
  filter_->add(node, isParticle(b) ? Role::Particle : Role::Sphere);
  Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
  tf.translation() = b.position;
  joint->setTransform(tf);
  joint->setLinearVelocity(b.velocity);
  joint->setAngularVelocity(Eigen::Vector3d(0.0, 0.0, b.angularVelocity));
  if (textbook()) {
    k_.push_back(k);
  } else {  // DART's own damping: -k q̇ on the FreeJoint's linear dofs (3, 4, 5), solved implicitly in the step
    for (std::size_t dof = 3; dof < 6; ++dof) joint->setDampingCoefficient(dof, k);
    k_.push_back(0.0);
  }
  world_->addSkeleton(skel);
  bodies_.push_back(body);
}

void DartEngine::addPlane(const Plane& p, double back, Role role, double e, double friction) {
  const Vec3 n = p.normal.normalized();
  dd::ShapePtr shape;
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  if (textbook()) {  // a box of side kPlaneBox whose top face is the plane (moved back by `back`)
    at.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), n).toRotationMatrix();
    at.translation() = p.point - (back + 0.5 * kPlaneBox) * n;
    shape = std::make_shared<dd::BoxShape>(Vec3::Constant(kPlaneBox));
  } else {  // what a user writes: PlaneShape(n, offset), the plane n·x = offset (DART meshes it as a thin box)
    shape = std::make_shared<dd::PlaneShape>(n, n.dot(p.point) - back);
  }
  dd::ShapeNode* node = addStatic(*world_, p.name + copyName(role), shape, at);
  setMaterial(node, e, friction);
  filter_->add(node, role);
}

void DartEngine::addStatics(const Scene& scene, const std::vector<double>& e, double friction) {
  const ObjectIds ids(scene);
  const bool particles = hasParticle(scene);
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    addPlane(scene.planes[j], 0.0, Role::StaticForSpheres, e[ids.plane(j)], friction);
    if (particles) addPlane(scene.planes[j], kParticleRadius, Role::StaticForParticles, e[ids.plane(j)], friction);
  }
  for (std::size_t j = 0; j < scene.staticSpheres.size(); ++j) {
    const StaticSphere& q = scene.staticSpheres[j];
    for (bool forParticles : {false, true}) {
      if (forParticles && !particles) continue;
      const double r = forParticles ? q.radius - kParticleRadius : q.radius;  // F10: the particle's centre on it
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = q.center;
      const Role role = forParticles ? Role::StaticForParticles : Role::StaticForSpheres;
      dd::ShapeNode* node = addStatic(*world_, q.name + copyName(role), std::make_shared<dd::SphereShape>(r), at);
      setMaterial(node, e[ids.sphere(j)], friction);
      filter_->add(node, role);
    }
  }
}

void DartEngine::addForces() {
  std::vector<Vec3> x;
  if (pairForces_)
    for (const dd::BodyNode* b : bodies_) x.push_back(b->getCOM());
  const std::vector<Vec3> f = pairForces_ ? pairForces_->at(x) : std::vector<Vec3>(bodies_.size(), Vec3::Zero());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    // F7 (Textbook): F = -k v from the velocity at the start of the step; F8, F9 from the positions then.
    const Vec3 force = f[i] - k_[i] * bodies_[i]->getCOMLinearVelocity();
    if (force != Vec3::Zero()) bodies_[i]->addExtForce(force, Eigen::Vector3d::Zero(), false, true);
  }
}

void DartEngine::step() {
  if (!world_) throw std::logic_error(name() + ": step() before load()");
  ContactParams::setErrorAllowance(0.0);
  ContactParams::setErrorReductionParameter(kDartErp);
  ContactParams::setMaxErrorReductionVelocity(kDartMaxErv);
  ContactParams::setConstraintForceMixing(textbook() ? kTextbookCfm : kDartCfm);
  addForces();
  // Defaults: at its first step DART's FCL finds a PlaneShape, which it builds as a thin box mesh, and says so on
  // stderr, once per scene (documented in docs/profiles.md, dart-defaults): not printed.
  if (!textbook() && !stepped_)
    withoutKnownWarning("PlaneShape is not supported by FCLCollisionDetector", [&] { world_->step(); });
  else world_->step();  // clears the external forces after the step
  stepped_ = true;
}

std::vector<BodyState> DartEngine::state() const {
  std::vector<BodyState> out;
  out.reserve(bodies_.size());
  for (const dd::BodyNode* b : bodies_) {
    BodyState s;
    s.position = b->getCOM();
    s.velocity = b->getCOMLinearVelocity();
    s.angularVelocity = b->getAngularVelocity().z();
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::unique_ptr<pba::Engine> makeDartEngine(EngineProfile profile, std::string name) {
  return std::make_unique<DartEngine>(profile, std::move(name));
}

}  // namespace pba::adapters
