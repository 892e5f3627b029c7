// SPDX-License-Identifier: MIT
// Box2D 2.4.1 (float) behind the Engine interface, in the textbook and the shipped-defaults profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Box2D engine for 2D scenes in `profile`; name() reports `name` (the harness's profile name); settings() lists
/// the choices.
/// `walls`: the scene's planes as two-sided edges (the suite's), or as static boxes (bench only).
std::unique_ptr<pba::Engine> makeBox2dEngine(EngineProfile profile, std::string name, WallShape walls);
/// The same with the planes as planes (the suite's engines).
std::unique_ptr<pba::Engine> makeBox2dEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
