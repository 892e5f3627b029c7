// SPDX-License-Identifier: MIT
#include "crosscheck/profiles/engine_servers.h"

#include <algorithm>

#include "crosscheck/profiles/profile_registry.h"
#ifdef PBA_HAVE_JOLT
#include "adapters/jolt/jolt_engine.h"
#endif

namespace pba::crosscheck {

EngineServerSlots::EngineServerSlots(const std::vector<std::string>& engines) {
  for (const ProfileInfo& p : profileTable()) {
    const bool asked = engines.empty() || std::find(engines.begin(), engines.end(), p.name) != engines.end();
    if (asked && p.make && p.keepsAServer) wanted_ = true;
  }
}

EngineServerSlots::~EngineServerSlots() {
  for (std::size_t slot : started_) afterFailure(slot);
}

void EngineServerSlots::beforeFork(std::size_t slot) {
  if (!wanted_) return;
#ifdef PBA_HAVE_JOLT
  adapters::startJoltServer(slot);
#endif
  if (std::find(started_.begin(), started_.end(), slot) == started_.end()) started_.push_back(slot);
}

void EngineServerSlots::inWorker(std::size_t slot) const {
  if (!wanted_) return;
#ifdef PBA_HAVE_JOLT
  adapters::useJoltServer(slot);
#else
  (void)slot;
#endif
}

void EngineServerSlots::afterFailure(std::size_t slot) const {
  if (!wanted_) return;
#ifdef PBA_HAVE_JOLT
  adapters::stopJoltServer(slot);
#else
  (void)slot;
#endif
}

}  // namespace pba::crosscheck
