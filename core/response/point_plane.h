// SPDX-License-Identifier: MIT
// Point against a static plane: impulse (F11) and position correction (F12).
#pragma once
#include "core/api/math.h"

namespace pba {

/// F11: v_new = vT - ε vN, vN = (v·n) n, n unit.
Vec3 reflectVelocity(const Vec3& v, const Vec3& normal, double restitution);

/// Mistake::WholeVelocityRestitution, a classic mistake kept so `crosscheck verify` can name it: F11 applied to
/// the whole velocity, v_new = -ε v (the tangential part is reversed too).
Vec3 reflectWholeVelocity(const Vec3& v, double restitution);

/// F12: x_new = x + (1 + ε)(H - x), H the projection of x on the plane; `s` = signed distance of x (< 0).
Vec3 correctPosition(const Vec3& x, const Vec3& normal, double s, double restitution);

}  // namespace pba
