// SPDX-License-Identifier: MIT
// Conversions between pba vectors (double) and Box2D's b2Vec2 (float) at the adapter boundary (STYLE.md).
#pragma once
#include <box2d/b2_math.h>

#include "core/api/math.h"

namespace pba::adapters {

/// A scene vector as a Box2D vector: rounded to float (Box2D has only a float build, docs/findings.md).
inline b2Vec2 toB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
/// The xy part of a scene vector as a Box2D vector (supports() has checked that z is 0).
inline b2Vec2 toB2(const Vec3& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
/// A Box2D vector as a scene vector in the plane z = 0.
inline Vec3 fromB2(const b2Vec2& v) { return Vec3(v.x, v.y, 0.0); }

}  // namespace pba::adapters
