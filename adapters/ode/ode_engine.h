// SPDX-License-Identifier: MIT
// ODE 0.16 (double) behind the Engine interface, in the textbook and the ODE-demo profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// An ODE engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
/// `walls`: the scene's planes as dCreatePlane (the suite's), or as static dCreateBox geoms (bench only).
std::unique_ptr<pba::Engine> makeOdeEngine(EngineProfile profile, std::string name, WallShape walls);
/// The same with the planes as planes (the suite's engines).
std::unique_ptr<pba::Engine> makeOdeEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
