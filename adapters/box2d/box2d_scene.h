// SPDX-License-Identifier: MIT
// Which scenes Box2D can express (2D bodies: F17–F20 shapes; F10 planes as edges), internal to the Box2D adapter.
#pragma once
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba::adapters {

/// m: half length of the two-sided b2EdgeShape that stands for an infinite plane (a line in 2D).
inline constexpr double kEdgeHalfLength = 1000.0;

/// Area of a counter-clockwise outline (shoelace), m^2.
double outlineArea(const std::vector<Vec2>& outline);

/// Whether Box2D 2.4.1 can express `scene` as a 2D world; if not, `why` says what it cannot express.
bool checkBox2dScene(const Scene& scene, std::string* why);

}  // namespace pba::adapters
