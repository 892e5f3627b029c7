// SPDX-License-Identifier: MIT
// The Jolt engine: each load() asks a node server (solve.mjs --serve, kept between runs: node's start, the
// WebAssembly load and V8's warm-up cost about 0.19 s of CPU, paid once per server) for the run; its states come
// back as float64 and step() and state() walk through them.
#include "adapters/jolt/jolt_engine.h"

#include <cstring>
#include <map>
#include <memory>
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

/// The servers of this process: its own (started at its first run), and the slots a parent started before forking.
struct Servers {
  ServerProcess own;
  std::map<std::size_t, std::unique_ptr<ServerProcess>> slots;
  ServerProcess* used = nullptr;  ///< the slot server this process was given, if any
};
Servers& servers() {
  static Servers s;
  return s;
}

void startServer(ServerProcess& server) {
  // Without the flag V8 reserves more address space for WebAssembly than a 4 GiB RLIMIT_AS allows.
  server.start({PBA_NODE_EXECUTABLE, "--disable-wasm-trap-handler", PBA_JOLT_SCRIPT, "--serve"});
}

/// The server for the next run: the slot's while it is usable, else this process's own, started if need be.
ServerProcess& server() {
  Servers& s = servers();
  if (s.used && s.used->usable()) return *s.used;
  if (!s.own.startedHere()) s.own.forget();  // a forked worker's copy of its parent's own server: not its to use
  if (!s.own.usable()) startServer(s.own);
  return s.own;
}

// Runs `scene` in a server and keeps every state it sent. A server that is gone before it answers (it retired, or
// a slot's server was stopped) is replaced once.
void JoltEngine::run(const Scene& scene) {
  const std::string json = joltSceneJson(scene);
  ServerAnswer answer;
  for (int attempt = 0;; ++attempt) {
    ServerProcess& s = server();
    try {
      const char* profile = profile_ == EngineProfile::Textbook ? "textbook " : "defaults ";
      answer = s.ask(profile + std::to_string(json.size()), json);
      break;
    } catch (const std::runtime_error& e) {
      if (attempt == 1) throw std::runtime_error("solve.mjs --serve: " + std::string(e.what()));
    }
  }
  if (answer.status != "ok") throw std::runtime_error("solve.mjs: " + answer.status + ": " + tail(answer.bytes));
  bodies_ = scene.bodies.size();
  steps_ = static_cast<std::size_t>(scene.stepCount) + 1;
  const std::size_t expected = steps_ * bodies_ * kValuesPerBody * sizeof(double);
  if (answer.bytes.size() != expected)
    throw std::runtime_error("solve.mjs sent " + std::to_string(answer.bytes.size()) + " bytes, not " +
                             std::to_string(expected));
  values_.resize(expected / sizeof(double));
  std::memcpy(values_.data(), answer.bytes.data(), expected);  // little-endian float64, as x86-64 and WebAssembly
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

void startJoltServer(std::size_t slot) {
  std::unique_ptr<ServerProcess>& server = servers().slots[slot];
  if (!server) server = std::make_unique<ServerProcess>();
  if (!server->usable()) startServer(*server);
}

void useJoltServer(std::size_t slot) {
  const auto it = servers().slots.find(slot);
  servers().used = it == servers().slots.end() ? nullptr : it->second.get();
}

void stopJoltServer(std::size_t slot) {
  const auto it = servers().slots.find(slot);
  if (it != servers().slots.end()) it->second->stop();
}

std::unique_ptr<pba::Engine> makeJoltEngine(EngineProfile profile, std::string name) {
  return std::make_unique<JoltEngine>(profile, std::move(name));
}

}  // namespace pba::adapters
