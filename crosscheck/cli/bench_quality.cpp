// SPDX-License-Identifier: MIT
// The benchmark's quality measures (docs/bench.md): one function for every engine, an exact neighbour search.
#include "crosscheck/cli/bench_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pba::crosscheck {
namespace {

bool isBox(const Body& b) { return b.shape == Shape::Box; }

// m: the radius of the circle (sphere) about the centre that holds the body.
double boundingRadius(const Body& b) { return isBox(b) ? 0.5 * b.size.norm() : b.radius; }

// The four corners of a 2D box.
std::array<Vec2, 4> corners(const Vec2& c, const Vec2& half, double angle) {
  const Eigen::Rotation2Dd turn(angle);
  std::array<Vec2, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k) out[k] = c + turn * Vec2(sx[k] * half.x(), sy[k] * half.y());
  return out;
}

// m: how deep body i lies behind plane p (0 if in front).
double planeDepth(const Body& b, const BodyState& s, const Plane& p) {
  const Vec3 n = p.normal.normalized();
  if (!isBox(b)) return std::max(0.0, b.radius - n.dot(s.position - p.point));
  double deepest = 0.0;
  for (const Vec2& c : corners(s.position.head<2>(), 0.5 * b.size, s.angle))
    deepest = std::max(deepest, -n.dot(Vec3(c.x(), c.y(), 0.0) - p.point));
  return deepest;
}

double pairDepth(const Body& a, const BodyState& sa, const Body& b, const BodyState& sb) {
  if (isBox(a) && isBox(b))
    return boxBoxDepth(sa.position.head<2>(), 0.5 * a.size, sa.angle, sb.position.head<2>(), 0.5 * b.size, sb.angle);
  return std::max(0.0, a.radius + b.radius - (sa.position - sb.position).norm());  // F13 with the sign turned
}

double kineticEnergy(const Body& b, const BodyState& s) {
  const double inertia = isBox(b) ? b.mass * b.size.squaredNorm() / 12.0 : 0.0;  // F19 for a box
  return 0.5 * b.mass * s.velocity.squaredNorm() + 0.5 * inertia * s.angularVelocity * s.angularVelocity;
}

double topOf(const Body& b, const BodyState& s, const Plane& floor) {
  const Vec3 n = floor.normal.normalized();
  if (!isBox(b)) return n.dot(s.position - floor.point) + b.radius;
  double top = -INFINITY;
  for (const Vec2& c : corners(s.position.head<2>(), 0.5 * b.size, s.angle))
    top = std::max(top, n.dot(Vec3(c.x(), c.y(), 0.0) - floor.point));
  return top;
}

// A cell of the neighbour grid, packed in 64 bits (21 bits per axis, offset so negative cells pack too).
std::uint64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k) {
  constexpr std::int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((i + kOffset) & kMask) << 42) |
         (static_cast<std::uint64_t>((j + kOffset) & kMask) << 21) | static_cast<std::uint64_t>((k + kOffset) & kMask);
}

// The deepest overlap between any two bodies: each body against every body of its own and the 26 neighbouring
// cells, the cells no smaller than the widest two bounding radii, so no overlapping pair is missed.
double deepestPairOverlap(const Scene& scene, const std::vector<BodyState>& state) {
  double widest = 0.0;
  for (const Body& b : scene.bodies) widest = std::max(widest, boundingRadius(b));
  if (!(widest > 0.0) || scene.bodies.size() < 2) return 0.0;
  const double cell = 2.0 * widest;
  auto cellOf = [&](const Vec3& x) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(x.x() / cell)),
                                       static_cast<std::int64_t>(std::floor(x.y() / cell)),
                                       static_cast<std::int64_t>(std::floor(x.z() / cell))};
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) {
    const auto c = cellOf(state[i].position);
    sorted[i] = {cellKey(c[0], c[1], c[2]), static_cast<std::uint32_t>(i)};
  }
  std::sort(sorted.begin(), sorted.end());
  double deepest = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const auto c = cellOf(state[i].position);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          const std::uint64_t key = cellKey(c[0] + di, c[1] + dj, c[2] + dk);
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key, std::uint32_t{0}));
          for (; it != sorted.end() && it->first == key; ++it) {
            const std::size_t j = it->second;
            if (j <= i) continue;  // each pair once
            deepest = std::max(deepest, pairDepth(scene.bodies[i], state[i], scene.bodies[j], state[j]));
          }
        }
  }
  return deepest;
}

}  // namespace

double boxBoxDepth(const Vec2& centerA, const Vec2& halfA, double angleA, const Vec2& centerB, const Vec2& halfB,
                   double angleB) {
  // F24 (SAT): the boxes overlap iff their projections overlap on every face normal of either; the depth is the
  // least of those overlaps.
  const std::array<Vec2, 4> a = corners(centerA, halfA, angleA), b = corners(centerB, halfB, angleB);
  const Eigen::Rotation2Dd ra(angleA), rb(angleB);
  const std::array<Vec2, 4> axes = {ra * Vec2::UnitX(), ra * Vec2::UnitY(), rb * Vec2::UnitX(), rb * Vec2::UnitY()};
  double depth = INFINITY;
  for (const Vec2& axis : axes) {
    double loA = INFINITY, hiA = -INFINITY, loB = INFINITY, hiB = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      loA = std::min(loA, axis.dot(a[k])), hiA = std::max(hiA, axis.dot(a[k]));
      loB = std::min(loB, axis.dot(b[k])), hiB = std::max(hiB, axis.dot(b[k]));
    }
    depth = std::min(depth, std::min(hiA, hiB) - std::max(loA, loB));
    if (!(depth > 0.0)) return 0.0;
  }
  return depth;
}

PileQuality pileQuality(const Scene& scene, const std::vector<BodyState>& state) {
  PileQuality q;
  const std::size_t n = std::min(scene.bodies.size(), state.size());
  if (n == 0) return q;
  q.deepestOverlap = deepestPairOverlap(scene, state);
  double energy = 0.0, height = 0.0, top = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    for (const Plane& p : scene.planes) q.deepestOverlap = std::max(q.deepestOverlap, planeDepth(b, state[i], p));
    energy += kineticEnergy(b, state[i]);
    if (!scene.planes.empty()) {
      const Plane& floor = scene.planes.front();
      height += floor.normal.normalized().dot(state[i].position - floor.point);
      top = std::max(top, topOf(b, state[i], floor));
    }
  }
  q.kineticEnergyPerBody = energy / static_cast<double>(n);
  q.meanHeight = scene.planes.empty() ? NAN : height / static_cast<double>(n);
  q.topHeight = scene.planes.empty() ? NAN : top;
  return q;
}

}  // namespace pba::crosscheck
