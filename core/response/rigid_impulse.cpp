// SPDX-License-Identifier: MIT
// F23, F27 (impulses) and F28 (position correction) for 2D rigid bodies, corrected and as printed.
#include "core/response/rigid_impulse.h"

namespace pba::rigid2d {

double applyPlaneImpulse(RigidBody& b, const Vec2& p, const Vec2& n, double restitution, FormulaVariant f) {
  // F23: only a point that moves into the plane is reflected (both variants).
  const double vn = pointVelocity(b, p).dot(n);
  if (vn >= 0.0) return 0.0;
  // F23: N·((PG × N) × PG) = (GP × n)², the lever arm of n about G, squared.
  const Vec2 gp = p - b.position;
  const double rn = cross(gp, n);
  const double j = -(1.0 + restitution) * vn / (b.invMass + rn * rn * b.invInertia);
  b.velocity += (j * b.invMass) * n;
  if (f == FormulaVariant::Corrected) {
    b.angularVelocity += j * rn * b.invInertia;  // F23 (corrected): (GP × j n)/I_G
  } else {
    b.angularVelocity += cross(Vec2(-gp), Vec2(j * n));  // F23 (printed): PG × j n, no 1/I_G
  }
  return j;
}

double applyPairImpulse(RigidBody& b1, RigidBody& b2, const Vec2& p, const Vec2& n, double restitution,
                        FormulaVariant f) {
  // F27: the relative velocity of the two body points at P; n points from 2 to 1, so approach is < 0.
  const double vn = (pointVelocity(b1, p) - pointVelocity(b2, p)).dot(n);
  if (vn >= 0.0) return 0.0;
  const Vec2 g1p = p - b1.position, g2p = p - b2.position;
  const double r1n = cross(g1p, n), r2n = cross(g2p, n);
  const double k = b1.invMass + b2.invMass + r1n * r1n * b1.invInertia + r2n * r2n * b2.invInertia;
  const double j = -(1.0 + restitution) * vn / k;
  // Equal and opposite impulses j n on 1 and −j n on 2, both at P.
  b1.velocity += (j * b1.invMass) * n;
  b2.velocity -= (j * b2.invMass) * n;
  if (f == FormulaVariant::Corrected) {
    b1.angularVelocity += j * r1n * b1.invInertia;  // F27 (corrected): (G1P × j n)/I1
    b2.angularVelocity -= j * r2n * b2.invInertia;  //                  −(G2P × j n)/I2
  } else {
    b1.angularVelocity += cross(Vec2(-g1p), Vec2(j * n));   // F27 (printed): P G1 × j n
    b2.angularVelocity += cross(Vec2(-g2p), Vec2(-j * n));  //                P G2 × (−j) n
  }
  return j;
}

void correctPairPositions(RigidBody& b1, RigidBody& b2, double depth, const Vec2& n, FormulaVariant f) {
  PBA_ASSERT(depth >= 0.0);
  const double sum = b1.invMass + b2.invMass;
  PBA_ASSERT(sum > 0.0);
  // m2/(m1+m2) written with inverse masses is invMass1/(invMass1 + invMass2): a static body (0) stays put.
  const double lighter1 = b1.invMass / sum;
  // F28 (corrected): body 1 moves by m2/(m1+m2) D; printed: by m1/(m1+m2) D. Together they move by D.
  const double w1 = f == FormulaVariant::Corrected ? lighter1 : 1.0 - lighter1;
  b1.position += (w1 * depth) * n;
  b2.position -= ((1.0 - w1) * depth) * n;
}

void correctPlanePosition(RigidBody& b, double depth, const Vec2& n) {
  PBA_ASSERT(depth >= 0.0);
  b.position += depth * n;  // F28 with m_plane → ∞: the body takes the whole correction
}

}  // namespace pba::rigid2d
