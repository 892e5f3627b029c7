// SPDX-License-Identifier: MIT
// DART 6.12 (double) behind the Engine interface, in the textbook and the as-shipped profile. DART's headers stay
// in dart_engine.cpp, so nothing else compiles them.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A DART engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
std::unique_ptr<pba::Engine> makeDartEngine(EngineProfile profile, std::string name);

}  // namespace pba::adapters
