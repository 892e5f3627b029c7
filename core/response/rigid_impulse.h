// SPDX-License-Identifier: MIT
// Impulse response and position correction of 2D rigid bodies: F23 (against a static plane), F27 (two bodies),
// F28 (position correction). FormulaVariant::Printed selects the forms as printed (docs/formulas.md).
#pragma once
#include "core/api/scene.h"
#include "core/rigid2d/rigid_body.h"

namespace pba::rigid2d {

/// F23 at world point p with unit plane normal n (pointing out of the plane, to the body). Applied only while the
/// point approaches (v_P·n < 0); returns j (N s), 0 if nothing was applied.
///   j = -(1+ε) v_P·n / (1/m + (GP × n)²/I)     (the printed denominator N·((PG × N) × PG) equals (GP × n)²)
///   v_G += j/m n;  corrected: ω += (GP × j n)/I;  printed: ω += PG × j n (opposite sign, no 1/I).
double applyPlaneImpulse(RigidBody& b, const Vec2& p, const Vec2& n, double restitution, FormulaVariant f);

/// F27 between bodies 1 and 2 at world point p; unit n points from body 2 to body 1. Applied only while they
/// approach, (v_P1 - v_P2)·n < 0; returns j ≥ 0 (0 if nothing was applied).
///   j = -(1+ε)(v_P1 - v_P2)·n / (1/m1 + 1/m2 + (G1P × n)²/I1 + (G2P × n)²/I2)
///   v_G1 += j/m1 n, v_G2 -= j/m2 n; corrected: ω1 += (G1P × j n)/I1, ω2 -= (G2P × j n)/I2;
///   printed: ω1 += P G1 × j n, ω2 += P G2 × (-j) n.
double applyPairImpulse(RigidBody& b1, RigidBody& b2, const Vec2& p, const Vec2& n, double restitution,
                        FormulaVariant f);

/// F28 for an overlap `depth` ≥ 0 along unit n (from body 2 to body 1). Corrected: G1 += m2/(m1+m2) D n,
/// G2 -= m1/(m1+m2) D n (the lighter body moves more, as in F15). Printed: G1 += m1/(m1+m2) D n,
/// G2 -= m2/(m1+m2) D n.
void correctPairPositions(RigidBody& b1, RigidBody& b2, double depth, const Vec2& n, FormulaVariant f);

/// The course gives no position correction for a polygon against a plane; core uses the limit of the corrected
/// F28 for a plane of infinite mass: G += D n (the deepest vertex comes back onto the plane).
void correctPlanePosition(RigidBody& b, double depth, const Vec2& n);

}  // namespace pba::rigid2d
