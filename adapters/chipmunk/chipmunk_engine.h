// SPDX-License-Identifier: MIT
// Chipmunk2D 7.0.3 (double) behind the Engine interface, in the textbook and the shipped-defaults profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Chipmunk2D engine for 2D scenes in `profile`; name() reports `name` (the harness's profile name); settings()
/// lists the choices.
std::unique_ptr<pba::Engine> makeChipmunkEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
