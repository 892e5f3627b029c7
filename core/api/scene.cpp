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

}  // namespace pba
