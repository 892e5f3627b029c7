// SPDX-License-Identifier: MIT
// ODE collision for the adapter: static planes, spheres and triangles, and contact joints with ε, μ per pair (F11).
#include "adapters/ode/ode_collision.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include <Eigen/Geometry>

namespace pba::adapters {
namespace {

/// Contacts kept per geom pair (sphere–plane, sphere–sphere and sphere–triangle give one).
constexpr int kMaxContacts = 4;
/// m: a plane goes to dCollide once a sphere's signed gap to it is below this; dCollide decides, this only skips
/// pairs that are clearly apart (margin for rounding, far below any penetration).
constexpr double kPlaneGapSkip = 1e-9;

// Collision filters. ODE tests a pair when either side's category meets the other's collide bits, so each
// collide mask leaves out every category it must not meet: spheres meet spheres, particles and the true
// statics; particles meet spheres and the moved-back statics; two particles (points) never touch.
constexpr unsigned long kSphereBit = 1ul << 0;
constexpr unsigned long kParticleBit = 1ul << 1;
constexpr unsigned long kStaticForSpheresBit = 1ul << 2;
constexpr unsigned long kStaticForParticlesBit = 1ul << 3;

/// Geom user data: the object id (ObjectIds) itself, so no table has to outlive the geoms.
void setTag(dGeomID g, std::size_t id) { dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::uintptr_t>(id))); }
std::size_t tagOf(dGeomID g) { return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g))); }

void setStaticFilter(dGeomID g, bool forParticles) {
  dGeomSetCategoryBits(g, forParticles ? kStaticForParticlesBit : kStaticForSpheresBit);
  dGeomSetCollideBits(g, forParticles ? kParticleBit : kSphereBit);
}

}  // namespace

// ODE's sweep and prune sorts along one axis and tests the overlaps along it, so that axis should be the one the
// bodies spread most along (a box settle in a tall column: y; a wide box: x or z).
SweepAxes sweepAxes(const Scene& s) {
  Eigen::AlignedBox3d box;
  for (const Body& b : s.bodies) box.extend(b.position);
  for (const StaticSphere& q : s.staticSpheres) box.extend(q.center);
  for (const Triangle& t : s.triangles) box.extend(t.a).extend(t.b).extend(t.c);
  const Vec3 spread = box.isEmpty() ? Vec3::Zero() : Vec3(box.sizes());
  std::array<int, 3> axes = {0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(), [&](int i, int j) { return spread[i] > spread[j]; });
  SweepAxes out;
  out.order = axes[0] | (axes[1] << 2) | (axes[2] << 4);  // the packing of dSAP_AXES_XYZ and its siblings
  for (int a : axes) out.name += "XYZ"[a];
  return out;
}

OdeCollision::OdeCollision(const Scene& scene, bool textbook, WallShape walls)
    : textbook_(textbook),
      materials_(scene),
      axes_(sweepAxes(scene)),
      space_(dSweepAndPruneSpaceCreate(nullptr, axes_.order)) {
  const ObjectIds ids(scene);
  nameIds_.reserve(ids.size());
  for (std::size_t id = 0; id < ids.size(); ++id) nameIds_.push_back(materials_.nameId(ObjectIds::name(scene, id)));
  // A particle is a kParticleRadius sphere: its copy of each static object is moved back by that radius, which
  // puts the contact at the particle's centre. The copies exist only when the scene has particles.
  const bool particles = hasParticle(scene);
  if (walls == WallShape::Boxes) addWallBoxes(scene, particles);
  else addPlanes(scene, particles);
  addStaticSpheres(scene, particles);
  addTriangles(scene, particles);
  bodies_.reserve(scene.bodies.size());
}

OdeCollision::~OdeCollision() {
  space_.reset();  // its geoms: bodies', static spheres, triangles
  for (const PlaneGeom& p : planes_) dGeomDestroy(p.geom);
  for (dTriMeshDataID d : meshData_) dGeomTriMeshDataDestroy(d);
}

void OdeCollision::addPlanes(const Scene& scene, bool particles) {
  const ObjectIds ids(scene);
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    const Vec3 n = scene.planes[j].normal.normalized();
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy) {
      const double offset = n.dot(scene.planes[j].point) - copy * kParticleRadius;
      dGeomID g = dCreatePlane(nullptr, n.x(), n.y(), n.z(), offset);
      setTag(g, ids.plane(j));
      planes_.push_back(PlaneGeom{g, n, offset, copy == 1});
    }
  }
}

void OdeCollision::addWallBoxes(const Scene& scene, bool particles) {
  const ObjectIds ids(scene);
  for (std::size_t j = 0; j < scene.planes.size(); ++j) {
    const WallBox box = wallBox(scene, scene.planes[j]);
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), box.normal);  // y along n
    const dQuaternion turn = {q.w(), q.x(), q.y(), q.z()};
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy) {
      const Vec3 c = box.center - copy * kParticleRadius * box.normal;
      dGeomID g = dCreateBox(space_.get(), 2 * box.halfWidth, 2 * box.halfThickness, 2 * box.halfWidth);  // no body
      dGeomSetPosition(g, c.x(), c.y(), c.z());
      dGeomSetQuaternion(g, turn);
      setTag(g, ids.plane(j));
      setStaticFilter(g, copy == 1);
    }
  }
}

void OdeCollision::addStaticSpheres(const Scene& scene, bool particles) {
  const ObjectIds ids(scene);
  for (std::size_t j = 0; j < scene.staticSpheres.size(); ++j) {
    const StaticSphere& q = scene.staticSpheres[j];
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy) {
      dGeomID g = dCreateSphere(space_.get(), q.radius - copy * kParticleRadius);  // no body: static
      dGeomSetPosition(g, q.center.x(), q.center.y(), q.center.z());
      setTag(g, ids.sphere(j));
      setStaticFilter(g, copy == 1);
    }
  }
}

void OdeCollision::addTriangles(const Scene& scene, bool particles) {
  const ObjectIds ids(scene);
  for (std::size_t j = 0; j < scene.triangles.size(); ++j)
    for (int copy = 0; copy <= (particles ? 1 : 0); ++copy)
      addTriangle(scene.triangles[j], copy * kParticleRadius, ids.triangle(j), copy == 1);
}

void OdeCollision::addTriangle(const Triangle& t, double back, std::size_t id, bool forParticles) {
  const Vec3 shift = -back * t.normal();  // moved back along the normal of the free side
  const Vec3 v[3] = {t.a + shift, t.b + shift, t.c + shift};
  TriangleArrays& a = arrays_.emplace_back();
  for (int k = 0; k < 3; ++k) {
    for (int d = 0; d < 3; ++d) a.vertices[3 * k + d] = v[k][d];
    a.indices[k] = static_cast<dTriIndex>(k);  // winding a, b, c kept: ODE's face normal is (b - a) x (c - a)
  }
  dTriMeshDataID data = dGeomTriMeshDataCreate();
  meshData_.push_back(data);
  dGeomTriMeshDataBuildDouble(data, a.vertices, 3 * sizeof(double), 3, a.indices, 3, 3 * sizeof(dTriIndex));
  dGeomID g = dCreateTriMesh(space_.get(), data, nullptr, nullptr, nullptr);
  setTag(g, id);
  setStaticFilter(g, forParticles);
}

void OdeCollision::addBody(dBodyID body, const Body& b, std::size_t i) {
  const bool particle = isParticle(b);
  dGeomID g = dCreateSphere(space_.get(), collisionRadius(b));
  dGeomSetBody(g, body);
  setTag(g, i);
  dGeomSetCategoryBits(g, particle ? kParticleBit : kSphereBit);
  dGeomSetCollideBits(
      g, particle ? kSphereBit | kStaticForParticlesBit : kSphereBit | kParticleBit | kStaticForSpheresBit);
  bodies_.push_back(BodyGeom{g, collisionRadius(b), particle});
}

void OdeCollision::collide(dWorldID world, dJointGroupID group) {
  world_ = world;
  group_ = group;
  error_ = nullptr;
  dSpaceCollide(space_.get(), this, &OdeCollision::nearCallback);
  if (error_) {
    dJointGroupEmpty(group);
    std::rethrow_exception(std::exchange(error_, nullptr));
  }
  collidePlanes();
}

void OdeCollision::nearCallback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<OdeCollision*>(data);
  if (self->error_) return;  // an earlier pair failed; collide() rethrows it
  try {
    self->collidePair(a, b);
  } catch (...) {
    self->error_ = std::current_exception();  // no exception may unwind through ODE's C frames
  }
}

// F10 against each plane: the signed gap n·x - d - r of the sphere decides whether dCollide is worth calling.
void OdeCollision::collidePlanes() {
  for (const BodyGeom& b : bodies_) {
    const dReal* x = dGeomGetPosition(b.geom);
    for (const PlaneGeom& p : planes_) {
      if (p.forParticles != b.particle) continue;
      const double gap = p.normal.x() * x[0] + p.normal.y() * x[1] + p.normal.z() * x[2] - p.offset - b.radius;
      if (gap < kPlaneGapSkip) collidePair(b.geom, p.geom);
    }
  }
}

void OdeCollision::collidePair(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a);
  dBodyID bb = dGeomGetBody(b);
  if (!ba && !bb) return;                // two static objects
  dContact contacts[kMaxContacts] = {};  // dContact is plain data and not zeroed otherwise (docs/findings.md)
  const int n = dCollide(a, b, kMaxContacts, &contacts[0].geom, sizeof(dContact));
  if (n == 0) return;
  const dSurfaceParameters s = surface(a, b);
  for (int c = 0; c < n; ++c) {
    contacts[c].surface = s;
    dJointAttach(dJointCreateContact(world_, group_, &contacts[c]), ba, bb);
  }
}

dSurfaceParameters OdeCollision::surface(dGeomID a, dGeomID b) const {
  const Material& m = materials_.pair(nameIds_[tagOf(a)], nameIds_[tagOf(b)]);  // any ε, μ per pair
  dSurfaceParameters p{};  // every field zero before the ones set below
  if (textbook_) {
    // F11: bounce with ε at any approach speed (docs/findings.md: bounce_vel 0, 0.01 and 0.2 give the same apexes).
    // Approx1 makes μ a Coulomb coefficient (friction pyramid); without it ODE reads μ as a force limit in N.
    p.mode = dContactBounce | dContactApprox1;
    p.mu = m.friction;
    p.bounce = m.restitution;
    p.bounce_vel = 0.0;
  } else {
    // ODE has no contact defaults; these are the values in its demo_boxstack near callback (ode 0.16).
    p.mode = dContactBounce | dContactSoftCFM;
    p.mu = dInfinity;
    p.bounce = m.restitution;
    p.bounce_vel = 0.1;
    p.soft_cfm = 0.01;
  }
  return p;
}

}  // namespace pba::adapters
