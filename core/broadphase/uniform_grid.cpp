// SPDX-License-Identifier: MIT
// Uniform grid broad phase (F29): one cell per body by counting sort, then a scan of 13 half-neighbours.
#include "core/broadphase/uniform_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/broadphase/pair_set.h"

namespace pba {
namespace {
constexpr std::uint32_t kLarge = std::numeric_limits<std::uint32_t>::max();  // key of a body outside the grid
constexpr double kInf = std::numeric_limits<double>::infinity();
// Cells are this much wider than 2 r_cut + margin. Rounding moves (x − origin)/cell by at most 6·2⁻⁵³ times the
// cells per axis (< 2³⁰, so < 1e-6), which must not push a touching pair two cells apart.
constexpr double kCellSlack = 1e-5;
constexpr double kCellsPerBody = 4.0;  // cap on the cell count (padding included), with a floor for tiny scenes
constexpr double kCellsFloor = 64.0;
constexpr double kCellsMax = 1073741824.0;  // 2³⁰: keys fit in uint32 and the rounding bound above holds
constexpr double kUniformSizes = 4.0;       // r_max ≤ 4 mean r: every finite body goes into the grid
// The kept pairs' skin, as a share of the mean radius, and the share of it a body may move before a new search
// (under 1/2: a pair closes by at most twice the largest move; the rest is slack). A fresh search is also made when
// the skin is not this many times the rounding of the coordinates.
constexpr double kSkinShare = 0.5;
constexpr double kMoveShare = 0.45;
constexpr double kSkinOverRounding = 1e6;
// Cost estimate for r_cut, in exact tests: per grid body a fixed cost plus the bodies of 14 cells; per large
// body one per row and one per body of the box its reach covers; the large bodies among themselves.
constexpr double kCostPerBody = 8.0;
constexpr double kCellsScanned = 14.0;
constexpr int kExponents = 64;  // radius bins by binary exponent, clamped to ±kExponents; bin 0 is r = 0
constexpr std::size_t kBins = 2 * kExponents + 2;
struct RadiusBins {
  std::array<double, kBins> count{}, largest{};  // bodies, and their largest radius (m), per bin
};

// `found` (each pair i < j) into `pairs` sorted by (i, j), the order of sortPairs: a counting sort by i, then each
// i's pairs by j in place (`ends`: n + 1 entries, kept by the caller). The counts are 32-bit; over 2³² − 1 pairs, a
// comparison sort gives the same order.
void sortByBody(const std::vector<BodyPair>& found, std::size_t n, std::vector<std::uint32_t>& ends,
                std::vector<BodyPair>& pairs) {
  if (found.size() > std::numeric_limits<std::uint32_t>::max()) {
    pairs = found;
    return std::sort(pairs.begin(), pairs.end());
  }
  ends.assign(n + 1, 0);
  for (const BodyPair& p : found) ++ends[static_cast<std::size_t>(p.first) + 1];
  for (std::size_t i = 1; i <= n; ++i) ends[i] += ends[i - 1];
  pairs.resize(found.size());
  for (const BodyPair& p : found) pairs[ends[static_cast<std::size_t>(p.first)]++] = p;  // ends[i]: i's end
  auto bySecond = [](const BodyPair& a, const BodyPair& b) { return a.second < b.second; };
  std::size_t begin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(begin), pairs.begin() + static_cast<std::ptrdiff_t>(ends[i]),
              bySecond);  // the j of one i are distinct: any sort gives the one order
    begin = ends[i];
  }
}

double cellCap(double bodies) { return std::min(kCellsMax, std::max(kCellsFloor, kCellsPerBody * bodies)); }

// Unpadded cells along an axis. An extent that overflowed gets one cell: every body shares it, never wrong.
double cellsAlong(double extent, double cell) { return std::isfinite(extent) ? std::floor(extent / cell) + 1.0 : 1.0; }

// Cell width (m) at least `cellMin` (plus slack), enlarged until the cells with padding fit the cap; `cells`
// receives the unpadded count per axis.
double fitCell(double cellMin, const double extent[3], double bodies, double cells[3]) {
  double cell = cellMin * (1.0 + kCellSlack);
  const double widest = std::max({extent[0], extent[1], extent[2]});
  if (!(cell > 0.0)) cell = widest > 0.0 ? widest / std::cbrt(bodies) : 1.0;  // points, no margin: any cell works
  const double cap = cellCap(bodies);
  for (;;) {
    for (int a = 0; a < 3; ++a) cells[a] = cellsAlong(extent[a], cell);
    const double total = (cells[0] + 2.0) * (cells[1] + 2.0) * (cells[2] + 2.0);
    if (total <= cap) return cell;
    cell *= std::max(1.25, std::cbrt(total / cap));  // one cell per axis (27 ≤ cap) at the latest
  }
}

// Estimated cost of one large body's query: the rows and the bodies of the box of half-width `reach` (m).
double queryCost(double reach, double cell, const double cells[3], double occupancy) {
  double rows = 1.0, box = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double span = std::min(cells[a], 2.0 * reach / cell + 2.0);
    box *= span;
    rows *= a > 0 ? span : 1.0;
  }
  return rows + box * occupancy;
}

// The r_cut (the largest radius of some bin) that minimises the estimated cost of grid and large bodies.
double cheapestCut(const RadiusBins& h, const double extent[3], double finite, double margin) {
  double small = 0.0, rCut = 0.0, best = kInf, bestCut = 0.0;
  for (std::size_t cut = 0; cut < kBins; ++cut) {
    if (h.count[cut] == 0.0) continue;
    small += h.count[cut];
    rCut = std::max(rCut, h.largest[cut]);
    double cells[3];
    const double cell = fitCell(2.0 * rCut + margin, extent, finite, cells);
    const double occupancy = small / (cells[0] * cells[1] * cells[2]);
    double cost = small * (kCostPerBody + kCellsScanned * occupancy) + 0.5 * (finite - small) * (finite - small);
    for (std::size_t bin = cut + 1; bin < kBins; ++bin) {
      cost += h.count[bin] * queryCost(h.largest[bin] + rCut + margin, cell, cells, occupancy);
    }
    if (cost < best) {
      best = cost;
      bestCut = rCut;
    }
  }
  return bestCut;
}
}  // namespace

void UniformGrid::findPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                            double margin, std::vector<BodyPair>& pairs) {
  PBA_ASSERT(std::isfinite(margin) && margin >= 0.0);
  PBA_ASSERT(n <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()));
  // Without kept pairs (skin_ = 0), keptPairs_ holds nothing to keep: its buffer is the search's scratch.
  if (!keptPairsHold(x, y, z, r, n, margin) && !keepPairs(x, y, z, r, n, margin, pairs))
    return search(x, y, z, r, n, margin, keptPairs_, pairs);
  pairs.clear();
  pairs.reserve(keptPairs_.size());       // a subset of them: it never grows while filling, so no copy is left behind
  for (const BodyPair& p : keptPairs_) {  // F29's exact test, with the operands a fresh search uses
    const auto i = static_cast<std::size_t>(p.first), j = static_cast<std::size_t>(p.second);
    if (withinReach(x[i] - x[j], y[i] - y[j], z[i] - z[j], r[i], r[j], margin)) pairs.push_back(p);
  }
}

bool UniformGrid::keptPairsHold(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                                double margin) const {
  if (!(skin_ > 0.0) || n != slots_.size() + large_.size() || margin != keptMargin_) return false;
  // A pair within reach now was within reach + 2 · the largest move at the search: inside the skin.
  const double moveMax = kMoveShare * skin_, moveMax2 = moveMax * moveMax;
  auto held = [&](const Slot& then, std::size_t k) {
    const double dx = x[k] - then.x, dy = y[k] - then.y, dz = z[k] - then.z;
    return r[k] == then.r && (dx * dx + dy * dy) + dz * dz <= moveMax2;  // NaN fails
  };
  for (std::size_t l = 0; l < slots_.size(); ++l)
    if (!held(slots_[l], static_cast<std::size_t>(slotBody_[l]))) return false;
  for (std::size_t t = 0; t < large_.size(); ++t)
    if (!held(keptLarge_[t], static_cast<std::size_t>(large_[t]))) return false;
  return true;
}

bool UniformGrid::keepPairs(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                            double margin, std::vector<BodyPair>& scratch) {
  skin_ = 0.0;
  double rSum = 0.0, far = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(std::isfinite(x[k]) && std::isfinite(y[k]) && std::isfinite(z[k]) && std::isfinite(r[k]))) return false;
    rSum += r[k];
    far = std::max({far, std::abs(x[k]), std::abs(y[k]), std::abs(z[k]), r[k]});
  }
  const double skin = n > 0 ? kSkinShare * rSum / static_cast<double>(n) : 0.0;
  // The skin must dwarf the rounding of the distances (far · 2⁻⁵³), so that the move bound decides, not rounding.
  if (!(skin > kSkinOverRounding * far * std::numeric_limits<double>::epsilon()) || n < 2) return false;
  search(x, y, z, r, n, margin + skin, scratch, keptPairs_);  // every body finite: each is in slots_ or large_
  keptLarge_.clear();
  for (const std::int32_t i : large_) keptLarge_.push_back({x[i], y[i], z[i], r[i]});
  keptMargin_ = margin;
  skin_ = skin;
  return true;
}

// The pairs are found into the buffer of `scratch` (held in found_ meanwhile), whose contents the caller no longer
// needs, so that the grid keeps no list of pairs of its own for this.
void UniformGrid::search(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                         double margin, std::vector<BodyPair>& scratch, std::vector<BodyPair>& pairs) {
  found_.swap(scratch);
  found_.clear();
  const Bounds b = measure(x, y, z, r, n);
  const double rCut = chooseRadiusCut(r, n, b, margin);
  layOut(b, 2.0 * rCut + margin);  // F29: a cell spans the largest reach between two grid bodies
  build(x, y, z, r, n, rCut);
  scanCells(margin);
  queryLarge(x, y, z, r, rCut, margin);
  testListAgainstAll(x, y, z, r, n, margin, outliers_, found_);
  sortByBody(found_, n, ends_, pairs);
  found_.swap(scratch);
}

UniformGrid::Bounds UniformGrid::measure(const double* x, const double* y, const double* z, const double* r,
                                         std::size_t n) {
  Bounds b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = kInf;
    b.hi[a] = -kInf;
  }
  key_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    PBA_ASSERT(!(r[k] < 0.0));
    const bool finite = std::isfinite(x[k]) && std::isfinite(y[k]) && std::isfinite(z[k]) && std::isfinite(r[k]);
    key_[k] = finite ? 0 : kLarge;
    if (!finite) continue;
    ++b.finite;
    b.lo[0] = std::min(b.lo[0], x[k]);
    b.hi[0] = std::max(b.hi[0], x[k]);
    b.lo[1] = std::min(b.lo[1], y[k]);
    b.hi[1] = std::max(b.hi[1], y[k]);
    b.lo[2] = std::min(b.lo[2], z[k]);
    b.hi[2] = std::max(b.hi[2], z[k]);
    b.rMax = std::max(b.rMax, r[k]);
    b.rSum += r[k];
  }
  if (b.finite == 0) {  // only non-finite bodies: a minimal grid, everything is an outlier
    std::fill(b.lo, b.lo + 3, 0.0);
    std::fill(b.hi, b.hi + 3, 0.0);
  }
  return b;
}

// Picks r_cut by the cost estimate: one huge sphere goes to the large list, a spread of similar sizes does not.
double UniformGrid::chooseRadiusCut(const double* r, std::size_t n, const Bounds& b, double margin) const {
  if (b.finite == 0 || b.rMax <= kUniformSizes * b.rSum / static_cast<double>(b.finite)) return b.rMax;
  RadiusBins h;
  for (std::size_t k = 0; k < n; ++k) {
    if (key_[k] == kLarge) continue;
    const int e = r[k] > 0.0 ? std::clamp(std::ilogb(r[k]), -kExponents, kExponents) + kExponents + 1 : 0;
    h.count[static_cast<std::size_t>(e)] += 1.0;
    h.largest[static_cast<std::size_t>(e)] = std::max(h.largest[static_cast<std::size_t>(e)], r[k]);
  }
  const double extent[3] = {b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
  return cheapestCut(h, extent, static_cast<double>(b.finite), margin);
}

void UniformGrid::layOut(const Bounds& b, double cellMin) {
  const double extent[3] = {b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
  double cells[3];
  invCell_ = 1.0 / fitCell(cellMin, extent, static_cast<double>(b.finite), cells);
  for (int a = 0; a < 3; ++a) {
    origin_[a] = b.lo[a];
    lastCell_[a] = cells[a] - 1.0;
    dims_[a] = static_cast<std::int64_t>(cells[a]) + 2;
  }
}

std::int64_t UniformGrid::coordinate(double v, int axis) const {
  // Rounding is monotone, so clamping to the grid keeps neighbours adjacent; NaN (∞·0) clamps to 0.
  double u = (v - origin_[axis]) * invCell_;
  if (!(u >= 0.0)) u = 0.0;
  if (u > lastCell_[axis]) u = lastCell_[axis];
  return static_cast<std::int64_t>(u) + 1;
}

std::uint32_t UniformGrid::cellOf(double x, double y, double z) const {
  return static_cast<std::uint32_t>((coordinate(z, 2) * dims_[1] + coordinate(y, 1)) * dims_[0] + coordinate(x, 0));
}

// Counting sort: count bodies per cell, running totals give each cell's end, and filling backwards turns every
// end into the cell's start, with the bodies of a cell in ascending index order.
void UniformGrid::build(const double* x, const double* y, const double* z, const double* r, std::size_t n,
                        double rCut) {
  const auto cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  cellStart_.assign(cells + 1, 0);
  large_.clear();
  outliers_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (key_[k] == kLarge || r[k] > rCut) {
      (key_[k] == kLarge ? outliers_ : large_).push_back(static_cast<std::int32_t>(k));
      key_[k] = kLarge;
      continue;
    }
    key_[k] = cellOf(x[k], y[k], z[k]);
    ++cellStart_[key_[k]];
  }
  for (std::size_t c = 1; c < cells; ++c) cellStart_[c] += cellStart_[c - 1];
  const auto m = static_cast<std::uint32_t>(n - large_.size() - outliers_.size());
  cellStart_[cells] = m;
  slots_.resize(m);
  slotBody_.resize(m);
  for (std::size_t k = n; k-- > 0;) {
    if (key_[k] == kLarge) continue;
    const std::uint32_t slot = --cellStart_[key_[k]];
    slots_[slot] = {x[k], y[k], z[k], r[k]};
    slotBody_[slot] = static_cast<std::int32_t>(k);
  }
}

// F29: a pair lies in the same or adjacent cells. Each cell looks at the rest of itself and +x (one contiguous
// run of slots), then at the rows (dy, dz) = (+1, 0), (−1, +1), (0, +1), (+1, +1), each three cells along x.
void UniformGrid::scanCells(double margin) {
  const std::int64_t row = dims_[0], plane = dims_[0] * dims_[1];
  const std::int64_t rows[4] = {row, plane - row, plane, plane + row};
  const std::uint32_t* start = cellStart_.data();
  std::size_t count = 0;
  for (std::int64_t c = plane; c < plane * (dims_[2] - 1); ++c) {
    if (start[c] == start[c + 1]) continue;  // empty, and every padding cell
    std::uint32_t begin[5], end[5];
    end[0] = start[c + 2];
    for (int q = 0; q < 4; ++q) {
      begin[q + 1] = start[c + rows[q] - 1];
      end[q + 1] = start[c + rows[q] + 2];
    }
    for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
      begin[0] = k + 1;
      count = testRanges(k, begin, end, margin, count);
    }
  }
  found_.resize(count);
}

// Tests slot k against the five runs of slots. Every candidate is written and only the ones that pass are
// kept (count advances), so the exact test's outcome never costs a mispredicted branch.
std::size_t UniformGrid::testRanges(std::uint32_t k, const std::uint32_t* begin, const std::uint32_t* end,
                                    double margin, std::size_t count) {
  std::size_t need = count;
  for (int q = 0; q < 5; ++q) need += end[q] - begin[q];
  // A quarter more each time: the buffer's capacity still doubles, but only what is resized is written (resident).
  if (need > found_.size()) found_.resize(std::max(need, found_.size() + found_.size() / 4));
  BodyPair* out = found_.data();
  const Slot a = slots_[k];
  const std::int32_t i = slotBody_[k];
  for (int q = 0; q < 5; ++q) {
    const std::uint32_t stop = end[q];
    for (std::uint32_t l = begin[q]; l < stop; ++l) {
      const Slot& b = slots_[l];
      const std::int32_t j = slotBody_[l];
      const std::int64_t d = std::int64_t{i} - j;  // min and max without a branch: the order of i, j is random
      const std::int64_t lower = j + (d & -std::int64_t{d < 0});
      out[count] = BodyPair(static_cast<std::int32_t>(lower), static_cast<std::int32_t>(i + (j - lower)));
      count += withinReach(a.x - b.x, a.y - b.y, a.z - b.z, a.r, b.r, margin) ? 1 : 0;
    }
  }
  return count;
}

// F29 for the large bodies: each scans the grid rows that its reach r + r_cut + margin overlaps (widened so that
// rounding never shortens it), then meets the large bodies after it one by one.
void UniformGrid::queryLarge(const double* x, const double* y, const double* z, const double* r, double rCut,
                             double margin) {
  const std::uint32_t* start = cellStart_.data();
  for (std::size_t t = 0; t < large_.size(); ++t) {
    const std::int32_t i = large_[t];
    const double p[3] = {x[i], y[i], z[i]};
    const double far = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    const double e = (r[i] + rCut + margin) * (1.0 + kReachWiden) + kReachWiden * far;
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = coordinate(p[a] - e, a);
      hi[a] = coordinate(p[a] + e, a);
    }
    for (std::int64_t cz = lo[2]; cz <= hi[2]; ++cz) {
      for (std::int64_t cy = lo[1]; cy <= hi[1]; ++cy) {
        const std::int64_t row = (cz * dims_[1] + cy) * dims_[0];
        for (std::uint32_t l = start[row + lo[0]]; l < start[row + hi[0] + 1]; ++l) {
          const Slot& b = slots_[l];
          if (!withinReach(p[0] - b.x, p[1] - b.y, p[2] - b.z, r[i], b.r, margin)) continue;
          const std::int32_t j = slotBody_[l];
          found_.push_back(i < j ? BodyPair(i, j) : BodyPair(j, i));
        }
      }
    }
    for (std::size_t u = t + 1; u < large_.size(); ++u) {
      const std::int32_t j = large_[u];
      if (withinReach(p[0] - x[j], p[1] - y[j], p[2] - z[j], r[i], r[j], margin)) found_.emplace_back(i, j);
    }
  }
}

std::size_t UniformGrid::memoryBytes() const {
  return (key_.capacity() + cellStart_.capacity()) * sizeof(std::uint32_t) + slots_.capacity() * sizeof(Slot) +
         (slotBody_.capacity() + large_.capacity() + outliers_.capacity()) * sizeof(std::int32_t) +
         (found_.capacity() + keptPairs_.capacity()) * sizeof(BodyPair) + ends_.capacity() * sizeof(std::uint32_t) +
         keptLarge_.capacity() * sizeof(Slot);
}

}  // namespace pba
