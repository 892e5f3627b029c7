// SPDX-License-Identifier: MIT
// Event-exact motion of spheres under gravity: ballistic flights (F2) between exact contact instants, where
// the impulse acts along the unit normal at contact (F11 for static colliders, F14 for pairs).
#pragma once
#include <string>
#include <vector>

#include "core/api/engine.h"

namespace pba::crosscheck {

class EventSimulation {
 public:
  /// Whether the scene fits: no F7 drag, at most kMaxBodies bodies. `why` says why not.
  static bool fits(const Scene& scene, std::string* why);
  /// Finds every contact event up to `horizon` (s); throws std::invalid_argument past kMaxEvents.
  void build(const Scene& scene, double horizon);
  /// Bodies at time t.
  std::vector<BodyState> at(double t) const;

  static constexpr std::size_t kMaxBodies = 16;
  static constexpr std::size_t kMaxEvents = 20000;

 private:
  struct Snapshot {
    double t;
    std::vector<BodyState> bodies;  // right after the event's impulse
  };
  double nextEvent(const Snapshot& s, double horizon, int* kind, std::size_t* a, std::size_t* b) const;
  void apply(Snapshot& s, int kind, std::size_t a, std::size_t b) const;
  double sphereContact(const BodyState& bi, std::size_t i, std::size_t k, double end) const;

  Scene scene_;
  std::vector<Snapshot> snapshots_;  // the initial state, then one per event, in time order
};

}  // namespace pba::crosscheck
