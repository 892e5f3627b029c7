// SPDX-License-Identifier: MIT
// Uniform grid broad phase (F29, regular subdivision of space): counting sort into flat cells.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/broadphase/broadphase.h"

namespace pba {

/// F29 regular grid. Each small body (r ≤ r_cut) sits in one cell at least 2 r_cut + margin wide, so a touching
/// pair lies in the same or adjacent cells; scanning a cell's own bodies and 13 of its 26 neighbours finds each
/// pair once. Bodies above r_cut (chosen by a cost estimate, so one huge sphere does not inflate the cells)
/// scan the cells their reach covers; bodies with non-finite data meet all others. Buffers persist.
///
/// Between calls it keeps the pairs within reach + a skin (a Verlet list) and the bodies they were found from (its
/// slots, and the large bodies): while no body has moved more than kMoveShare of the skin since, and no radius or the
/// margin changed, every pair within reach now is among them, and filtering them in their (i, j) order with the same
/// exact test gives exactly the pairs a fresh search would.
class UniformGrid final : public BroadPhase {
 public:
  void findPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin,
                 std::vector<BodyPair>& pairs) override;
  std::size_t memoryBytes() const override;

 private:
  /// Whether the kept pairs still hold every pair within reach of the bodies now.
  bool keptPairsHold(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                     double margin) const;
  /// A fresh search within reach + skin, kept with the bodies it was made from; false (nothing kept) for scenes
  /// where a skin cannot be used (non-finite data, points only, a skin lost in rounding). `scratch` as in search.
  bool keepPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin,
                 std::vector<BodyPair>& scratch);
  /// The search itself: every pair within reach, sorted into `pairs`. The pairs are found into `scratch`, a buffer
  /// whose contents are no longer needed (the caller's output, or keptPairs_ when nothing is kept), so that a
  /// search holds two lists of pairs, not three.
  void search(const double* x, const double* y, const double* z, const double* r, std::size_t n, double margin,
              std::vector<BodyPair>& scratch, std::vector<BodyPair>& pairs);

  /// Centre (m) and radius (m) of a small body, in cell order so that each cell's bodies are contiguous.
  struct Slot {
    double x, y, z, r;
  };
  /// Bounding box (m) and radius statistics (m) of the finite bodies, and how many there are.
  struct Bounds {
    double lo[3], hi[3];
    double rMax = 0.0, rSum = 0.0;
    std::size_t finite = 0;
  };

  Bounds measure(const double* x, const double* y, const double* z, const double* r, std::size_t n);
  double chooseRadiusCut(const double* r, std::size_t n, const Bounds& b, double margin) const;
  void layOut(const Bounds& b, double cellMin);
  std::int64_t coordinate(double v, int axis) const;
  std::uint32_t cellOf(double x, double y, double z) const;
  void build(const double* x, const double* y, const double* z, const double* r, std::size_t n, double rCut);
  void scanCells(double margin);
  void queryLarge(const double* x, const double* y, const double* z, const double* r, double rCut, double margin);
  std::size_t testRanges(std::uint32_t k, const std::uint32_t* begin, const std::uint32_t* end, double margin,
                         std::size_t count);

  std::vector<std::uint32_t> key_;        ///< per body: its cell, or kLarge when it is kept out of the grid
  std::vector<std::uint32_t> cellStart_;  ///< first slot of each cell, plus one entry holding the slot count
  std::vector<Slot> slots_;               ///< small bodies in cell order
  std::vector<std::int32_t> slotBody_;    ///< body index of each slot
  std::vector<std::int32_t> large_;       ///< finite bodies with r > r_cut, ascending: they query the grid
  std::vector<std::int32_t> outliers_;    ///< bodies with non-finite data, ascending: tested against all
  std::vector<BodyPair> found_;           ///< during a search, the caller's scratch being filled; else empty
  std::vector<std::uint32_t> ends_;       ///< scratch of the pair sort: where each body's pairs end
  std::vector<BodyPair> keptPairs_;       ///< the pairs within reach + skin of the last search, sorted
  std::vector<Slot> keptLarge_;           ///< the large bodies at that search (the others are in slots_)
  double keptMargin_ = 0.0;               ///< m, the margin asked when they were kept
  double skin_ = 0.0;                     ///< m, 0 while nothing is kept
  double origin_[3] = {0.0, 0.0, 0.0};    ///< m, low corner of the first unpadded cell
  double lastCell_[3] = {0.0, 0.0, 0.0};  ///< largest unpadded cell coordinate on each axis (cells − 1)
  double invCell_ = 1.0;                  ///< 1/m
  std::int64_t dims_[3] = {3, 3, 3};      ///< cells per axis, with one empty padding cell at each end
};

}  // namespace pba
