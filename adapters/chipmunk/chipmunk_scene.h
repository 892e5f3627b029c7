// SPDX-License-Identifier: MIT
// Which scenes Chipmunk2D can express (2D circles, boxes, polygons; planes as segments), internal to its adapter.
#pragma once
#include <string>

#include "core/api/scene.h"

namespace pba::adapters {

/// m: half length of the static segment that stands for an infinite plane (a line in 2D).
inline constexpr double kSegmentHalfLength = 1000.0;

/// Whether Chipmunk2D can express `scene` as a 2D space; if not, `why` says what it cannot express.
bool checkChipmunkScene(const Scene& scene, std::string* why);

}  // namespace pba::adapters
