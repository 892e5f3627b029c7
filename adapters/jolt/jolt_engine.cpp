// SPDX-License-Identifier: MIT
// The Jolt engine: one node process per load() (the WebAssembly start costs tens of ms, once per run), its
// states read back as float64 and walked through by step() and state().
#include "adapters/jolt/jolt_engine.h"

#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "adapters/jolt/jolt_scene_json.h"
#include "adapters/jolt/node_process.h"

namespace pba::adapters {
namespace {

constexpr const char* kTextbookSettings =
    "Jolt Physics (npm jolt-physics 1.1.2, WebAssembly, float) as the textbook scene: Step(dt, 1 collision step), "
    "10 velocity and 2 position iterations, the pair's restitution set per contact by a contact listener, "
    "restitution at any speed (mMinVelocityForRestitution 0), speculative contact distance 1e-5 m, no body-pair "
    "contact cache, penetration slop 0, Baumgarte 1, no sleeping, friction 0, no damping but F7 as a force, linear "
    "velocity unclamped, boxes with convex radius 0 and EAllowedDOFs Plane2D";
constexpr const char* kDefaultsSettings =
    "Jolt as a user gets it: speculative contacts 0.02 m ahead, penetration slop 0.02 m, Baumgarte 0.2, no "
    "restitution under 1 m/s, restitution per body combined as max(e1, e2), friction 0.2 per body (sqrt of the "
    "product), sleeping on, linear and angular damping 0.05/s (or k/m for F7: v *= 1 - c dt), boxes with a 0.05 m "
    "convex radius, velocities clamped at 500 m/s";
constexpr int kValuesPerBody = 8;  // x, y, z, vx, vy, vz, angle, omega

class JoltEngine final : public pba::Engine {
 public:
  JoltEngine(EngineProfile profile, std::string name) : profile_(profile), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  bool supports(const Scene& scene, std::string* whyNot) const override {
    const std::string why = joltUnsupported(scene);
    if (whyNot && !why.empty()) *whyNot = why;
    return why.empty();
  }
  void load(const Scene& scene) override {
    std::string why;
    if (!supports(scene, &why)) throw std::invalid_argument(why);
    scene_ = scene;
    run(scene_);
    step_ = 0;
  }
  /// Past the scene's step_count (a test stepping on) the run is made again twice as long: Jolt is deterministic,
  /// so the states so far are the same.
  void step() override {
    if (step_ + 1 >= steps_) {
      const std::size_t at = step_;
      scene_.stepCount = 2 * scene_.stepCount + 1;
      run(scene_);
      step_ = at;
    }
    ++step_;
  }
  std::vector<BodyState> state() const override;
  std::string settings() const override {
    return profile_ == EngineProfile::Textbook ? kTextbookSettings : kDefaultsSettings;
  }

 private:
  void run(const Scene& scene);

  EngineProfile profile_;
  std::string name_;
  Scene scene_;
  std::vector<double> values_;  // kValuesPerBody per body per step, steps 0 .. step_count
  std::size_t bodies_ = 0, steps_ = 0, step_ = 0;
};

std::string tail(const std::string& text) { return text.size() > 800 ? "..." + text.substr(text.size() - 800) : text; }

// Runs solve.mjs on `scene` and keeps every state it printed.
void JoltEngine::run(const Scene& scene) {
  const std::vector<std::string> argv = {PBA_NODE_EXECUTABLE,
                                         "--disable-wasm-trap-handler",
                                         PBA_JOLT_SCRIPT,
                                         "--profile",
                                         profile_ == EngineProfile::Textbook ? "textbook" : "defaults",
                                         "--format",
                                         "binary"};
  const ProcessResult result = runProcess(argv, joltSceneJson(scene));
  if (result.exitCode != 0)
    throw std::runtime_error("solve.mjs " +
                             (result.signal ? "killed by signal " + std::to_string(result.signal)
                                            : "exited with code " + std::to_string(result.exitCode)) +
                             ": " + tail(result.errors));
  bodies_ = scene.bodies.size();
  steps_ = static_cast<std::size_t>(scene.stepCount) + 1;
  const std::size_t expected = steps_ * bodies_ * kValuesPerBody * sizeof(double);
  if (result.output.size() != expected)
    throw std::runtime_error("solve.mjs printed " + std::to_string(result.output.size()) + " bytes, not " +
                             std::to_string(expected));
  values_.resize(expected / sizeof(double));
  std::memcpy(values_.data(), result.output.data(), expected);  // little-endian float64, as x86-64 and WebAssembly
}

std::vector<BodyState> JoltEngine::state() const {
  std::vector<BodyState> out(bodies_);
  for (std::size_t i = 0; i < bodies_; ++i) {
    const double* v = values_.data() + (step_ * bodies_ + i) * kValuesPerBody;
    out[i].position = Vec3(v[0], v[1], v[2]);
    out[i].velocity = Vec3(v[3], v[4], v[5]);
    out[i].angle = v[6];
    out[i].angularVelocity = v[7];
  }
  return out;
}

bool mixesParticlesWithStatics(const Scene& s) {
  std::size_t particles = 0;
  for (const Body& b : s.bodies) particles += isParticle(b) ? 1 : 0;
  const bool statics = !s.planes.empty() || !s.staticSpheres.empty() || !s.triangles.empty();
  return particles > 0 && particles < s.bodies.size() && statics;
}

}  // namespace

std::string joltUnsupported(const Scene& scene) {
  std::string why;
  if (!checkSceneShapes(scene, &why, true)) return why;
  for (const Body& b : scene.bodies)
    if (b.shape == Shape::Polygon)
      return "'" + b.name +
             "' is a polygon: the Jolt adapter builds spheres and boxes (a polygon would be a "
             "ConvexHullShape, not written)";
  if (mixesParticlesWithStatics(scene))
    return "particles and spheres with static objects: the adapter moves the statics back for particles only";
  return "";
}

std::unique_ptr<pba::Engine> makeJoltEngine(EngineProfile profile, std::string name) {
  return std::make_unique<JoltEngine>(profile, std::move(name));
}

}  // namespace pba::adapters
