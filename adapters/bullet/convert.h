// SPDX-License-Identifier: MIT
// Conversions between pba::Vec3 and Bullet's btVector3 at the adapter boundary (STYLE.md).
#pragma once
#include <LinearMath/btVector3.h>

#include "core/api/math.h"

namespace pba::adapters {

static_assert(sizeof(btScalar) == 8, "link the bullet-float64 build (docs/findings.md)");

/// A scene vector as a Bullet vector (both double).
inline btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
/// A Bullet vector as a scene vector.
inline Vec3 fromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

}  // namespace pba::adapters
