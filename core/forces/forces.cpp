// SPDX-License-Identifier: MIT
// F6, F7, F8 and F9.
#include "core/forces/forces.h"

namespace pba {

Vec3 weightForce(double mass, const Vec3& gravity) { return mass * gravity; }  // F6

Vec3 dampingForce(double k, const Vec3& velocity) { return -k * velocity; }  // F7

Vec3 springForce(const Vec3& x1, const Vec3& x2, double k, double restLength, FormulaVariant variant) {
  const Vec3 d = x2 - x1;
  if (variant == FormulaVariant::Printed) {
    // F8 (printed): -k (x2 - x1 - l_rest) subtracts a scalar from a vector. Read as a program would compute it,
    // l_rest comes off every component: right in 1D with x2 > x1, but in 3D it adds k l_rest along each other
    // axis, and a spring pointing towards -x is stretched by 2 l_rest too much. Not rotation invariant.
    return -k * (d.array() - restLength).matrix();
  }
  // F8 (corrected): Hooke's law along the spring, -k (‖d‖ - l) u. With both ends at one point u is undefined,
  // and the force is taken as 0 (the limit for l = 0).
  const double r = d.norm();
  if (r == 0.0) return Vec3::Zero();
  return (-k * (r - restLength) / r) * d;
}

Vec3 attractionForce(const Vec3& x1, const Vec3& x2, double m1, double m2, double G, FormulaVariant variant) {
  const Vec3 d = x2 - x1;
  const double r = d.norm();
  // F9 (printed): -G m1 m2 d / r, so the pull keeps the magnitude G m1 m2 at every distance.
  // F9 (corrected): Newton's -G m1 m2 d / r³, magnitude G m1 m2 / r². Coincident bodies give a non-finite
  // force, which the runner reports as a divergence.
  const double scale = variant == FormulaVariant::Printed ? r : r * r * r;
  return (-G * m1 * m2 / scale) * d;
}

}  // namespace pba
