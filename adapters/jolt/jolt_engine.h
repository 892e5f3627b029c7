// SPDX-License-Identifier: MIT
// Jolt Physics (the official WebAssembly build, npm jolt-physics) behind the Engine interface: load() runs
// adapters/jolt/solve.mjs once under Debian's node and step()/state() walk through the states it printed.
#pragma once
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Jolt engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
std::unique_ptr<pba::Engine> makeJoltEngine(EngineProfile profile, std::string name);

/// Why Jolt's adapter cannot run `scene`, or "" (what supports() says; solve.mjs refuses the same, exit 3).
std::string joltUnsupported(const Scene& scene);

}  // namespace pba::adapters
