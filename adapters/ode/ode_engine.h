// SPDX-License-Identifier: MIT
// ODE 0.16 (double) behind the Engine interface, in the textbook and the ODE-demo profile.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// An ODE engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
std::unique_ptr<pba::Engine> makeOdeEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
