// SPDX-License-Identifier: MIT
// The names of a scene's objects (bodies, planes, static spheres, triangles share one namespace) and the fields
// that refer to them: an object, a body, a pair of objects.
#include "crosscheck/scene/loader_fields.h"

#include <algorithm>

namespace pba::crosscheck::detail {

void ObjectNames::claim(const TableReader& r, const std::string& name, const std::string& kind) {
  const auto [found, added] = objects_.emplace(name, Entry{r.prefix(), kind});
  if (!added) r.report("name", "duplicate name '" + name + "' (already used by " + found->second.owner + ")");
}

const ObjectNames::Entry* ObjectNames::find(const std::string& name) const {
  const auto found = objects_.find(name);
  return found == objects_.end() ? nullptr : &found->second;
}

bool ObjectNames::isBody(const std::string& name) const {
  const Entry* e = find(name);
  return e && e->kind == "body";
}

std::vector<std::string> ObjectNames::all() const {
  std::vector<std::string> out;
  for (const auto& entry : objects_) out.push_back(entry.first);
  return out;
}

std::vector<std::string> ObjectNames::bodies() const {
  std::vector<std::string> out;
  for (const auto& entry : objects_)
    if (entry.second.kind == "body") out.push_back(entry.first);
  return out;
}

bool checkObject(const TableReader& r, std::string_view key, std::size_t i, const std::string& name,
                 const ObjectNames& names) {
  if (names.find(name)) return true;
  const std::vector<std::string> all = names.all();
  std::string hint = suggest(name, all);
  if (hint.empty()) hint = all.empty() ? " (the scene has no objects)" : " (objects: " + joinNames(all) + ")";
  r.problems().add(r.posOfElement(key, i), r.keyOf(key) + "[" + std::to_string(i) + "]",
                   "unknown object '" + name + "'" + hint);
  return false;
}

bool checkBody(const TableReader& r, std::string_view key, const std::string& name, const ObjectNames& names) {
  if (names.isBody(name)) return true;
  if (const ObjectNames::Entry* e = names.find(name)) {
    r.report(key, "'" + name + "' is a " + e->kind + " (" + e->owner + "), not a body");
    return false;
  }
  const std::vector<std::string> bodies = names.bodies();
  std::string hint = suggest(name, bodies);
  if (hint.empty()) hint = bodies.empty() ? " (the scene has no bodies)" : " (bodies: " + joinNames(bodies) + ")";
  r.report(key, "unknown body '" + name + "'" + hint);
  return false;
}

std::optional<PairKey> readObjectPair(const TableReader& r, std::string_view key, const ObjectNames& names) {
  const std::optional<std::vector<std::string>> v = r.strings(key, true, false);
  if (!v) return std::nullopt;
  if (v->size() != 2) {
    r.report(key, "expected 2 object names, found " + std::to_string(v->size()));
    return std::nullopt;
  }
  const bool first = checkObject(r, key, 0, (*v)[0], names);
  const bool second = checkObject(r, key, 1, (*v)[1], names);
  if (!first || !second) return std::nullopt;
  const std::string &a = (*v)[0], &b = (*v)[1];
  if (a == b) {
    r.report(key, "names '" + a + "' twice; a pair needs two different objects");
    return std::nullopt;
  }
  if (!names.isBody(a) && !names.isBody(b)) {
    r.report(key, "both are static: they never collide ('" + a + "' is a " + names.find(a)->kind + ", '" + b + "' a " +
                      names.find(b)->kind + ")");
    return std::nullopt;
  }
  return std::minmax(a, b);
}

}  // namespace pba::crosscheck::detail
