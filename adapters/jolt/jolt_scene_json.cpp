// SPDX-License-Identifier: MIT
// The scene JSON of docs/solver-protocol.md for solve.mjs (the keys it reads, spelled as the protocol spells them).
#include "adapters/jolt/jolt_scene_json.h"

#include <nlohmann/json.hpp>

#include "adapters/profile.h"

namespace pba::adapters {
namespace {
using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }

const char* shapeName(Shape s) {
  switch (s) {
    case Shape::Particle: return "particle";
    case Shape::Sphere: return "sphere";
    case Shape::Box: return "box";
    case Shape::Polygon: return "polygon";
  }
  return "sphere";
}

json pointForces(const Scene& s, const Body& b) {
  json out = json::array();
  for (const PointForce& f : s.pointForces)
    if (f.body == b.name)
      out.push_back({{"force", vec(f.force)},
                     {"point", vec(f.point)},
                     {"frame", f.frame == ForceFrame::Body ? "body" : "world"},
                     {"until", f.until}});
  return out;
}

json bodies(const Scene& s) {
  json out = json::array();
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    json j = {{"index", i},
              {"name", b.name},
              {"shape", shapeName(b.shape)},
              {"mass", b.mass},
              {"position", vec(b.position)},
              {"velocity", vec(b.velocity)},
              {"damping", s.dampingOf(i)}};
    if (isRigid2D(b)) {
      j["size"] = vec(b.size);
      j["inertia"] = b.mass * (b.size.x() * b.size.x() + b.size.y() * b.size.y()) / 12.0;  // F19, a box
      j["angle"] = b.angle;
      j["angular_velocity"] = b.angularVelocity;
      j["point_forces"] = pointForces(s, b);
    } else {
      j["radius"] = isParticle(b) ? 0.0 : b.radius;
    }
    out.push_back(std::move(j));
  }
  return out;
}

json statics(const Scene& s, json& scene) {
  scene["planes"] = json::array();
  for (const Plane& p : s.planes)
    scene["planes"].push_back({{"name", p.name}, {"point", vec(p.point)}, {"normal", vec(p.normal.normalized())}});
  scene["static_spheres"] = json::array();
  for (const StaticSphere& q : s.staticSpheres)
    scene["static_spheres"].push_back({{"name", q.name}, {"center", vec(q.center)}, {"radius", q.radius}});
  scene["triangles"] = json::array();
  for (const Triangle& t : s.triangles)
    scene["triangles"].push_back(
        {{"name", t.name}, {"vertices", json::array({vec(t.a), vec(t.b), vec(t.c)})}, {"normal", vec(t.normal())}});
  return scene;
}

void forces(const Scene& s, json& scene) {
  scene["springs"] = json::array();
  for (const Spring& k : s.springs) {
    json j = {{"k", k.k}, {"rest_length", k.restLength}};
    j["bodies"] = k.anchored() ? json::array({k.first}) : json::array({k.first, k.second});
    if (k.anchored()) j["anchor"] = vec(k.anchor);
    scene["springs"].push_back(std::move(j));
  }
  scene["attractions"] = json::array();
  for (const Attraction& a : s.attractions)
    scene["attractions"].push_back({{"bodies", json::array({a.first, a.second})}, {"G", a.G}});
}

// The scene's [[materials]] entries in order (solve.mjs keeps the first of a pair, as Scene::material does).
json contacts(const Scene& s) {
  json out = json::array();
  for (const Material& m : s.materials)
    out.push_back({{"body", m.first}, {"other", m.second}, {"restitution", m.restitution}, {"friction", m.friction}});
  return out;
}

}  // namespace

std::string joltSceneJson(const Scene& s) {
  json scene = {
      {"schema_version", 1},
      {"name", s.name},
      {"dimension", s.dimension},
      {"gravity", vec(s.gravity)},
      {"dt", s.timeStep},
      {"step_count", s.stepCount},
      {"solver", {{"collision_passes", s.core.collisionPasses}}},
      {"default_material", {{"restitution", s.defaultMaterial.restitution}, {"friction", s.defaultMaterial.friction}}}};
  scene["bodies"] = bodies(s);
  statics(s, scene);
  forces(s, scene);
  scene["contacts"] = contacts(s);
  return scene.dump();
}

}  // namespace pba::adapters
