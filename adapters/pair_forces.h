// SPDX-License-Identifier: MIT
// Springs (F8) and attractions (F9) for the engine adapters, as external forces computed from the positions at the
// start of each step: the way F7 is applied (docs/findings.md "F = -k·v course-style", §7.10).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/api/scene.h"

namespace pba::adapters {

/// The corrected F8 and F9 of a scene. Written again here rather than taken from core/forces: an adapter sees the
/// Scene only (STYLE.md), and a second, independent copy of the formulas is itself part of the cross-check.
class PairForces {
 public:
  explicit PairForces(const Scene& s) {
    for (const Spring& sp : s.springs)
      links_.push_back({sp.anchored() ? npos : index(s, sp.first), index(s, sp.anchored() ? sp.first : sp.second),
                        sp.anchor, sp.k, sp.restLength, 0.0});
    for (const Attraction& a : s.attractions) {
      const std::size_t i = index(s, a.first), j = index(s, a.second);
      links_.push_back({i, j, Vec3::Zero(), 0.0, 0.0, a.G * s.bodies[i].mass * s.bodies[j].mass});
    }
    count_ = s.bodies.size();
  }
  bool empty() const { return links_.empty(); }
  /// Force on each body (scene order) at positions x, N.
  std::vector<Vec3> at(const std::vector<Vec3>& x) const {
    std::vector<Vec3> f(count_, Vec3::Zero());
    for (const Link& l : links_) {
      const Vec3 d = x[l.b] - (l.a == npos ? l.anchor : x[l.a]);  // from x1 to x2
      const double r = d.norm();
      if (!(r > 0.0)) continue;
      // F8: -k (r - l) d/r on x2; F9: -G m1 m2 d/r³ on x2. Each end gets the opposite force.
      const Vec3 onB = l.Gm1m2 > 0.0 ? Vec3((-l.Gm1m2 / (r * r * r)) * d) : Vec3((-l.k * (r - l.rest) / r) * d);
      f[l.b] += onB;
      if (l.a != npos) f[l.a] -= onB;
    }
    return f;
  }

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);  // an anchor, not a body
  struct Link {
    std::size_t a, b;  // x1 (npos: the anchor) and x2
    Vec3 anchor;
    double k, rest, Gm1m2;  // a spring has k > 0, an attraction G m1 m2 > 0
  };
  static std::size_t index(const Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
      if (s.bodies[i].name == name) return i;
    return npos;
  }
  std::vector<Link> links_;
  std::size_t count_ = 0;
};

}  // namespace pba::adapters
