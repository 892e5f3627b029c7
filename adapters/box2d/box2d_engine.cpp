// SPDX-License-Identifier: MIT
// Box2D adapter: circles, boxes and convex polygons (F17–F20) among planes (edges) and static circles, with
// gravity (F6), damping (F7), point forces (F18) and ε, μ per pair (F11).
#include "adapters/box2d/box2d_engine.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/box2d/box2d_scene.h"
#include "adapters/box2d/convert.h"

namespace pba::adapters {
namespace {

// The iterations of Box2D's testbed and manual: b2World::Step(dt, 8, 3) (docs/findings.md, §4).
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
/// Relative: the mass Box2D derives (float density × its float area) against the scene's (a few float ulps).
constexpr double kMassRel = 1e-6;
/// Relative: Box2D's float centroid against the scene's centre of mass, per m of position and size.
constexpr double kCentreRel = 1e-6;
constexpr double kPi = 3.14159265358979323846;

constexpr const char* kTextbookSettings =
    "world.Step(dt,8,3) once per step() (8 velocity, 3 position iterations; no accumulator); float (Box2D has no "
    "double build; the angle is a float, never wrapped); body origin at the scene's centre of mass, state from "
    "GetWorldCenter, GetLinearVelocity, GetAngle, GetAngularVelocity; box = SetAsBox(l/2,h/2), polygon = "
    "b2PolygonShape::Set (at most 8 vertices, its hull must keep them all), sphere = b2CircleShape(r); skin "
    "b2_polygonRadius = 0.01 m on polygons and edges, none on circles (a box rests 0.02 m, a circle 0.01 m above "
    "an edge); mass through density = m/area (GetMass checked to 1e-6 relative); plane = static two-sided "
    "b2EdgeShape through its point along the plane, +-1000 m; static sphere = static b2CircleShape; friction 0 "
    "and restitutionThreshold 0 on every fixture, and a PreSolve listener that sets each contact's restitution "
    "and friction to its pair's scene values and its restitutionThreshold to 0 (instead of Box2D's max, "
    "sqrt(f1 f2), min mixing); sleeping off (SetAllowSleeping(false)); CCD on (default: TOI for dynamic vs "
    "static, no bullets); linear slop 0.005 m, Baumgarte 0.2, TOI Baumgarte 0.75, at most 2 m and pi/2 per step "
    "(compiled-in defaults; scenes that start over the clamps are refused); F7 as ApplyForceToCenter(-k v) before each "
    "Step; "
    "point force as ApplyForce(F, GetWorldPoint(p), wake) before each Step that starts before its 'until' (F "
    "turned by the body's rotation if given in body axes); Step clears the forces";
/// settings() suffix of a Box2D engine built with WallShape::Boxes (bench only).
constexpr const char* kBoxWallsSettings =
    "; walls as users build them: each plane a static b2PolygonShape::SetAsBox 1 m thick behind the line (skin "
    "0.01 m as on edges), reaching 1 m past the bodies' bounding box";
constexpr const char* kDefaultsSettings =
    "world.Step(dt,8,3) once per step(); float; shapes, skin (0.01 m on polygons and edges), edges (+-1000 m), "
    "density and state as 'box2d'; friction 0.2 on every fixture (default, mixed sqrt(f1 f2); scene mu ignored); "
    "restitution on each dynamic body's fixture only = the scene's e of its pair with the first static object "
    "(planes, then static spheres; the default material if none), 0 on statics, mixed by max; "
    "restitutionThreshold 1 m/s on every fixture (default; the pair takes the min); no contact listener; sleeping "
    "on (default: 0.5 s below 0.01 m/s and 2 deg/s); CCD on (default); F7 as Box2D's linearDamping = k/m "
    "(v *= 1/(1 + h k/m) per step); point forces as in 'box2d'";

/// The scene's pair materials, found from the object id each fixture carries in its user data. As the
/// textbook's contact listener it gives every touching pair the scene's ε and μ at any approach speed, which
/// replaces Box2D's mixing (ε max, μ sqrt(μ1 μ2), threshold min: b2_contact.h:42-58).
class PairMaterials final : public b2ContactListener {
 public:
  explicit PairMaterials(const Scene& s) : index_(s) {
    const ObjectIds ids(s);
    for (std::size_t id = 0; id < ids.size(); ++id) nameIds_.push_back(index_.nameId(ObjectIds::name(s, id)));
  }
  /// Material of the pair of objects `a`, `b` (ObjectIds order).
  const Material& pair(std::size_t a, std::size_t b) const { return index_.pair(nameIds_[a], nameIds_[b]); }
  void PreSolve(b2Contact* contact, const b2Manifold* /*oldManifold*/) override {
    const Material& m =
        pair(contact->GetFixtureA()->GetUserData().pointer, contact->GetFixtureB()->GetUserData().pointer);
    contact->SetRestitution(static_cast<float>(m.restitution));  // F11: ε of this pair
    contact->SetFriction(static_cast<float>(m.friction));
    contact->SetRestitutionThreshold(0.0f);  // ε at any approach speed, as in F11 (docs/findings.md)
  }

 private:
  MaterialIndex index_;
  std::vector<int> nameIds_;  ///< per object id
};

/// A point force of the scene, with its body's index.
struct BodyForce {
  std::size_t body;
  PointForce force;
};

class Box2dEngine final : public Engine {
 public:
  Box2dEngine(EngineProfile profile, std::string name, WallShape walls)
      : profile_(profile), name_(std::move(name)), walls_(walls) {}

  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override { return checkBox2dScene(scene, whyNot); }
  void load(const Scene& scene) override;
  void step() override;
  std::vector<BodyState> state() const override;
  std::string settings() const override {
    return std::string(textbook() ? kTextbookSettings : kDefaultsSettings) +
           (walls_ == WallShape::Boxes ? kBoxWallsSettings : "");
  }

 private:
  bool textbook() const { return profile_ == EngineProfile::Textbook; }
  void clear();
  void addStatics(const Scene& scene);
  void addStatic(const Vec3& origin, const b2Shape& shape, std::size_t id, double angle = 0.0);
  void addBody(const Scene& scene, std::size_t i);
  /// Fills the circle (sphere) or the polygon (box, polygon) of `b`; returns its area in m^2.
  double buildShape(const Body& b, b2CircleShape* circle, b2PolygonShape* polygon) const;
  /// Throws std::logic_error unless Box2D's body has the scene's mass and centre of mass.
  void checkBuilt(const Body& b, const b2Body& body) const;
  b2FixtureDef fixtureDef(const b2Shape& shape, std::size_t id) const;
  double defaultsRestitution(const Scene& scene, std::size_t i) const;

  EngineProfile profile_;
  std::string name_;  // the profile name the harness gave it
  WallShape walls_;
  double dt_ = 0.0;         ///< s
  std::int64_t steps_ = 0;  ///< steps taken since load; the next one starts at steps_ · dt
  std::vector<double> k_;   ///< F7 coefficient per body for ApplyForceToCenter, N·s/m (Textbook)
  std::vector<BodyForce> forces_;
  // Declared before the world, so destroyed after it: the world keeps a pointer to the listener.
  std::unique_ptr<PairMaterials> materials_;
  std::unique_ptr<b2World> world_;  ///< owns every body and fixture
  std::vector<b2Body*> bodies_;     ///< scene order
};

void Box2dEngine::clear() {
  world_.reset();
  materials_.reset();
  bodies_.clear();
  k_.clear();
  forces_.clear();
  steps_ = 0;
}

void Box2dEngine::load(const Scene& scene) {
  std::string why;
  if (!supports(scene, &why)) throw std::invalid_argument(name() + ": " + why);
  clear();
  dt_ = scene.timeStep;
  materials_ = std::make_unique<PairMaterials>(scene);
  world_ = std::make_unique<b2World>(toB2(scene.gravity));  // F6
  world_->SetAllowSleeping(!textbook());
  world_->SetContinuousPhysics(true);  // Box2D's default (b2_world.cpp:55), stated so a reader need not check
  if (textbook()) world_->SetContactListener(materials_.get());
  addStatics(scene);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) addBody(scene, i);
  for (const PointForce& f : scene.pointForces)
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      if (scene.bodies[i].name == f.body) forces_.push_back({i, f});
}

b2FixtureDef Box2dEngine::fixtureDef(const b2Shape& shape, std::size_t id) const {
  b2FixtureDef def;  // Defaults: friction 0.2, restitution 0, threshold 1 m/s (b2_fixture.h:67-69)
  def.shape = &shape;
  def.userData.pointer = id;  // the object id, for the pair's material
  if (textbook()) {
    def.friction = 0.0f;              // the listener sets each pair's μ; 0 here keeps sqrt-mixing out of it
    def.restitutionThreshold = 0.0f;  // the pair takes the min, so every fixture gets 0
  }
  return def;
}

void Box2dEngine::addStatics(const Scene& scene) {
  const ObjectIds ids(scene);
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    // F10 in 2D: the plane is the line through its point along t ⊥ n; two-sided, so either side may be free.
    const Plane& p = scene.planes[j];
    if (walls_ == WallShape::Boxes) {
      const WallBox box = wallBox(scene, p);
      b2PolygonShape wall;  // local y along the normal: turned by atan2(-n_x, n_y)
      wall.SetAsBox(static_cast<float>(box.halfWidth), static_cast<float>(box.halfThickness));
      addStatic(box.center, wall, ids.plane(j), std::atan2(-box.normal.x(), box.normal.y()));
      continue;
    }
    const Vec2 n = p.normal.head<2>().normalized();
    const Vec2 t(-n.y(), n.x());
    b2EdgeShape edge;
    edge.SetTwoSided(toB2(Vec2(-kEdgeHalfLength * t)), toB2(Vec2(kEdgeHalfLength * t)));
    addStatic(p.point, edge, ids.plane(j));
  }
  for (std::size_t j = 0; j < scene.staticSpheres.size(); ++j) {
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(scene.staticSpheres[j].radius);
    addStatic(scene.staticSpheres[j].center, circle, ids.sphere(j));
  }
}

void Box2dEngine::addStatic(const Vec3& origin, const b2Shape& shape, std::size_t id, double angle) {
  b2BodyDef def;  // static by default
  def.position = toB2(origin);
  def.angle = static_cast<float>(angle);
  const b2FixtureDef fixture = fixtureDef(shape, id);
  world_->CreateBody(&def)->CreateFixture(&fixture);
}

double Box2dEngine::defaultsRestitution(const Scene& scene, std::size_t i) const {
  // One ε per dynamic fixture, statics 0: Box2D's max rule then gives it to the pair with the first static.
  const ObjectIds ids(scene);
  if (!scene.planes.empty()) return materials_->pair(i, ids.plane(0)).restitution;
  if (!scene.staticSpheres.empty()) return materials_->pair(i, ids.sphere(0)).restitution;
  return scene.defaultMaterial.restitution;
}

void Box2dEngine::addBody(const Scene& scene, std::size_t i) {
  const Body& b = scene.bodies[i];
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = toB2(b.position);  // origin at G: the outline's centroid is the body frame's origin
  def.angle = static_cast<float>(b.angle);
  def.linearVelocity = toB2(b.velocity);
  def.angularVelocity = static_cast<float>(b.angularVelocity);
  const double k = scene.dampingOf(i);
  // Defaults: F7 as Box2D's own damping, v *= 1/(1 + h c) with c = k/m (b2_island.cpp:221; docs/findings.md).
  if (!textbook()) def.linearDamping = static_cast<float>(k / b.mass);
  k_.push_back(textbook() ? k : 0.0);
  b2Body* body = world_->CreateBody(&def);

  b2CircleShape circle;
  b2PolygonShape polygon;
  const double area = buildShape(b, &circle, &polygon);
  const b2Shape* shape = b.shape == Shape::Sphere ? static_cast<const b2Shape*>(&circle) : &polygon;
  b2FixtureDef fixture = fixtureDef(*shape, i);
  fixture.density = static_cast<float>(b.mass / area);  // Box2D derives m and I from density (I: uniform body)
  if (!textbook()) fixture.restitution = static_cast<float>(defaultsRestitution(scene, i));
  body->CreateFixture(&fixture);
  bodies_.push_back(body);
  checkBuilt(b, *body);
}

double Box2dEngine::buildShape(const Body& b, b2CircleShape* circle, b2PolygonShape* polygon) const {
  if (b.shape == Shape::Sphere) {
    circle->m_radius = static_cast<float>(b.radius);
    return kPi * b.radius * b.radius;
  }
  if (b.shape == Shape::Box) {
    polygon->SetAsBox(static_cast<float>(0.5 * b.size.x()), static_cast<float>(0.5 * b.size.y()));
    return b.size.x() * b.size.y();
  }
  b2Vec2 points[b2_maxPolygonVertices];
  for (std::size_t v = 0; v < b.vertices.size(); ++v) points[v] = toB2(b.vertices[v]);
  polygon->Set(points, static_cast<int32>(b.vertices.size()));  // may start at another vertex; its own centroid
  if (polygon->m_count != static_cast<int32>(b.vertices.size()))
    throw std::logic_error(name() + ": Box2D's hull of '" + b.name + "' dropped vertices");
  return outlineArea(b.vertices);
}

void Box2dEngine::checkBuilt(const Body& b, const b2Body& body) const {
  // The body Box2D built must be the scene's: its mass, and its centre of mass at the scene's position.
  if (!(std::abs(body.GetMass() - b.mass) <= kMassRel * b.mass))
    throw std::logic_error(name() + ": '" + b.name + "' got mass " + std::to_string(body.GetMass()));
  double extent = b.radius;
  for (const Vec2& v : outline(b)) extent = std::max(extent, v.norm());
  if (!((fromB2(body.GetWorldCenter()) - b.position).norm() <= kCentreRel * (1.0 + b.position.norm() + extent)))
    throw std::logic_error(name() + ": '" + b.name + "' has Box2D's centre of mass away from its position");
}

void Box2dEngine::step() {
  if (!world_) throw std::logic_error(name() + ": step() before load()");
  const double t = static_cast<double>(steps_) * dt_;  // time at the start of this step
  // F7 (Textbook): F = -k v from the velocity at the start of the step.
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (k_[i] == 0.0) continue;
    const b2Vec2 v = bodies_[i]->GetLinearVelocity();
    bodies_[i]->ApplyForceToCenter(toB2(Vec2(-k_[i] * v.x, -k_[i] * v.y)), true);
  }
  // F18: a force at a material point also gives the moment (p - G) × F; body axes turn with the body.
  for (const BodyForce& f : forces_) {
    if (!(f.force.until > t)) continue;
    b2Body* body = bodies_[f.body];
    b2Vec2 force = toB2(f.force.force);
    if (f.force.frame == ForceFrame::Body) force = body->GetWorldVector(force);
    body->ApplyForce(force, body->GetWorldPoint(toB2(f.force.point)), true);
  }
  // Exactly one step of dt: Box2D has no accumulator; Step clears the forces (b2_world.cpp:963-966).
  world_->Step(static_cast<float>(dt_), kVelocityIterations, kPositionIterations);
  ++steps_;
}

std::vector<BodyState> Box2dEngine::state() const {
  std::vector<BodyState> out;
  out.reserve(bodies_.size());
  for (const b2Body* b : bodies_) {
    BodyState s;
    s.position = fromB2(b->GetWorldCenter());  // the centre Box2D integrates (the origin only equals it to float)
    s.velocity = fromB2(b->GetLinearVelocity());
    s.angle = b->GetAngle();
    s.angularVelocity = b->GetAngularVelocity();
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::unique_ptr<pba::Engine> makeBox2dEngine(EngineProfile profile, std::string name, WallShape walls) {
  return std::make_unique<Box2dEngine>(profile, std::move(name), walls);
}

std::unique_ptr<pba::Engine> makeBox2dEngine(EngineProfile profile, std::string name) {
  return makeBox2dEngine(profile, std::move(name), WallShape::Planes);
}

}  // namespace pba::adapters
