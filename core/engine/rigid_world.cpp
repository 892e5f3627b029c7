// SPDX-License-Identifier: MIT
// F5 for 2D rigid bodies (F17–F28), with the broad phase of F29.
#include "core/engine/rigid_world.h"

#include <algorithm>
#include <cmath>

#include "core/collision/polygon_contact.h"
#include "core/response/rigid_impulse.h"

namespace pba {

namespace {
Vec2 xy(const Vec3& v) { return Vec2(v.x(), v.y()); }
std::uint64_t pairKey(std::size_t i, std::size_t j) {
  return static_cast<std::uint64_t>(std::min(i, j)) << 32 | static_cast<std::uint64_t>(std::max(i, j));
}
}  // namespace

std::string RigidWorld::unsupported(const Scene& scene) {
  if (scene.dimension != 2) return "boxes and polygons need a 2D scene";
  for (const Body& b : scene.bodies)
    if (!isRigid2D(b))
      return "core has no circle/polygon contact: '" + b.name + "' is a " +
             (b.shape == Shape::Sphere ? "sphere" : "particle") + " in a scene of boxes and polygons";
  if (!scene.staticSpheres.empty()) return "core has no static circles for polygons";
  if (!scene.triangles.empty()) return "triangles are 3D colliders; a 2D scene uses planes";
  return {};
}

double RigidWorld::inertiaAboutG(const Body& b) {
  PBA_ASSERT(isRigid2D(b));
  return b.shape == Shape::Box ? rigid2d::boxInertia(b.mass, b.size.x(), b.size.y())
                               : rigid2d::polygonInertia(outline(b), b.mass);
}

void RigidWorld::load(const Scene& scene, const SolverSettings& settings, const CoreVariant& variant) {
  PBA_ASSERT(unsupported(scene).empty());
  PBA_ASSERT(settings.collisionPasses >= 1);
  scene_ = scene;
  settings_ = settings;
  variant_ = variant;
  reading_ = variant.reading;
  steps_ = 0;
  const std::size_t n = scene.bodies.size();
  bodies_.assign(n, {});
  local_.assign(n, {});
  world_.assign(n, {});
  lo_.assign(n, Vec2::Zero());
  hi_.assign(n, Vec2::Zero());
  boundingRadius_.assign(n, 0.0);
  damping_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    PBA_ASSERT(b.mass > 0.0);
    local_[i] = outline(b);
    double inertia = inertiaAboutG(b);  // F19
    // F19: a deliberate classic mistake kept for `crosscheck verify`: I about a corner (vertex 0), not about G
    // (Huygens' m d² added; a box's m (l² + h²)/12 becomes m (l² + h²)/3).
    if (variant.mistake == Mistake::WrongInertia) inertia += b.mass * local_[i][0].squaredNorm();
    PBA_ASSERT(inertia > 0.0);
    bodies_[i] = {xy(b.position), xy(b.velocity), b.angle, b.angularVelocity, 1.0 / b.mass, 1.0 / inertia};
    for (const Vec2& v : local_[i]) boundingRadius_[i] = std::max(boundingRadius_[i], v.norm());
    damping_[i] = scene.dampingOf(i);
    refresh(i);
  }
  forces_.clear();
  for (const PointForce& f : scene.pointForces)
    for (std::size_t i = 0; i < n; ++i)
      if (scene.bodies[i].name == f.body)
        forces_.push_back({i, f.force, f.point, f.frame == ForceFrame::Body, f.until});
  planePoint_.clear(), planeNormal_.clear(), planeRestitution_.clear();
  for (const Plane& p : scene.planes) {
    planePoint_.push_back(xy(p.point));
    planeNormal_.push_back(xy(p.normal).normalized());
  }
  for (std::size_t i = 0; i < n; ++i)
    for (const Plane& p : scene.planes)
      planeRestitution_.push_back(scene.material(scene.bodies[i].name, p.name).restitution);
  explicitPairs_.clear();
  for (const Material& m : scene.materials) {
    std::size_t a = n, b = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (scene.bodies[i].name == m.first) a = i;
      if (scene.bodies[i].name == m.second) b = i;
    }
    if (a < n && b < n) explicitPairs_[pairKey(a, b)] = m.restitution;
  }
  broadPhase_ = makeBroadPhase(settings_.broadPhase);
}

void RigidWorld::refresh(std::size_t i) {
  rigid2d::worldVertices(bodies_[i], local_[i], world_[i]);
  Vec2 lo = world_[i][0], hi = world_[i][0];
  for (const Vec2& v : world_[i]) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  lo_[i] = lo, hi_[i] = hi;
}

double RigidWorld::pairRestitution(std::size_t i, std::size_t j) const {
  const auto it = explicitPairs_.find(pairKey(i, j));
  return it == explicitPairs_.end() ? scene_.defaultMaterial.restitution : it->second;
}

// F5, one line per phase, in the order of CoreEngine::step (the course's cycle started at the forces, so that
// the sampled state is the corrected one).
void RigidWorld::step() {
  computeForces();      // F6 weight, F7 damping, point forces and their moments (F18), at t
  integrate();          // F20, F21 with F4 or semi-implicit Euler: the state at t + dt
  ++steps_;             // t += dt (t is steps_ dt: a product, no summed round-off)
  resolveCollisions();  // F16 passes of: detect (F29, F24, F26, F22), respond (F27, F23), correct (F28, push out)
}

void RigidWorld::computeForces() {
  const std::size_t n = bodies_.size();
  force_.assign(n, Vec2::Zero());
  torque_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    // F6 weight and F7 damping act at G: no moment.
    force_[i] = xy(scene_.gravity) / bodies_[i].invMass - damping_[i] * bodies_[i].velocity;
  }
  const double t = static_cast<double>(steps_) * scene_.timeStep;  // start of this step
  for (const AppliedForce& f : forces_) {
    if (!(t < f.until)) continue;  // applied during the steps that start before `until`
    const rigid2d::RigidBody& b = bodies_[f.body];
    const Vec2 F = f.bodyFrame ? Vec2(rigid2d::rotation(b.angle) * f.force) : f.force;
    const Vec2 at = rigid2d::worldPoint(b, f.point);
    force_[f.body] += F;
    torque_[f.body] += rigid2d::moment(F, at, b.position);  // F18 about G
  }
}

void RigidWorld::integrate() {
  const double dt = scene_.timeStep;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    // F4, F20: deliberate classic mistakes kept for `crosscheck verify`: v += F dt (no 1/m), omega += M dt (no 1/I).
    const Vec2 force =
        variant_.mistake == Mistake::ForceNotDividedByMass ? Vec2(force_[i] / bodies_[i].invMass) : force_[i];
    const double torque =
        variant_.mistake == Mistake::MissingInverseInertia ? torque_[i] / bodies_[i].invInertia : torque_[i];
    if (variant_.integrator == Integrator::ExplicitEuler)
      rigid2d::stepExplicitEuler(bodies_[i], force, torque, dt);  // F20, F21, F4
    else rigid2d::stepSymplecticEuler(bodies_[i], force, torque, dt);
    refresh(i);
  }
}

void RigidWorld::resolveCollisions() {
  // One contact at a time, repeated (F16): a correction can open an overlap that the next pass sees.
  for (int pass = 0; pass < settings_.collisionPasses; ++pass) {
    if (bodies_.size() > 1) resolvePairs();
    resolvePlanes();
  }
}

void RigidWorld::resolvePairs() {
  const std::size_t n = bodies_.size();
  sx_.resize(n), sy_.resize(n), sz_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) sx_[i] = bodies_[i].position.x(), sy_[i] = bodies_[i].position.y();
  // F29: bounding circles through the broad phase, then bounding boxes, then the exact test (F24).
  broadPhase_->findPairs(sx_.data(), sy_.data(), sz_.data(), boundingRadius_.data(), n, 0.0, pairs_);
  for (const BodyPair& pr : pairs_) {
    const auto i = static_cast<std::size_t>(pr.first), j = static_cast<std::size_t>(pr.second);
    if ((lo_[i].array() > hi_[j].array()).any() || (lo_[j].array() > hi_[i].array()).any()) continue;
    const rigid2d::PolygonContact c = rigid2d::polygonContact(world_[i], world_[j]);  // F24, F26
    if (!c.overlap) continue;
    // The normal points from j to i: body 1 of F27/F28 is i.
    const double spin1 = bodies_[i].angularVelocity, spin2 = bodies_[j].angularVelocity;
    const double vn =
        (rigid2d::pointVelocity(bodies_[i], c.point) - rigid2d::pointVelocity(bodies_[j], c.point)).dot(c.normal);
    rigid2d::applyPairImpulse(bodies_[i], bodies_[j], c.point, impulseNormal(c.normal, vn),
                              impulseRestitution(pairRestitution(i, j)), variant_.formulas);  // F27
    mistakenSpin(bodies_[i], spin1);
    mistakenSpin(bodies_[j], spin2);
    if (variant_.mistake != Mistake::NoPositionCorrection)  // F28 skipped: a classic mistake kept for verify
      rigid2d::correctPairPositions(bodies_[i], bodies_[j], c.depth, c.normal, variant_.formulas);
    refresh(i);
    refresh(j);
  }
}

void RigidWorld::resolvePlanes() {
  const std::size_t planes = planePoint_.size();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    for (std::size_t k = 0; k < planes; ++k) {
      const rigid2d::PlaneContact c = rigid2d::polygonPlaneContact(world_[i], planePoint_[k], planeNormal_[k]);  // F22
      if (!c.hit) continue;
      const Vec2& n = planeNormal_[k];
      const double e = planeRestitution_[i * planes + k];
      const PlaneContactPoint at = reading_.contactPoint;  // F22's point: core's mean, or a single deepest vertex
      const Vec2& point = at == PlaneContactPoint::DeepestVertex            ? c.deepest
                          : at == PlaneContactPoint::DeepestVertexLastOnTie ? c.deepestLastOnTie
                                                                            : c.point;
      const double spin = bodies_[i].angularVelocity, vn = rigid2d::pointVelocity(bodies_[i], point).dot(n);
      rigid2d::applyPlaneImpulse(bodies_[i], point, impulseNormal(n, vn), impulseRestitution(e),
                                 variant_.formulas);  // F23
      mistakenSpin(bodies_[i], spin);
      const bool likeF12 = reading_.correction == PlanePositionCorrection::OnePlusRestitutionDepth;
      if (variant_.mistake != Mistake::NoPositionCorrection)  // the push out skipped: a classic mistake kept for verify
        rigid2d::correctPlanePosition(bodies_[i], (likeF12 ? 1.0 + e : 1.0) * c.depth, n);
      refresh(i);
    }
  }
}

Vec2 RigidWorld::impulseNormal(const Vec2& n, double vn) const {
  // F23, F27 act only while the contact approaches (vn < 0). The deliberate classic mistake kept for
  // `crosscheck verify` applies them to a separating contact too: the formulas are odd in n (j and the lever arm
  // GP x n change sign with it), so that contact taken along -n gets exactly the impulse the formula gives along n.
  return variant_.mistake == Mistake::ImpulseWhileSeparating && vn >= 0.0 ? Vec2(-n) : n;
}

void RigidWorld::mistakenSpin(rigid2d::RigidBody& b, double before) const {
  // F23, F27 add (GP x j n)/I to omega. Deliberate classic mistakes kept for `crosscheck verify`: the opposite
  // sign, or no 1/I (the change times I).
  const double change = b.angularVelocity - before;
  if (variant_.mistake == Mistake::AngularUpdateSign) b.angularVelocity = before - change;
  if (variant_.mistake == Mistake::MissingInverseInertia) b.angularVelocity = before + change / b.invInertia;
}

double RigidWorld::impulseRestitution(double e) const {
  // F23, F27: j ∝ (1 + ε); a deliberate classic mistake kept for `crosscheck verify` writes ε (ε - 1 makes 1 + ε = ε).
  return variant_.mistake == Mistake::EInsteadOfOnePlusE ? e - 1.0 : e;
}

std::vector<BodyState> RigidWorld::state() const {
  std::vector<BodyState> out(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const rigid2d::RigidBody& b = bodies_[i];
    out[i].position = Vec3(b.position.x(), b.position.y(), 0.0);
    out[i].velocity = Vec3(b.velocity.x(), b.velocity.y(), 0.0);
    out[i].angle = b.angle;
    out[i].angularVelocity = b.angularVelocity;
  }
  return out;
}

}  // namespace pba
