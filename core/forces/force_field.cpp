// SPDX-License-Identifier: MIT
// F6–F9 summed per body on a whole state (force_field.h).
#include "core/forces/force_field.h"

#include "core/forces/forces.h"

namespace pba {
namespace {
std::size_t indexOf(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (scene.bodies[i].name == name) return i;
  PBA_ASSERT(false && "a force names a body the scene does not have");
  return 0;
}
}  // namespace

void ForceField::load(const Scene& scene, FormulaVariant variant) {
  gravity_ = scene.gravity;
  variant_ = variant;
  damping_.clear();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) damping_.push_back(scene.dampingOf(i));
  springs_.clear();
  for (const Spring& s : scene.springs) {
    SpringLink link;
    link.anchored = s.anchored();
    link.anchor = s.anchor;
    link.k = s.k;
    link.restLength = s.restLength;
    // x1 is the anchor (anchored) or the first body; x2 the other end.
    link.b = s.anchored() ? indexOf(scene, s.first) : indexOf(scene, s.second);
    link.a = s.anchored() ? link.b : indexOf(scene, s.first);
    springs_.push_back(link);
  }
  attractions_.clear();
  for (const Attraction& f : scene.attractions) {
    AttractionLink link;
    link.a = indexOf(scene, f.first);
    link.b = indexOf(scene, f.second);
    link.Gm1m2 = f.G * scene.bodies[link.a].mass * scene.bodies[link.b].mass;
    attractions_.push_back(link);
  }
}

void ForceField::evaluate(const std::vector<PointMass>& bodies, std::vector<Vec3>& forces) const {
  forces.resize(bodies.size());
  // F6 and F7 act on each body alone (the weight uses 1/invMass, as the integrators' F/m does).
  for (std::size_t i = 0; i < bodies.size(); ++i)
    forces[i] = weightForce(1.0 / bodies[i].invMass, gravity_) + dampingForce(damping_[i], bodies[i].velocity);
  // F8 and F9 come in equal and opposite pairs (Newton's third law): the anchor takes its share silently.
  for (const SpringLink& s : springs_) {
    const Vec3& x1 = s.anchored ? s.anchor : bodies[s.a].position;
    const Vec3 f = springForce(x1, bodies[s.b].position, s.k, s.restLength, variant_);
    forces[s.b] += f;
    if (!s.anchored) forces[s.a] -= f;
  }
  for (const AttractionLink& g : attractions_) {
    const Vec3 f = attractionForce(bodies[g.a].position, bodies[g.b].position, 1.0, 1.0, g.Gm1m2, variant_);
    forces[g.b] += f;
    forces[g.a] -= f;
  }
}

}  // namespace pba
