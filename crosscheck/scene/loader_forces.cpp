// SPDX-License-Identifier: MIT
// [[springs]] (F8) and [[attractions]] (F9): the bodies they join, their constants, every problem at its place.
#include "crosscheck/scene/loader_forces.h"

#include <algorithm>
#include <string>
#include <vector>

namespace pba::crosscheck::detail {

namespace {
const std::vector<std::string> kSpringKeys = {"bodies", "anchor", "k", "rest_length"};
const std::vector<std::string> kAttractionKeys = {"bodies", "G"};

const Body* findBody(const Scene& s, const std::string& name) {
  for (const Body& b : s.bodies)
    if (b.name == name) return &b;
  return nullptr;
}

/// The names in `bodies` (between minCount and 2 of them), each a particle or sphere, all different; every
/// problem is reported at its element. `what` names the force in messages ("a spring (F8)").
std::optional<std::vector<std::string>> readForceBodies(const TableReader& r, const Scene& s, const ObjectNames& names,
                                                        std::size_t minCount, const std::string& what) {
  const std::optional<std::vector<std::string>> v = r.strings("bodies", true, false);
  if (!v) return std::nullopt;
  if (v->size() < minCount || v->size() > 2) {
    const std::string want = minCount == 2 ? "2 body names" : "1 body name (with an anchor) or 2 body names";
    r.report("bodies", "expected " + want + ", found " + std::to_string(v->size()));
    return std::nullopt;
  }
  bool ok = true;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string& name = (*v)[i];
    const std::string element = r.keyOf("bodies") + "[" + std::to_string(i) + "]";
    const SourcePos at = r.posOfElement("bodies", i);
    if (!names.isBody(name)) {
      const ObjectNames::Entry* e = names.find(name);
      std::string hint = e ? " ('" + name + "' is a " + e->kind + ", " + e->owner + ")" : suggest(name, names.bodies());
      if (hint.empty()) hint = " (bodies: " + joinNames(names.bodies()) + ")";
      r.problems().add(at, element, (e ? "not a body" : "unknown body '" + name + "'") + hint);
      ok = false;
    } else if (const Body* b = findBody(s, name); b && isRigid2D(*b)) {
      r.problems().add(at, element, "'" + name + "' is a box or polygon; " + what + " acts on particles and spheres");
      ok = false;
    }
  }
  if (ok && v->size() == 2 && (*v)[0] == (*v)[1]) {
    r.report("bodies", "names '" + (*v)[0] + "' twice; " + what + " joins two different bodies");
    ok = false;
  }
  if (s.dimension != 3) {
    r.report("bodies", what + " acts in 3D scenes (particles and spheres); this scene has dimension = " +
                           std::to_string(s.dimension));
    ok = false;
  }
  return ok ? v : std::nullopt;
}
}  // namespace

void readSpring(const TableReader& r, Scene& s, const ObjectNames& names) {
  r.rejectUnknown(kSpringKeys);
  Spring spring;
  const std::optional<std::vector<std::string>> bodies = readForceBodies(r, s, names, 1, "a spring (F8)");
  const bool hasAnchor = r.find("anchor", false) != nullptr;
  if (bodies && bodies->size() == 1 && !hasAnchor)
    r.report("anchor", "missing required key: a spring on one body is tied to a fixed point, anchor = [x, y, z]");
  if (bodies && bodies->size() == 2 && hasAnchor)
    r.report("anchor", "a spring between two bodies has no anchor; remove it (or name one body in 'bodies')");
  if (bodies) {
    spring.first = (*bodies)[0];
    if (bodies->size() == 2) spring.second = (*bodies)[1];
  }
  if (auto v = r.vec3("anchor", false)) spring.anchor = *v;
  if (auto v = r.number("k", true, kPositive)) spring.k = *v;
  if (auto v = r.number("rest_length", true, kNonNegative)) spring.restLength = *v;
  s.springs.push_back(spring);
}

void readAttraction(const TableReader& r, Scene& s, const ObjectNames& names) {
  r.rejectUnknown(kAttractionKeys);
  Attraction a;
  if (const auto bodies = readForceBodies(r, s, names, 2, "an attraction (F9)")) {
    a.first = (*bodies)[0];
    a.second = (*bodies)[1];
    // A second entry for the same pair would double the pull without saying so.
    for (std::size_t i = 0; i < s.attractions.size(); ++i) {
      const Attraction& o = s.attractions[i];
      if (std::minmax(o.first, o.second) == std::minmax(a.first, a.second))
        r.report("bodies", "the pair ('" + a.first + "', '" + a.second + "') is already attracted in attractions[" +
                               std::to_string(i) + "]");
    }
  }
  if (auto v = r.number("G", true, kPositive)) a.G = *v;
  s.attractions.push_back(a);
}

}  // namespace pba::crosscheck::detail
