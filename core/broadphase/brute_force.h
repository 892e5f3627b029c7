// SPDX-License-Identifier: MIT
// Brute-force broad phase (F29): every pair gets the exact test; the reference for the other kinds.
#pragma once
#include "core/broadphase/broadphase.h"

namespace pba {

/// F29 reference: tests all n(n-1)/2 pairs in (i, j) order, so its output is sorted as it is produced.
class BruteForce final : public BroadPhase {
 public:
  void findPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin,
                 std::vector<BodyPair>& pairs) override;
  std::size_t memoryBytes() const override { return 0; }
};

}  // namespace pba
