// SPDX-License-Identifier: MIT
// F13, point/sphere and the point/triangle inside test.
#include "core/collision/sphere_sphere.h"

#include <Eigen/Geometry>

namespace pba {

double sphereSeparation(const Vec3& p1, double r1, const Vec3& p2, double r2) {
  return (p2 - p1).norm() - r1 - r2;  // F13: overlap when negative
}

double pointSphereDistance(const Vec3& p, double r, const Vec3& c, double R, Vec3* normal) {
  const Vec3 d = p - c;
  const double len = d.norm();
  *normal = len > 0.0 ? Vec3(d / len) : Vec3(Vec3::UnitY());
  return len - R - r;
}

bool projectsInsideTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // The projection is inside when it lies on the inner side of the three edges: each edge × (p − vertex)
  // points along the triangle's normal (same-side test; the component along the normal drops out).
  const Vec3 n = (b - a).cross(c - a);
  return (b - a).cross(p - a).dot(n) >= 0.0 && (c - b).cross(p - b).dot(n) >= 0.0 && (a - c).cross(p - c).dot(n) >= 0.0;
}

}  // namespace pba
