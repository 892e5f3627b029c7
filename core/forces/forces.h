// SPDX-License-Identifier: MIT
// Forces on particles: weight (F6), linear damping (F7), springs (F8) and gravitational attraction (F9).
#pragma once
#include "core/api/math.h"
#include "core/api/scene.h"

namespace pba {

/// F6: weight m g, N.
Vec3 weightForce(double mass, const Vec3& gravity);
/// F7: damping -k v, N (k in N·s/m).
Vec3 dampingForce(double k, const Vec3& velocity);
/// F8: force on the end x2 of a spring from x1 to x2 (k in N/m, restLength in m), N; the force on x1 is its
/// opposite. Corrected: -k (‖x2 - x1‖ - l) u, u = (x2 - x1)/‖x2 - x1‖ (0 when the ends coincide). Printed:
/// -k (x2 - x1 - l), the scalar l taken from every component (see forces.cpp).
Vec3 springForce(const Vec3& x1, const Vec3& x2, double k, double restLength, FormulaVariant variant);
/// F9: attraction of body 1 (x1, m1) on body 2 (x2, m2), G in N·m²/kg², N; the force on 1 is its opposite.
/// Corrected: -G m1 m2 (x2 - x1)/‖x2 - x1‖³ (1/r²). Printed: -G m1 m2 (x2 - x1)/‖x2 - x1‖ (the 1/r form).
Vec3 attractionForce(const Vec3& x1, const Vec3& x2, double m1, double m2, double G, FormulaVariant variant);

}  // namespace pba
