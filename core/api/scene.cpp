// SPDX-License-Identifier: MIT
// Scene lookups shared by every engine: pair materials and F7 coefficients.
#include "core/api/scene.h"

namespace pba {

const Material& Scene::material(const std::string& a, const std::string& b) const {
  for (const Material& m : materials) {
    if ((m.first == a && m.second == b) || (m.first == b && m.second == a)) return m;
  }
  return defaultMaterial;
}

double Scene::dampingOf(std::size_t i) const {
  double k = 0.0;
  for (const LinearDamping& d : dampings) {
    if (d.body == bodies.at(i).name) k += d.k;
  }
  return k;
}

std::vector<Vec2> outline(const Body& b) {
  if (b.shape == Shape::Polygon) return b.vertices;
  if (b.shape != Shape::Box) return {};
  const double hx = 0.5 * b.size.x(), hy = 0.5 * b.size.y();
  return {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)};
}

bool Scene::hasRigid2D() const {
  for (const Body& b : bodies)
    if (isRigid2D(b)) return true;
  return false;
}

bool mistakeAppliesToRigid(Mistake m) {
  // F11's tangential part, F12/F15's factor and the radius have no rigid-body counterpart: core pushes a box out of a
  // plane by its depth and F28 moves a pair by D (docs/formulas.md).
  return m != Mistake::None && m != Mistake::WholeVelocityRestitution && m != Mistake::DepthOnlyCorrection &&
         m != Mistake::IgnoreRadius;
}

bool mistakeAppliesToPoints(Mistake m) {
  // Particles and spheres do not turn: no inertia, no angular update.
  return m != Mistake::None && m != Mistake::AngularUpdateSign && m != Mistake::MissingInverseInertia &&
         m != Mistake::WrongInertia;
}

}  // namespace pba
