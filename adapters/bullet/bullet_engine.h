// SPDX-License-Identifier: MIT
// Bullet 3 (float64) behind the Engine interface, in the textbook and the shipped-defaults profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Bullet engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
std::unique_ptr<pba::Engine> makeBulletEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
