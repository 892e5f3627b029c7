// SPDX-License-Identifier: MIT
// libFuzzer target: the TOML scene loader (parseSceneText), and the JSON of what loads (`crosscheck scene --json`).
// Any input must either load or throw InputError listing its problems; a crash, a hang, a sanitizer report or any
// other exception is a bug; a bug found is kept in tests/fuzz/regressions/scene_loader/ (tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <typeinfo>

#include "core/rigid2d/polygon.h"
#include "crosscheck/scene/expr.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/scene_json.h"

namespace {
using namespace pba;
using namespace pba::crosscheck;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene_loader: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Something cheap on a scene that loaded: the derived quantities the runner and the report use first. No
// simulation (far too slow per input).
void touch(const SceneFile& f) {
  const Scene& s = f.scene;
  volatile double sink = s.duration();
  if (!(s.timeStep > 0.0) || s.stepCount < 1) fail("loaded scene has bad timing", std::to_string(s.timeStep));
  sink = sink + static_cast<double>(f.checks.size()) + (s.hasRigid2D() ? 1.0 : 0.0) + (s.hasPairForces() ? 1.0 : 0.0);
  const std::size_t n = s.bodies.size() < 16 ? s.bodies.size() : 16;  // bounded: pairs below are n^2
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = s.bodies[i];
    sink = sink + s.dampingOf(i);
    if (isRigid2D(b)) {
      const std::vector<Vec2> o = outline(b);
      sink = sink + rigid2d::polygonArea(o) + rigid2d::polygonInertia(o, b.mass);
    }
    for (const Plane& p : s.planes) sink = sink + s.material(b.name, p.name).restitution;
    for (std::size_t j = i + 1; j < n; ++j) sink = sink + s.material(b.name, s.bodies[j].name).restitution;
  }
  // What `crosscheck scene --json` prints: every number of a scene that loaded is finite (jsonNumber asserts it).
  // Bounded like the pairs above: the JSON lists every pair that can touch.
  if (contactCount(s) <= 1000) {
    std::ostringstream json;
    writeSceneJson(s, json);
    sink = sink + static_cast<double>(json.tellp());
  }
  // Every expression the loader accepted parses again and evaluates with all known quantities defined (the loader
  // rejects unknown names, so eval must not throw).
  std::map<std::string, double> vars;
  for (const Quantity& q : knownQuantities()) vars[q.name] = 1.0;
  for (const CheckSpec& c : f.checks)
    for (const std::string* e : {&c.tolerance, &c.expected, &c.offset})
      if (!e->empty()) sink = sink + Expr::parse(*e).eval(vars);
  (void)sink;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    touch(parseSceneText(text, "fuzz.toml"));
  } catch (const InputError&) {
    // The expected outcome for bad input.
  } catch (const std::exception& e) {
    fail((std::string("an exception other than InputError escaped: ") + typeid(e).name()).c_str(), e.what());
  } catch (...) {
    fail("a non-std exception escaped", "(unknown type)");
  }
  return 0;
}
