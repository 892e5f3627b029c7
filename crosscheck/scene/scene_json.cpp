// SPDX-License-Identifier: MIT
// The scene as JSON (see scene_json.h); docs/solver-protocol.md documents every key in the order written here.
#include "crosscheck/scene/scene_json.h"

#include <map>
#include <string>
#include <utility>

#include "core/engine/rigid_world.h"
#include "crosscheck/scene/json_writer.h"
#include "crosscheck/scene/loader.h"

namespace pba::crosscheck {
namespace {

void writeVec3(JsonWriter& w, const Vec3& v) { w.numbers(v.data(), 3); }
void writeVec2(JsonWriter& w, const Vec2& v) { w.numbers(v.data(), 2); }

void writeNames(JsonWriter& w, const std::string& first, const std::string& second) {
  w.beginArray(true);
  w.value(first);
  if (!second.empty()) w.value(second);
  w.endArray();
}

/// The forces at points of a box or polygon (F18) on body `name`, in the scene's order.
void writePointForces(JsonWriter& w, const Scene& scene, const std::string& name) {
  w.key("point_forces").beginArray();
  for (const PointForce& f : scene.pointForces) {
    if (f.body != name) continue;
    w.beginObject(true);
    writeVec2(w.key("force"), f.force);
    writeVec2(w.key("point"), f.point);
    w.key("frame").value(frameKeyword(f.frame));
    w.key("until").value(f.until);
    w.endObject();
  }
  w.endArray();
}

/// A body's shape: the radius of a sphere or particle; the size and outline of a box; a polygon's outline (body frame,
/// counter-clockwise, centred on its area centroid, as core uses them).
void writeShape(JsonWriter& w, const Body& b) {
  w.key("shape").value(shapeKeyword(b.shape));
  if (!isRigid2D(b)) {
    w.key("radius").value(b.radius);
    return;
  }
  if (b.shape == Shape::Box) writeVec2(w.key("size"), b.size);
  w.key("vertices").beginArray(true);
  for (const Vec2& v : outline(b)) writeVec2(w, v);
  w.endArray();
}

void writeBody(JsonWriter& w, const Scene& scene, std::size_t i) {
  const Body& b = scene.bodies[i];
  const bool turns = isRigid2D(b);  // spheres and particles do not turn: no inertia, angle or point forces
  w.beginObject();
  w.key("index").value(static_cast<long long>(i));
  w.key("name").value(b.name);
  writeShape(w, b);
  w.key("mass").value(b.mass);
  if (turns) w.key("inertia").value(RigidWorld::inertiaAboutG(b));
  writeVec3(w.key("position"), b.position);
  writeVec3(w.key("velocity"), b.velocity);
  if (turns) {
    w.key("angle").value(b.angle);
    w.key("angular_velocity").value(b.angularVelocity);
  }
  w.key("damping").value(scene.dampingOf(i));
  if (turns) writePointForces(w, scene, b.name);
  w.endObject();
}

void writeStatics(JsonWriter& w, const Scene& scene) {
  w.key("planes").beginArray();
  for (const Plane& p : scene.planes) {
    w.beginObject(true);
    w.key("name").value(p.name);
    writeVec3(w.key("point"), p.point);
    writeVec3(w.key("normal"), p.normal);
    w.endObject();
  }
  w.endArray();
  w.key("static_spheres").beginArray();
  for (const StaticSphere& s : scene.staticSpheres) {
    w.beginObject(true);
    w.key("name").value(s.name);
    writeVec3(w.key("center"), s.center);
    w.key("radius").value(s.radius);
    w.endObject();
  }
  w.endArray();
  w.key("triangles").beginArray();
  for (const Triangle& t : scene.triangles) {
    w.beginObject(true);
    w.key("name").value(t.name);
    w.key("vertices").beginArray(true);
    for (const Vec3* v : {&t.a, &t.b, &t.c}) writeVec3(w, *v);
    w.endArray();
    writeVec3(w.key("normal"), t.normal());
    w.endObject();
  }
  w.endArray();
}

void writePairForces(JsonWriter& w, const Scene& scene) {
  w.key("springs").beginArray();
  for (const Spring& s : scene.springs) {
    w.beginObject(true);
    writeNames(w.key("bodies"), s.first, s.second);
    if (s.anchored()) writeVec3(w.key("anchor"), s.anchor);
    w.key("k").value(s.k);
    w.key("rest_length").value(s.restLength);
    w.endObject();
  }
  w.endArray();
  w.key("attractions").beginArray();
  for (const Attraction& a : scene.attractions) {
    w.beginObject(true);
    writeNames(w.key("bodies"), a.first, a.second);
    w.key("G").value(a.G);
    w.endObject();
  }
  w.endArray();
}

/// The scene's [[materials]] entries by pair of names (the smaller name first): a lookup per pair in log time, where
/// Scene::material searches them all.
class MaterialIndex {
 public:
  explicit MaterialIndex(const Scene& scene) : default_(scene.defaultMaterial) {
    for (const Material& m : scene.materials) byPair_.emplace(key(m.first, m.second), &m);
  }
  /// The material of the pair (a, b) and whether it is the default.
  const Material& of(const std::string& a, const std::string& b, bool& isDefault) const {
    const auto found = byPair_.find(key(a, b));
    isDefault = found == byPair_.end();
    return isDefault ? default_ : *found->second;
  }

 private:
  static std::pair<std::string, std::string> key(const std::string& a, const std::string& b) {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  }
  const Material& default_;
  std::map<std::pair<std::string, std::string>, const Material*> byPair_;
};

void writeContact(JsonWriter& w, const MaterialIndex& materials, const std::string& body, const std::string& other,
                  const char* kind) {
  bool isDefault = false;
  const Material& m = materials.of(body, other, isDefault);
  w.beginObject(true);
  w.key("body").value(body);
  w.key("other").value(other);
  w.key("other_kind").value(kind);
  w.key("restitution").value(m.restitution);
  w.key("friction").value(m.friction);
  w.key("from").value(isDefault ? "default_material" : "materials");
  w.endObject();
}

/// Every pair that can touch, in the order core resolves the touching ones within a pass (F16): the body pairs
/// (i, j), i < j, by i then j (two particles never meet); then each body against the planes, the static spheres
/// and the triangles.
void writeContacts(JsonWriter& w, const Scene& scene) {
  PBA_ASSERT(contactCount(scene) <= kMaxSceneJsonContacts);  // the command refuses a larger scene as bad input
  const std::vector<Body>& bodies = scene.bodies;
  const MaterialIndex materials(scene);
  w.key("contacts").beginArray();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    for (std::size_t j = i + 1; j < bodies.size(); ++j)
      if (bodies[i].shape != Shape::Particle || bodies[j].shape != Shape::Particle)
        writeContact(w, materials, bodies[i].name, bodies[j].name, "body");
  for (const Body& b : bodies) {
    for (const Plane& p : scene.planes) writeContact(w, materials, b.name, p.name, "plane");
    for (const StaticSphere& s : scene.staticSpheres) writeContact(w, materials, b.name, s.name, "static_sphere");
    for (const Triangle& t : scene.triangles) writeContact(w, materials, b.name, t.name, "triangle");
  }
  w.endArray();
}

void writeSettings(JsonWriter& w, const Scene& scene) {
  w.key("solver").beginObject(true);
  w.key("collision_passes").value(scene.core.collisionPasses);
  w.key("broad_phase").value(broadPhaseKeyword(scene.core.broadPhase));
  w.endObject();
  w.key("default_material").beginObject(true);
  w.key("restitution").value(scene.defaultMaterial.restitution);
  w.key("friction").value(scene.defaultMaterial.friction);
  w.endObject();
}

}  // namespace

std::size_t contactCount(const Scene& scene) {
  const std::size_t n = scene.bodies.size();
  std::size_t particles = 0;
  for (const Body& b : scene.bodies) particles += b.shape == Shape::Particle;
  const std::size_t statics = scene.planes.size() + scene.staticSpheres.size() + scene.triangles.size();
  return n * (n - 1) / 2 - particles * (particles - 1) / 2 + n * statics;  // two particles never meet (0 for 0)
}

void requireSceneJsonSize(const SceneFile& file) {
  const std::size_t pairs = contactCount(file.scene);
  if (pairs > kMaxSceneJsonContacts)
    throw InputError({file.path + ":1:1: bodies: '" + file.scene.name + "' has " + std::to_string(pairs) +
                      " pairs that can touch, more than the " + std::to_string(kMaxSceneJsonContacts) +
                      " that 'crosscheck scene --json' lists (one entry of contacts each, about 130 bytes)"});
}

void writeSceneJson(const Scene& scene, std::ostream& out) {
  JsonWriter w(out);
  w.beginObject();
  w.key("schema_version").value(kSceneSchemaVersion);
  w.key("name").value(scene.name);
  w.key("title").value(scene.title);
  w.key("note").value(scene.note);
  w.key("dimension").value(scene.dimension);
  writeVec3(w.key("gravity"), scene.gravity);
  w.key("dt").value(scene.timeStep);
  w.key("duration").value(scene.duration());
  w.key("step_count").value(scene.stepCount);
  w.key("sample_every").value(scene.sampleEvery);
  writeSettings(w, scene);
  w.key("bodies").beginArray();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) writeBody(w, scene, i);
  w.endArray();
  writeStatics(w, scene);
  writePairForces(w, scene);
  writeContacts(w, scene);
  w.endObject();
  w.finish();
}

}  // namespace pba::crosscheck
