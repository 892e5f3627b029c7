// SPDX-License-Identifier: MIT
// Bullet's 2D rigid bodies (F17–F20): boxes and convex polygons as prisms of depth kPrismDepth, their F19 inertia,
// the scenes the planar adapter accepts, and the angle about z.
#pragma once
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <string>

#include "core/api/scene.h"

namespace pba::adapters {

/// m: depth (along z) of the prism that stands for a box or polygon; it only sets where along z contacts lie.
inline constexpr double kPrismDepth = 1.0;

/// Why a scene with boxes or polygons cannot run on the planar Bullet bodies with collision margin `margin` (m);
/// empty if it can. The scene must be 2D, all its bodies boxes or polygons, its statics planes and spheres in xy.
std::string rigid2DProblem(const Scene& s, double margin);

/// The prism of box or polygon `b` with margin `margin` (m), its outer faces on the outline: btBoxShape keeps its
/// margin inside its extents; the btConvexHullShape gets the outline shrunk by the margin, which it adds outside.
std::unique_ptr<btConvexInternalShape> makePrism(const Body& b, double margin);

/// kg·m²: the prism's principal inertia (x, y, z) for a uniform body of mass b.mass; z is F19's planar I_G
/// (box m (l² + h²)/12, polygon by the fan of triangles), x and y add m d²/12 (any positive values would do).
btVector3 prismInertia(const Body& b);

/// F18: applies the point force `f` to `body` for this step: F (turned by the body's rotation R if in body axes) at
/// the arm R p, in world axes from the centre of mass, as btRigidBody::applyForce wants (not a world point).
void applyPointForce(btRigidBody& body, const PointForce& f);

/// rad in (-π, π]: the rotation about z of a transform that only turns about z.
double planarAngle(const btTransform& t);

/// rad: `a` wrapped to (-π, π].
double wrapAngle(double a);

/// F17's θ, unwrapped: Bullet keeps a quaternion, whose angle wraps at ±π.
class UnwrappedAngle {
 public:
  /// Starts at `start` (rad), the angle the transform `t` was built with.
  UnwrappedAngle(double start, const btTransform& t) : angle_(start), wrapped_(planarAngle(t)) {}
  /// Adds the change of planarAngle since the last call, wrapped: the true change while a step turns < π.
  void update(const btTransform& t);
  /// rad
  double angle() const { return angle_; }

 private:
  double angle_;
  double wrapped_;  ///< rad: planarAngle at the last call
};

}  // namespace pba::adapters
