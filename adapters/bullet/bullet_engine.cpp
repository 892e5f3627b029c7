// SPDX-License-Identifier: MIT
// Bullet adapter: spheres and particles among static planes, spheres and triangles, or 2D boxes and polygons
// (F17–F23) as planar prisms, with gravity (F6), damping (F7), springs (F8), attraction (F9), point forces (F18)
// and ε, μ per pair (F11) through Bullet's product rule.
#include "adapters/bullet/bullet_engine.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "adapters/bullet/bullet_settings.h"
#include "adapters/bullet/convert.h"
#include "adapters/bullet/product_rule.h"
#include "adapters/bullet/rigid2d.h"
#include "adapters/pair_forces.h"

namespace pba::adapters {
namespace {

/// Bullet clamps the combined friction to this (btManifoldResult.cpp, MAX_FRICTION; docs/findings.md), dimensionless.
constexpr double kMaxCombinedFriction = 10.0;

// Collision filters (Bullet tests group & mask both ways): spheres meet spheres, particles and the true
// statics; particles meet spheres and the moved-back statics; two particles (points) never touch.
constexpr int kSphereBit = 1 << 0;
constexpr int kParticleBit = 1 << 1;
constexpr int kStaticForSpheresBit = 1 << 2;
constexpr int kStaticForParticlesBit = 1 << 3;
constexpr int kSphereMask = kSphereBit | kParticleBit | kStaticForSpheresBit;
constexpr int kParticleMask = kSphereBit | kStaticForParticlesBit;

/// Per-object restitution and friction (ObjectIds order) for the product rule.
struct ObjectMaterials {
  std::vector<double> e, mu;
};

/// A point force of the scene (F18), with its body's index.
struct BodyForce {
  std::size_t body;
  PointForce force;
};

class BulletEngine final : public Engine {
 public:
  BulletEngine(EngineProfile profile, std::string name, WallShape walls)
      : profile_(profile), name_(std::move(name)), walls_(walls) {}
  ~BulletEngine() override { clear(); }
  BulletEngine(const BulletEngine&) = delete;
  BulletEngine& operator=(const BulletEngine&) = delete;

  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override {
    return checkSceneShapes(scene, whyNot, true) && checkPlanar(scene, whyNot) && factor(scene, nullptr, whyNot);
  }
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override {
    const std::string walls = walls_ == WallShape::Boxes ? std::string("; ") + kBoxWallsSettings : "";
    return (textbook() ? kTextbookSettings : kDefaultsSettings) + walls;
  }

 private:
  bool textbook() const { return profile_ == EngineProfile::Textbook; }
  /// m: collision margin of the prisms (the textbook's measured choice, or Bullet's default).
  double margin() const;
  /// Boxes and polygons: the checks of rigid2DProblem (always true for scenes of spheres and particles).
  bool checkPlanar(const Scene& scene, std::string* why) const;
  bool factor(const Scene& scene, ObjectMaterials* out, std::string* why) const;
  void clear();
  void createWorld(const Vec3& gravity, bool planar);
  void addStatics(const Scene& scene, const ObjectMaterials& m);
  void addStatic(btCollisionShape* shape, const Vec3& origin, double e, double mu, bool forParticles,
                 const btQuaternion& turn = btQuaternion::getIdentity());
  /// The shape and pose of plane `p` moved back by `back` m: a btStaticPlaneShape, or a box (WallShape::Boxes).
  btCollisionShape* planeShape(const Scene& scene, const Plane& p, double back, Vec3* origin, btQuaternion* turn);
  btCollisionShape* triangleShape(const Triangle& t, double back);
  void addBody(const Body& b, double restitution, double friction, double k);

  EngineProfile profile_;
  std::string name_;  // the profile name the harness gave it
  WallShape walls_;
  double dt_ = 0.0;                         ///< s
  std::int64_t steps_ = 0;                  ///< steps taken since load; the next one starts at steps_ · dt
  std::vector<double> k_;                   ///< F7 coefficient per body for applyCentralForce, N·s/m (Textbook)
  std::vector<BodyForce> forces_;           ///< F18
  std::unique_ptr<PairForces> pairForces_;  ///< F8, F9 (both profiles: Bullet has no such force of its own)
  std::vector<bool> planar_;                ///< per body: a box or polygon (angle tracked, z zeroed)
  std::vector<UnwrappedAngle> angles_;      ///< per body (spheres keep 0)
  // Members are destroyed bottom-up, but clear() does it explicitly: the world (with its pairs) goes first.
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;  ///< read by the triangle shapes
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> statics_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;  ///< scene order
};

double BulletEngine::margin() const { return textbook() ? kTextbookMargin : CONVEX_DISTANCE_MARGIN; }

bool BulletEngine::checkPlanar(const Scene& scene, std::string* why) const {
  std::string reason;
  if (scene.hasRigid2D() && scene.hasPairForces())
    reason = "springs (F8) and attractions (F9) act on particles and spheres";
  else if (scene.hasRigid2D()) reason = rigid2DProblem(scene, margin());
  else if (!scene.pointForces.empty()) reason = "point forces act on boxes and polygons only (F18)";
  if (why && !reason.empty()) *why = reason;
  return reason.empty();
}

bool BulletEngine::factor(const Scene& scene, ObjectMaterials* out, std::string* why) const {
  const MaterialIndex index(scene);
  ObjectMaterials m;
  if (!factorAsProduct(scene, index, &Material::restitution, "restitution", &m.e, why)) return false;
  if (textbook()) {  // Defaults keep Bullet's friction of 0.5 per object, so only Textbook maps the scene's μ
    bool clamped = scene.defaultMaterial.friction > kMaxCombinedFriction;
    for (const Material& entry : scene.materials) clamped = clamped || entry.friction > kMaxCombinedFriction;
    if (clamped) {
      if (why) *why = "Bullet clamps the combined friction to 10 (btManifoldResult.cpp:56-71) and the scene asks more";
      return false;
    }
    if (!factorAsProduct(scene, index, &Material::friction, "friction", &m.mu, why)) return false;
  }
  if (out) *out = std::move(m);
  return true;
}

void BulletEngine::clear() {
  // Removing objects one by one scans the whole pair cache for each (O(bodies x pairs): minutes at 1e5 bodies).
  // So the pairs go first, each in O(1) from the end, releasing their algorithms and manifolds; the world's
  // destructor then detaches every object from the broadphase. Shapes outlive the bodies that point at them,
  // meshes the shapes; the world goes before the solver, broadphase, dispatcher and configuration it uses.
  if (world_) {
    btOverlappingPairCache* cache = broadphase_->getOverlappingPairCache();
    btBroadphasePairArray& pairs = cache->getOverlappingPairArray();
    for (int n = pairs.size(); n > 0; --n) {
      btBroadphaseProxy* a = pairs[n - 1].m_pProxy0;
      btBroadphaseProxy* b = pairs[n - 1].m_pProxy1;
      cache->removeOverlappingPair(a, b, dispatcher_.get());
      if (pairs.size() != n - 1) break;  // not this cache's pair layout: the world's destructor does the rest
    }
  }
  world_.reset();
  bodies_.clear();
  statics_.clear();
  shapes_.clear();
  meshes_.clear();
  solver_.reset();
  broadphase_.reset();
  dispatcher_.reset();
  config_.reset();
  k_.clear();
  forces_.clear();
  pairForces_.reset();
  planar_.clear();
  angles_.clear();
  steps_ = 0;
}

void BulletEngine::load(const Scene& scene) {
  std::string why;
  ObjectMaterials m;
  if (!checkSceneShapes(scene, &why, true) || !checkPlanar(scene, &why) || !factor(scene, &m, &why))
    throw std::invalid_argument(name() + ": " + why);
  clear();
  dt_ = scene.timeStep;
  createWorld(scene.gravity, scene.hasRigid2D());
  addStatics(scene, m);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    addBody(scene.bodies[i], m.e[i], textbook() ? m.mu[i] : 0.0, scene.dampingOf(i));
  for (const PointForce& f : scene.pointForces)
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      if (scene.bodies[i].name == f.body) forces_.push_back({i, f});
  if (scene.hasPairForces()) pairForces_ = std::make_unique<PairForces>(scene);
}

void BulletEngine::createWorld(const Vec3& gravity, bool planar) {
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  if (textbook() && planar) {
    // Convex–plane and hull pairs add one contact per step by default, so a box landing flat would take its
    // whole impulse at one corner; perturbed queries collect a face's corners in the same step (the header's
    // multipoint option, btDefaultCollisionConfiguration.h:104-108). Box pairs already get a full manifold.
    config_->setPlaneConvexMultipointIterations(3, 3);
    config_->setConvexConvexMultipointIterations(3, 3);
  }
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ =
      std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(), config_.get());
  world_->setGravity(toBt(gravity));  // F6; addRigidBody copies it into each dynamic body added later
  if (!textbook()) return;
  btContactSolverInfo& info = world_->getSolverInfo();
  // docs/findings.md: every penetration goes through split impulse, so no Baumgarte velocity is added (F11 exact).
  info.m_splitImpulse = 1;
  info.m_splitImpulsePenetrationThreshold = 0.0;
  info.m_restitutionVelocityThreshold = 0.0;  // ε at any approach speed, as in F11 (docs/findings.md)
}

void BulletEngine::addStatics(const Scene& scene, const ObjectMaterials& m) {
  // A particle is a kParticleRadius sphere: its copy of each static object is moved back by that radius, which
  // puts the contact at the particle's centre. The copies exist only when the scene has particles.
  const ObjectIds ids(scene);
  const bool particles = hasParticle(scene);
  auto mu = [&](std::size_t id) { return textbook() ? m.mu[id] : 0.0; };
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy) {
      Vec3 origin = Vec3::Zero();
      btQuaternion turn = btQuaternion::getIdentity();
      btCollisionShape* shape = planeShape(scene, scene.planes[j], copy * kParticleRadius, &origin, &turn);
      addStatic(shape, origin, m.e[ids.plane(j)], mu(ids.plane(j)), copy == 1, turn);
    }
  }
  for (std::size_t j = 0; j < scene.staticSpheres.size(); ++j) {
    const StaticSphere& q = scene.staticSpheres[j];
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy) {
      shapes_.push_back(std::make_unique<btSphereShape>(q.radius - copy * kParticleRadius));
      addStatic(shapes_.back().get(), q.center, m.e[ids.sphere(j)], mu(ids.sphere(j)), copy == 1);
    }
  }
  for (std::size_t j = 0; j < scene.triangles.size(); ++j)
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy)
      addStatic(triangleShape(scene.triangles[j], copy * kParticleRadius), Vec3::Zero(), m.e[ids.triangle(j)],
                mu(ids.triangle(j)), copy == 1);
}

btCollisionShape* BulletEngine::planeShape(const Scene& scene, const Plane& p, double back, Vec3* origin,
                                           btQuaternion* turn) {
  const Vec3 n = p.normal.normalized();
  if (walls_ == WallShape::Planes) {
    shapes_.push_back(std::make_unique<btStaticPlaneShape>(toBt(n), n.dot(p.point) - back));
    return shapes_.back().get();
  }
  // A box's margin lies inside its extents (btBoxShape), so its inner face is exactly the plane.
  const WallBox box = wallBox(scene, p);
  shapes_.push_back(std::make_unique<btBoxShape>(btVector3(box.halfWidth, box.halfThickness, box.halfWidth)));
  *origin = box.center - back * n;
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), n);  // local y along the normal
  *turn = btQuaternion(q.x(), q.y(), q.z(), q.w());
  return shapes_.back().get();
}

btCollisionShape* BulletEngine::triangleShape(const Triangle& t, double back) {
  const Vec3 shift = -back * t.normal();  // moved back along the normal of the free side
  meshes_.push_back(std::make_unique<btTriangleMesh>());
  meshes_.back()->addTriangle(toBt(t.a + shift), toBt(t.b + shift), toBt(t.c + shift));  // winding kept
  shapes_.push_back(std::make_unique<btBvhTriangleMeshShape>(meshes_.back().get(), true));
  return shapes_.back().get();
}

void BulletEngine::addStatic(btCollisionShape* shape, const Vec3& origin, double e, double mu, bool forParticles,
                             const btQuaternion& turn) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(toBt(origin));
  info.m_startWorldTransform.setRotation(turn);
  info.m_restitution = e;                // product rule: the pair's ε is this times the body's value
  if (textbook()) info.m_friction = mu;  // the same for μ
  statics_.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody& object = *statics_.back();
  if (textbook()) object.setContactProcessingThreshold(0.0);
  world_->addRigidBody(&object, forParticles ? kStaticForParticlesBit : kStaticForSpheresBit,
                       forParticles ? kParticleBit : kSphereBit);
}

void BulletEngine::addBody(const Body& b, double restitution, double friction, double k) {
  const bool planar = isRigid2D(b);
  btVector3 inertia(0.0, 0.0, 0.0);
  if (planar) {
    // F19: the planar I_G about z, computed here; btConvexHullShape::calculateLocalInertia would use its AABB.
    shapes_.push_back(makePrism(b, margin()));
    inertia = prismInertia(b);
  } else {
    shapes_.push_back(std::make_unique<btSphereShape>(collisionRadius(b)));
    shapes_.back()->calculateLocalInertia(b.mass, inertia);
  }
  btRigidBody::btRigidBodyConstructionInfo info(b.mass, nullptr, shapes_.back().get(), inertia);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(toBt(b.position));
  if (planar) info.m_startWorldTransform.setRotation(btQuaternion(btVector3(0.0, 0.0, 1.0), b.angle));
  info.m_restitution = restitution;
  if (textbook()) info.m_friction = friction;
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody& body = *bodies_.back();
  body.setLinearVelocity(toBt(b.velocity));
  body.setAngularVelocity(btVector3(0.0, 0.0, b.angularVelocity));
  if (planar) {
    // F17 in the plane: G moves in xy and the body turns about z only.
    body.setLinearFactor(btVector3(1.0, 1.0, 0.0));
    body.setAngularFactor(btVector3(0.0, 0.0, 1.0));
    // F20 about a principal axis has no gyroscopic term; Bullet's implicit one only adds round-off to ω.
    if (textbook()) body.setFlags(body.getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  }
  planar_.push_back(planar);
  angles_.emplace_back(planar ? b.angle : 0.0, body.getWorldTransform());
  world_->addRigidBody(&body, isParticle(b) ? kParticleBit : kSphereBit, isParticle(b) ? kParticleMask : kSphereMask);
  if (textbook()) {
    body.setContactProcessingThreshold(0.0);  // docs/findings.md: no speculative contacts
    body.setActivationState(DISABLE_DEACTIVATION);
    k_.push_back(k);
  } else {
    // F7 through Bullet's own damping v *= (1-d)^h (docs/findings.md): d = 1 - exp(-k/m) gives exp(-k h / m).
    body.setDamping(1.0 - std::exp(-k / b.mass), 0.0);
    k_.push_back(0.0);
  }
}

void BulletEngine::step() {
  if (!world_) throw std::logic_error(name() + ": step() before load()");
  // F7 (Textbook): F = -k v from the velocity at the start of the step; Bullet clears forces after each call.
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (k_[i] != 0.0) bodies_[i]->applyCentralForce(-k_[i] * bodies_[i]->getLinearVelocity());
  if (pairForces_) {  // F8, F9 from the positions at the start of the step, like F7
    std::vector<Vec3> x;
    for (const auto& b : bodies_) x.push_back(fromBt(b->getWorldTransform().getOrigin()));
    const std::vector<Vec3> f = pairForces_->at(x);
    for (std::size_t i = 0; i < bodies_.size(); ++i) bodies_[i]->applyCentralForce(toBt(f[i]));
  }
  const double t = static_cast<double>(steps_) * dt_;  // time at the start of this step
  for (const BodyForce& f : forces_)
    if (f.force.until > t) applyPointForce(*bodies_[f.body], f.force);  // F18
  // Exactly one internal step of dt: no accumulator, no interpolation (docs/findings.md); it clears the forces.
  if (world_->stepSimulation(dt_, 1, dt_) != 1)
    throw std::runtime_error(name() + ": stepSimulation(dt,1,dt) did not take exactly one substep");
  ++steps_;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (planar_[i]) angles_[i].update(bodies_[i]->getWorldTransform());
}

std::vector<BodyState> BulletEngine::state() const {
  std::vector<BodyState> out;
  out.reserve(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const btRigidBody& b = *bodies_[i];
    BodyState s;
    s.position = fromBt(b.getWorldTransform().getOrigin());  // never the (interpolated) motion state
    s.velocity = fromBt(b.getLinearVelocity());
    s.angularVelocity = b.getAngularVelocity().z();
    if (planar_[i]) {  // the plane z = 0, which the linear factor keeps anyway
      s.position.z() = 0.0;
      s.velocity.z() = 0.0;
      s.angle = angles_[i].angle();
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::unique_ptr<pba::Engine> makeBulletEngine(EngineProfile profile, std::string name, WallShape walls) {
  return std::make_unique<BulletEngine>(profile, std::move(name), walls);
}

std::unique_ptr<pba::Engine> makeBulletEngine(EngineProfile profile, std::string name) {
  return makeBulletEngine(profile, std::move(name), WallShape::Planes);
}

}  // namespace pba::adapters
