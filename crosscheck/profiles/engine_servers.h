// SPDX-License-Identifier: MIT
// The engine processes kept between runs (Jolt's node server, adapters/jolt/jolt_engine.h) for a run with worker
// processes: one per worker slot, started by the parent before it forks a worker into the slot, so that every
// worker of the slot uses the same one and only the first pays its start.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace pba::crosscheck {

class EngineServerSlots {
 public:
  /// Servers for the run of `engines` (profile names; none: every profile): kept only for the engines among them
  /// that have one.
  explicit EngineServerSlots(const std::vector<std::string>& engines);
  /// Stops every server it started.
  ~EngineServerSlots();
  EngineServerSlots(const EngineServerSlots&) = delete;
  EngineServerSlots& operator=(const EngineServerSlots&) = delete;

  /// The parent, before it forks a worker into `slot`: the slot's servers are started (again, if one exited).
  void beforeFork(std::size_t slot);
  /// The worker of `slot`, right after the fork: its engines use the slot's servers.
  void inWorker(std::size_t slot) const;
  /// The parent, once a worker of `slot` ended otherwise than by exiting 0: the slot's servers are stopped (one may
  /// have been left half-way through a request) and started anew at the next fork.
  void afterFailure(std::size_t slot) const;

 private:
  bool wanted_ = false;  ///< an engine of the run keeps a server (ProfileInfo::keepsAServer)
  std::vector<std::size_t> started_;
};

}  // namespace pba::crosscheck
