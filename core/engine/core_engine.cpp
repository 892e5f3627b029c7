// SPDX-License-Identifier: MIT
// F5: the simulation loop of the course, for particles and spheres against static colliders and each other.
#include "core/engine/core_engine.h"

#include <cstring>
#include <map>
#include <stdexcept>

#include "core/collision/point_plane.h"
#include "core/collision/sphere_sphere.h"
#include "core/response/point_plane.h"
#include "core/response/sphere_sphere.h"

namespace pba {

CoreEngine::CoreEngine(std::string name, CoreVariant variant) : name_(std::move(name)), variant_(variant) {}

bool CoreEngine::supports(const Scene& scene, std::string* whyNot) const {
  if (!scene.hasRigid2D()) {  // particles and spheres
    const bool ok = variant_.mistake == Mistake::None || mistakeAppliesToPoints(variant_.mistake);
    if (!ok && whyNot) *whyNot = "this mistake model is about the rotation of boxes and polygons";
    return ok;
  }
  std::string why = RigidWorld::unsupported(scene);
  const Integrator integrator = variant_.integrator;
  const bool euler = integrator == Integrator::ExplicitEuler || integrator == Integrator::SymplecticEuler;
  if (why.empty() && !euler)
    why =
        "boxes and polygons integrate F20/F21 with explicit or semi-implicit Euler only; midpoint and RK4 are "
        "for particles and spheres";
  if (why.empty() && variant_.mistake != Mistake::None && !mistakeAppliesToRigid(variant_.mistake))
    why =
        "this mistake model (F11's tangential part, F12/F15's factor, a sphere's radius) is about particles and "
        "spheres";
  if (why.empty() && scene.hasPairForces()) why = "springs (F8) and attractions (F9) act on particles and spheres";
  if (whyNot && !why.empty()) *whyNot = why;
  return why.empty();
}

void CoreEngine::load(const Scene& scene) {
  scene_ = scene;
  // F6: a deliberate classic mistake kept for `crosscheck verify`: the weight taken as -m g (it pulls up).
  if (variant_.mistake == Mistake::GravitySign) scene_.gravity = -scene.gravity;
  settings_ = scene.core;
  PBA_ASSERT(settings_.collisionPasses >= 1);
  rigid_.reset();
  if (scene.hasRigid2D()) {
    rigid_ = std::make_unique<RigidWorld>();
    rigid_->load(scene_, settings_, variant_);
    return;
  }
  const std::size_t n = scene.bodies.size();
  bodies_.clear();
  radius_.clear();
  bodies_.reserve(n);  // exactly n: no growth, no copy left behind
  radius_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    PBA_ASSERT(b.mass > 0.0);
    bodies_.push_back({b.position, b.velocity, 1.0 / b.mass});
    radius_.push_back(b.radius);
  }
  loadStaticRestitution(scene);
  explicitPairs_.clear();
  for (const Material& m : scene.materials) {  // only body–body entries; the rest is the default
    std::int64_t a = -1, b = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (scene.bodies[i].name == m.first) a = static_cast<std::int64_t>(i);
      if (scene.bodies[i].name == m.second) b = static_cast<std::int64_t>(i);
    }
    if (a >= 0 && b >= 0)
      explicitPairs_[static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint64_t>(std::max(a, b))] =
          m.restitution;
  }
  triangleNormals_.clear();
  for (const Triangle& t : scene.triangles) triangleNormals_.push_back(t.normal());
  forceField_.load(scene_, variant_.formulas);
  broadPhase_ = makeBroadPhase(settings_.broadPhase);
  std::vector<Vec3>().swap(previousPositions_);  // only the triangle test reads them
  if (!scene.triangles.empty()) previousPositions_.resize(n);
}

// Each body's ε against every static collider, as an index into rows of distinct values: most scenes give all bodies
// one row, so this holds 4 bytes per body rather than 8 per body and collider.
void CoreEngine::loadStaticRestitution(const Scene& scene) {
  const std::size_t statics = scene.planes.size() + scene.staticSpheres.size() + scene.triangles.size();
  staticRestitution_.clear();
  staticRow_.assign(scene.bodies.size(), 0);
  std::map<std::vector<std::uint64_t>, std::uint32_t> rowOf;  // a row by its values' bits (exact, NaN-safe order)
  std::vector<double> row(statics);
  std::vector<std::uint64_t> bits(statics);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const std::string& body = scene.bodies[i].name;
    std::size_t k = 0;
    for (const Plane& p : scene.planes) row[k++] = scene.material(body, p.name).restitution;
    for (const StaticSphere& s : scene.staticSpheres) row[k++] = scene.material(body, s.name).restitution;
    for (const Triangle& t : scene.triangles) row[k++] = scene.material(body, t.name).restitution;
    for (k = 0; k < statics; ++k) std::memcpy(&bits[k], &row[k], sizeof(double));
    const auto [it, added] = rowOf.try_emplace(bits, static_cast<std::uint32_t>(rowOf.size()));
    if (added) staticRestitution_.insert(staticRestitution_.end(), row.begin(), row.end());
    staticRow_[i] = it->second;
  }
}

// F5, one line per phase. The course's loop reads: t += dt; resolve collisions; compute F/m; integrate; display.
// The same cycle here starts at the forces, so that the state sampled after a step (the display) is the one
// the collisions corrected; the course's first resolution, before any motion, has nothing to do (the loader
// refuses bodies that start overlapping or behind a plane). No force here depends on t, so this world keeps no clock
// for t += dt.
void CoreEngine::step() {
  if (rigid_) return rigid_->step();
  rememberPositions();  // x(t), for the plane-crossing test of triangles (F10)
  computeForces();      // F6–F9 at t (midpoint and RK4 evaluate them at each of their stages instead)
  integrate();          // F4, semi-implicit Euler, midpoint or RK4: the state at t + dt
  resolveCollisions();  // F16 passes of: detect (F29, F13, F10), respond (F14, F11), correct positions (F15, F12)
}

void CoreEngine::rememberPositions() {
  if (previousPositions_.empty()) return;  // no triangles
  for (std::size_t i = 0; i < bodies_.size(); ++i) previousPositions_[i] = bodies_[i].position;
}

bool CoreEngine::usesStageForces() const {
  return variant_.integrator == Integrator::Midpoint || variant_.integrator == Integrator::RungeKutta4;
}

void CoreEngine::computeForces() {
  if (!usesStageForces()) forceField_.evaluate(bodies_, forces_);  // for every body, at the start of the step
}

void CoreEngine::integrate() {
  const double dt = scene_.timeStep;
  // Springs couple the bodies, so every scheme evaluates the forces on a whole state of the system.
  const ForceFunction forces = [this](const std::vector<PointMass>& y, std::vector<Vec3>& f) {
    forceField_.evaluate(y, f);
  };
  if (variant_.integrator == Integrator::Midpoint) return stepMidpoint(bodies_, forces, dt, scratch_);
  if (variant_.integrator == Integrator::RungeKutta4) return stepRungeKutta4(bodies_, forces, dt, scratch_);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    // F4: a deliberate classic mistake kept for `crosscheck verify`: v += F dt, the force not divided by m.
    const Vec3 force =
        variant_.mistake == Mistake::ForceNotDividedByMass ? Vec3(forces_[i] / bodies_[i].invMass) : forces_[i];
    if (variant_.integrator == Integrator::ExplicitEuler) {
      stepExplicitEuler(bodies_[i], force, dt);
    } else {
      stepSymplecticEuler(bodies_[i], force, dt);
    }
  }
}

void CoreEngine::resolveCollisions() {
  // F16: one pair at a time, repeated; a correction can open new overlaps that the next pass sees. So detection,
  // response and correction alternate per contact, not phase by phase over all contacts.
  for (int pass = 0; pass < settings_.collisionPasses; ++pass) {
    if (bodies_.size() > 1) resolveBodyPairs();
    resolveStaticContacts();
  }
}

double CoreEngine::pairRestitution(std::int32_t i, std::int32_t j) const {
  if (explicitPairs_.empty()) return scene_.defaultMaterial.restitution;
  const auto it = explicitPairs_.find(static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint64_t>(j));
  return it == explicitPairs_.end() ? scene_.defaultMaterial.restitution : it->second;
}

void CoreEngine::resolveBodyPairs() {
  const std::size_t n = bodies_.size();
  sx_.resize(n), sy_.resize(n), sz_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sx_[i] = bodies_[i].position.x(), sy_[i] = bodies_[i].position.y(), sz_[i] = bodies_[i].position.z();
  }
  broadPhase_->findPairs(sx_.data(), sy_.data(), sz_.data(), radius_.data(), n, 0.0, pairs_);  // F29
  for (const BodyPair& pr : pairs_) {
    const auto i = static_cast<std::size_t>(pr.first), j = static_cast<std::size_t>(pr.second);
    if (radius_[i] == 0.0 && radius_[j] == 0.0) continue;  // two points never meet
    PointMass& a = bodies_[i];
    PointMass& b = bodies_[j];
    const double D = sphereSeparation(a.position, radius_[i], b.position, radius_[j]);  // F13
    if (!(D < 0.0)) continue;
    SphereState s1{a.position, a.velocity, a.invMass}, s2{b.position, b.velocity, b.invMass};
    const double e = pairRestitution(pr.first, pr.second);
    // F14's printed form has no approach test: the mistake "impulse while separating" is that form.
    const FormulaVariant f14 =
        variant_.mistake == Mistake::ImpulseWhileSeparating ? FormulaVariant::Printed : variant_.formulas;
    applyPairImpulse(s1, s2, mistakenRestitution(e, Mistake::EInsteadOfOnePlusE), f14);  // F14
    if (variant_.mistake != Mistake::NoPositionCorrection)
      correctPairPositions(s1, s2, D, correctionRestitution(e), variant_.formulas);  // F15
    a.position = s1.position, a.velocity = s1.velocity;
    b.position = s2.position, b.velocity = s2.velocity;
  }
}

void CoreEngine::respondStatic(std::size_t i, const Vec3& normal, double s, double restitution) {
  PointMass& p = bodies_[i];
  // F11 only while approaching: a body already leaving keeps its velocity (the mistake reflects it anyway).
  if (p.velocity.dot(normal) < 0.0 || variant_.mistake == Mistake::ImpulseWhileSeparating) {
    p.velocity = variant_.mistake == Mistake::WholeVelocityRestitution
                     ? reflectWholeVelocity(p.velocity, restitution)
                     : reflectVelocity(p.velocity, normal, restitution);
  }
  if (variant_.mistake == Mistake::NoPositionCorrection) return;
  p.position = correctPosition(p.position, normal, s, correctionRestitution(restitution));  // F12
}

void CoreEngine::resolveStaticContacts() {
  const std::size_t statics = scene_.planes.size() + scene_.staticSpheres.size() + scene_.triangles.size();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const double* e = statics ? &staticRestitution_[std::size_t{staticRow_[i]} * statics] : nullptr;
    for (const Plane& pl : scene_.planes) {
      // F10: behind the plane at t+dt. A body pushed behind by a pair correction (F15) counts too.
      const double s = signedDistance(bodies_[i].position, pl.point, pl.normal, staticRadius(i));
      if (s < 0.0) respondStatic(i, pl.normal, s, *e);
      ++e;
    }
    for (const StaticSphere& sp : scene_.staticSpheres) {  // point/sphere: the centre against R + r
      Vec3 n;
      const double s = pointSphereDistance(bodies_[i].position, staticRadius(i), sp.center, sp.radius, &n);
      if (s < 0.0) respondStatic(i, n, s, *e);
      ++e;
    }
    for (std::size_t k = 0; k < scene_.triangles.size(); ++k) {  // point/triangle: plane test, then inside test
      const Triangle& t = scene_.triangles[k];
      const Vec3& n = triangleNormals_[k];
      const double before = signedDistance(previousPositions_[i], t.a, n, staticRadius(i));
      const double after = signedDistance(bodies_[i].position, t.a, n, staticRadius(i));
      if (crossedPlane(before, after) && projectsInsideTriangle(bodies_[i].position, t.a, t.b, t.c))
        respondStatic(i, n, after, *e);
      ++e;
    }
  }
}

double CoreEngine::staticRadius(std::size_t i) const {
  // F10: a deliberate classic mistake kept for `crosscheck verify`: the sphere's centre tested, not its surface.
  return variant_.mistake == Mistake::IgnoreRadius ? 0.0 : radius_[i];
}

double CoreEngine::mistakenRestitution(double e, Mistake factorMistake) const {
  // The ε that makes F12/F14/F15's factor 1 + ε what the mistake writes: ε (deliberate classic mistakes kept for
  // `crosscheck verify`).
  return variant_.mistake == factorMistake ? e - 1.0 : e;
}

double CoreEngine::correctionRestitution(double e) const {
  // F12, F15: (1 + ε) D as the course has it; the depth-only mistake moves by D (ε taken as 0), the other by ε D.
  if (variant_.mistake == Mistake::DepthOnlyCorrection) return 0.0;
  return mistakenRestitution(e, Mistake::EInsteadOfOnePlusE);
}

std::vector<BodyState> CoreEngine::state() const {
  if (rigid_) return rigid_->state();
  std::vector<BodyState> out(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    out[i].position = bodies_[i].position;
    out[i].velocity = bodies_[i].velocity;
  }
  return out;
}

namespace {
const char* mistakeText(Mistake m) {
  switch (m) {
    case Mistake::NoPositionCorrection: return "no position correction (F12, F15, F28, a box's push out skipped)";
    case Mistake::WholeVelocityRestitution: return "F11 on the whole velocity (-e v)";
    case Mistake::DepthOnlyCorrection: return "F12/F15 correct by the depth D, not (1 + e) D";
    case Mistake::EInsteadOfOnePlusE: return "e instead of 1 + e in F12, F14, F15, F23, F27";
    case Mistake::IgnoreRadius: return "F10 on a sphere's centre (its radius ignored)";
    case Mistake::ImpulseWhileSeparating: return "F11, F14, F23, F27 applied while separating too";
    case Mistake::ForceNotDividedByMass: return "v += F dt (F4/F20 without 1/m)";
    case Mistake::GravitySign: return "gravity reversed (F6)";
    case Mistake::AngularUpdateSign: return "omega -= (GP x jN)/I in F23/F27";
    case Mistake::MissingInverseInertia: return "no 1/I in F20, F23, F27";
    case Mistake::WrongInertia: return "I about a corner, not G (F19)";
    default: return "none";
  }
}

const char* integratorText(Integrator i) {
  switch (i) {
    case Integrator::ExplicitEuler: return "explicit Euler (F4: x += v_old dt)";
    case Integrator::SymplecticEuler: return "semi-implicit Euler (x += v_new dt)";
    case Integrator::Midpoint: return "explicit midpoint (RK2: slope at t + dt/2 from a half Euler step)";
    default: return "classic Runge-Kutta 4 (slopes at t, t + dt/2 twice, t + dt; weights 1 2 2 1)";
  }
}
}  // namespace

std::string CoreEngine::settings() const {
  static const char* kBroad[] = {"brute force", "sweep and prune on x", "uniform grid"};
  std::string s = integratorText(variant_.integrator);
  if (variant_.mistake != Mistake::None) s += std::string("; MISTAKE reproduced: ") + mistakeText(variant_.mistake);
  s += variant_.formulas == FormulaVariant::Corrected
           ? "; corrected formulas (F8 along the unit direction, F9 1/r^2, F14 only while approaching, F15 along the "
             "unit normal, F23/F27 omega += (GP x jN)/I, F28 the lighter body moves more)"
           : "; formulas as printed (F8 -k (x2 - x1 - l) with l taken from every component, F9 -G m1 m2 (x2 - x1) / "
             "|x2 - x1|, F14 always, F15 along N/(N.N), F23/F27 omega += PG x jN, F28 the heavier body moves more)";
  s += "; F6 weight, F7 -k v, F8 springs, F9 attraction, evaluated on the whole state at each stage; planes and "
       "static spheres: F10 (behind at t+dt), F11 (approaching only), F12; "
       "triangles: plane crossing then inside test; pairs: F13, F14, F15, " +
       std::to_string(settings_.collisionPasses) +
       " pass(es) per step (F16); broad phase: " + kBroad[static_cast<int>(settings_.broadPhase)] +
       " (F29); boxes and polygons: F18 moments, F20/F21, planes: F22 contact at the deepest vertex (the mean of "
       "the vertices behind when several are), F23 while approaching, then pushed out along the normal; pairs: "
       "bounding circles then boxes, F24 SAT, F26 contact, F27 while approaching, F28; double precision";
  return s;
}

}  // namespace pba
