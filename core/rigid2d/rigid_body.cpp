// SPDX-License-Identifier: MIT
// F17, F18 and the rotation Euler steps F20–F21 of a 2D rigid body.
#include "core/rigid2d/rigid_body.h"

#include <cmath>

namespace pba::rigid2d {

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Vec2 worldPoint(const RigidBody& b, const Vec2& local) { return b.position + rotation(b.angle) * local; }

void worldVertices(const RigidBody& b, const std::vector<Vec2>& local, std::vector<Vec2>& out) {
  const Eigen::Matrix2d r = rotation(b.angle);  // once per outline, not per vertex
  out.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) out[i] = b.position + r * local[i];
}

Vec2 pointVelocity(const RigidBody& b, const Vec2& p) {
  // F17: v_P = v_G + PG × ω, which is the usual ω × GP.
  return b.velocity + cross(b.angularVelocity, Vec2(p - b.position));
}

double moment(const Vec2& force, const Vec2& at, const Vec2& about) {
  // F18: M = F × AP with AP = about - at; F × (−r) = r × F with r = at − about, the usual torque.
  return cross(Vec2(at - about), force);
}

void stepExplicitEuler(RigidBody& b, const Vec2& force, double torque, double dt) {
  // F4 + F21: position and angle move with the velocities from before the step, so they go first.
  b.position += b.velocity * dt;
  b.angle += b.angularVelocity * dt;
  b.velocity += force * (b.invMass * dt);
  b.angularVelocity += torque * b.invInertia * dt;  // F20: M = I_G ω̇
}

void stepSymplecticEuler(RigidBody& b, const Vec2& force, double torque, double dt) {
  // The engines' order: velocities first, then position and angle with the new ones.
  b.velocity += force * (b.invMass * dt);
  b.angularVelocity += torque * b.invInertia * dt;
  b.position += b.velocity * dt;
  b.angle += b.angularVelocity * dt;
}

}  // namespace pba::rigid2d
