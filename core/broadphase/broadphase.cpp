// SPDX-License-Identifier: MIT
// Broad phase (F29): the factory, and the outlier test and pair ordering that the three kinds share.
#include "core/broadphase/broadphase.h"

#include "core/broadphase/brute_force.h"
#include "core/broadphase/pair_set.h"
#include "core/broadphase/sweep_and_prune.h"
#include "core/broadphase/uniform_grid.h"

namespace pba {

std::unique_ptr<BroadPhase> makeBroadPhase(BroadPhaseKind kind) {
  switch (kind) {
    case BroadPhaseKind::BruteForce: return std::make_unique<BruteForce>();
    case BroadPhaseKind::SweepAndPrune: return std::make_unique<SweepAndPrune>();
    case BroadPhaseKind::Grid: return std::make_unique<UniformGrid>();
  }
  PBA_ASSERT(false && "unknown BroadPhaseKind");
  return nullptr;
}

void testListAgainstAll(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                        double margin, const std::vector<std::int32_t>& list, std::vector<BodyPair>& found) {
  const auto count = static_cast<std::int32_t>(n);
  for (std::size_t t = 0; t < list.size(); ++t) {
    const std::int32_t a = list[t];
    std::size_t u = 0;  // list[0..t] is a itself or was tested against a on its own turn: skip those
    for (std::int32_t b = 0; b < count; ++b) {
      if (u <= t && b == list[u]) {
        ++u;
        continue;
      }
      if (withinReach(x[a] - x[b], y[a] - y[b], z[a] - z[b], r[a], r[b], margin)) {
        found.push_back(a < b ? BodyPair(a, b) : BodyPair(b, a));
      }
    }
  }
}

namespace {
// One stable counting-sort pass of `from` into `to` by the chosen body index (first or second).
template <class Key>
void countingPass(const std::vector<BodyPair>& from, std::size_t n, Key key, std::vector<std::size_t>& counts,
                  std::vector<BodyPair>& to) {
  to.resize(from.size());
  counts.assign(n + 1, 0);
  for (const BodyPair& p : from) ++counts[static_cast<std::size_t>(key(p)) + 1];
  for (std::size_t i = 1; i <= n; ++i) counts[i] += counts[i - 1];
  for (const BodyPair& p : from) to[counts[static_cast<std::size_t>(key(p))]++] = p;
}
}  // namespace

void sortPairs(const std::vector<BodyPair>& found, std::size_t n, std::vector<std::size_t>& counts,
               std::vector<BodyPair>& scratch, std::vector<BodyPair>& pairs) {
  // Least significant key first: by j, then stably by i.
  countingPass(
      found, n, [](const BodyPair& p) { return p.second; }, counts, scratch);
  countingPass(
      scratch, n, [](const BodyPair& p) { return p.first; }, counts, pairs);
}

}  // namespace pba
