// SPDX-License-Identifier: MIT
// The scene as the JSON of docs/solver-protocol.md, with the keys solve.mjs reads (the adapter may not use
// crosscheck's writer: adapters depend on core's API only).
#pragma once
#include <string>

#include "core/api/scene.h"

namespace pba::adapters {

/// The scene's JSON for solve.mjs: the protocol's keys for the bodies, statics and forces, and in `contacts` the
/// scene's [[materials]] entries only (every other pair has `default_material`).
std::string joltSceneJson(const Scene& scene);

}  // namespace pba::adapters
