// SPDX-License-Identifier: MIT
// Bullet 3 (float64) behind the Engine interface, in the textbook and the shipped-defaults profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Bullet engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
/// `walls`: the scene's planes as btStaticPlaneShape (the suite's), or as static btBoxShape (bench only).
std::unique_ptr<pba::Engine> makeBulletEngine(EngineProfile profile, std::string name, WallShape walls);
/// The same with the planes as planes (the suite's engines).
std::unique_ptr<pba::Engine> makeBulletEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
