// SPDX-License-Identifier: MIT
// Jolt Physics (the official WebAssembly build, npm jolt-physics) behind the Engine interface: load() has
// adapters/jolt/solve.mjs, kept running under Debian's node as a server, run the scene, and step()/state() walk
// through the states it sent.
#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "adapters/profile.h"
#include "core/api/engine.h"

namespace pba::adapters {

/// A Jolt engine in `profile`; name() reports `name` (the harness's profile name); settings() lists the choices.
std::unique_ptr<pba::Engine> makeJoltEngine(EngineProfile profile, std::string name);

/// Why Jolt's adapter cannot run `scene`, or "" (what supports() says; solve.mjs refuses the same, exit 3).
std::string joltUnsupported(const Scene& scene);

/// Jolt's runs go to a node process kept between runs (solve.mjs --serve), so that node's start, the WebAssembly
/// load and V8's warm-up are paid once per server, not once per run. A process starts its own at its first run. A
/// parent that forks workers can keep one per worker slot instead, which every worker forked into that slot uses:
/// startJoltServer(slot) in the parent before the fork (it starts the slot's server, or a new one if it exited),
/// useJoltServer(slot) in the worker, and stopJoltServer(slot) in the parent when a worker of the slot ended
/// otherwise than by exiting 0 (it may have left a request half-answered).
void startJoltServer(std::size_t slot);
void useJoltServer(std::size_t slot);
void stopJoltServer(std::size_t slot);

}  // namespace pba::adapters
