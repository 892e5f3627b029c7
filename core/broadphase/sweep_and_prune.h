// SPDX-License-Identifier: MIT
// Sweep and prune on the x axis (F29, the course's "axe séparateur sur l'axe x").
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/broadphase/broadphase.h"

namespace pba {

/// F29 sweep and prune: the x projections [x − e, x + e] with e ≈ r + margin/2 are sorted by lower end and swept;
/// only overlapping projections get the exact test. The order is kept between calls, so bodies that moved a
/// little are re-sorted by insertion in about O(n).
class SweepAndPrune final : public BroadPhase {
 public:
  void findPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin,
                 std::vector<BodyPair>& pairs) override;
  std::size_t memoryBytes() const override;

 private:
  /// Centre (m), radius (m) and upper end of the x projection (m) of a body, in sweep order.
  struct Slot {
    double x, y, z, r, hi;
  };

  void computeIntervals(const double* x, const double* r, std::size_t n, double margin);
  void sortByLowerEnd(std::size_t n);
  void sweep(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin);

  std::vector<double> lo_, hi_;         ///< m, widened x projection of each body (+inf/−inf for outliers)
  std::vector<std::int32_t> order_;     ///< bodies by (lo, index); reused as the next call's first guess
  std::vector<double> sortedLo_;        ///< m, lo_ in sweep order
  std::vector<Slot> slots_;             ///< bodies in sweep order
  std::vector<std::int32_t> outliers_;  ///< bodies whose projection is NaN: tested against all
  std::vector<BodyPair> found_;         ///< pairs before ordering
  std::vector<std::size_t> counts_;     ///< scratch of sortPairs
  std::vector<BodyPair> scratch_;       ///< scratch of sortPairs
};

}  // namespace pba
