// SPDX-License-Identifier: MIT
// A 2D rigid body (F17–F21): centre of mass G, angle θ, v_G, ω, and its integration.
#pragma once
#include <vector>

#include "core/api/math.h"
#include "core/rigid2d/polygon.h"

namespace pba::rigid2d {

struct RigidBody {
  Vec2 position = Vec2::Zero();  ///< G, m
  Vec2 velocity = Vec2::Zero();  ///< v_G, m/s
  double angle = 0.0;            ///< θ, rad
  double angularVelocity = 0.0;  ///< ω, rad/s
  double invMass = 1.0;          ///< 1/kg
  double invInertia = 1.0;       ///< 1/(kg m²), 1 / I_G
};

/// Rotation matrix of angle θ.
Eigen::Matrix2d rotation(double angle);
/// World position of the body-frame point `local` (relative to G).
Vec2 worldPoint(const RigidBody& b, const Vec2& local);
/// World vertices of a body-frame outline; `out` is resized.
void worldVertices(const RigidBody& b, const std::vector<Vec2>& local, std::vector<Vec2>& out);
/// F17: velocity of the body point at world position p: v_P = v_G + PG × ω = v_G + ω × GP.
Vec2 pointVelocity(const RigidBody& b, const Vec2& p);
/// F18: moment about `about` of a force F applied at `at`: M = F × AP with A = at, P = about (= (at - about) × F).
double moment(const Vec2& force, const Vec2& at, const Vec2& about);
/// F20 + F21 with F4: v += F/m dt, x += v_old dt; ω += M/I dt, θ += ω_old dt (the course's explicit Euler).
void stepExplicitEuler(RigidBody& b, const Vec2& force, double torque, double dt);
/// The semi-implicit variant the engines use: the position and angle take the NEW v and ω.
void stepSymplecticEuler(RigidBody& b, const Vec2& force, double torque, double dt);

}  // namespace pba::rigid2d
