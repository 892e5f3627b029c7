// SPDX-License-Identifier: MIT
// ODE geometry of a scene and the contact joints it makes each step (F10, F11); internal to the ODE adapter.
#pragma once
#include <ode/ode.h>

#include <deque>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "adapters/profile.h"

namespace pba::adapters {

/// Owner of an ODE space; its cleanup mode (1, the default) makes it destroy the geoms in it.
struct SpaceDeleter {
  void operator()(dxSpace* s) const { dSpaceDestroy(s); }
};

/// Axis order of a dSweepAndPruneSpace: `order` packs it as dSAP_AXES_XYZ does, `name` spells it ("YXZ").
struct SweepAxes {
  int order = 0;
  std::string name;
};
/// The order for `scene`: sorted along the axis its bodies and bounded statics spread most along, then the others.
SweepAxes sweepAxes(const Scene& scene);

/// Bodies, static spheres and triangles live in a dSweepAndPruneSpace (dHashSpace clears an n x n bit matrix per
/// collide: 1.25 GB at 1e5 bodies); planes (non-placeable, infinite AABBs) stay out of it and are tested against
/// each body with a signed distance before dCollide, a few flops per pair.
class OdeCollision {
 public:
  /// The static objects of `scene`; `textbook` picks the contact surface (docs/findings.md, §7.12).
  /// `walls` chooses planes (dCreatePlane outside the space) or static boxes in it.
  OdeCollision(const Scene& scene, bool textbook, WallShape walls = WallShape::Planes);
  ~OdeCollision();
  OdeCollision(const OdeCollision&) = delete;
  OdeCollision& operator=(const OdeCollision&) = delete;

  /// The sphere geom of scene body `i`, attached to `body`.
  void addBody(dBodyID body, const Body& b, std::size_t i);
  /// The space's axis order.
  const SweepAxes& axes() const { return axes_; }
  /// This step's contact joints, created in `group` and attached to the bodies (F10, F11).
  void collide(dWorldID world, dJointGroupID group);

 private:
  struct PlaneGeom {
    dGeomID geom;
    Vec3 normal;    ///< unit
    double offset;  ///< m, normal · point of the (moved-back) plane
    bool forParticles;
  };
  struct BodyGeom {
    dGeomID geom;
    double radius;  ///< m, the engine sphere's
    bool particle;
  };
  /// Vertex and index arrays a triangle's dTriMeshData points at (ODE does not copy them).
  struct TriangleArrays {
    double vertices[9];
    dTriIndex indices[3];
  };

  void addPlanes(const Scene& scene, bool particles);
  void addWallBoxes(const Scene& scene, bool particles);
  void addStaticSpheres(const Scene& scene, bool particles);
  void addTriangles(const Scene& scene, bool particles);
  void addTriangle(const Triangle& t, double back, std::size_t id, bool forParticles);
  void collidePlanes();
  void collidePair(dGeomID a, dGeomID b);
  dSurfaceParameters surface(dGeomID a, dGeomID b) const;
  static void nearCallback(void* data, dGeomID a, dGeomID b);

  bool textbook_;
  MaterialIndex materials_;
  std::vector<int> nameIds_;              ///< per object id, for materials_
  std::vector<PlaneGeom> planes_;         ///< outside the space: destroyed by ~OdeCollision
  std::vector<BodyGeom> bodies_;          ///< scene order
  std::deque<TriangleArrays> arrays_;     ///< a deque never moves its elements
  std::vector<dTriMeshDataID> meshData_;  ///< destroyed after the geoms that use them
  SweepAxes axes_;
  std::unique_ptr<dxSpace, SpaceDeleter> space_;
  dWorldID world_ = nullptr;  ///< set for one collide() call
  dJointGroupID group_ = nullptr;
  std::exception_ptr error_;  ///< first error inside nearCallback, rethrown after dSpaceCollide
};

}  // namespace pba::adapters
