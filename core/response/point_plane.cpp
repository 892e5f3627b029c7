// SPDX-License-Identifier: MIT
// F11 and F12 (and the whole-velocity mistake of F11, for `crosscheck verify`).
#include "core/response/point_plane.h"

namespace pba {

Vec3 reflectVelocity(const Vec3& v, const Vec3& normal, double restitution) {
  // F11: keep the tangential part, reverse and scale the normal part.
  const Vec3 vN = v.dot(normal) * normal;
  const Vec3 vT = v - vN;
  return vT - restitution * vN;
}

Vec3 reflectWholeVelocity(const Vec3& v, double restitution) {
  // Not F11: the sliding part should be kept (vT), and only vN reversed. This reverses and scales all of v.
  return -restitution * v;
}

Vec3 correctPosition(const Vec3& x, const Vec3& normal, double s, double restitution) {
  // F12: H - x = -s n, so the point is mirrored across the plane and its depth scaled by ε.
  const Vec3 toPlane = -s * normal;
  return x + (1.0 + restitution) * toPlane;
}

}  // namespace pba
