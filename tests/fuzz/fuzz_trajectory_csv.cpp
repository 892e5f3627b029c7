// SPDX-License-Identifier: MIT
// libFuzzer target: the strict trajectory CSV reader of `crosscheck verify` (parseTrajectoryCsv). Each input is
// read as the trajectory of two fixed, embedded scenes: a 3D one with two spheres and a 2D one with a box and a
// polygon (the rigid-body paths: `angle` required). Both are tiny (3 samples) so that valid files are short and
// the fuzzer reaches the "every body at every step" checks; the seeds in csv_seeds/ are written for them. Any
// input must either be read or throw InputError; anything else is a bug, kept once found
// in tests/fuzz/regressions/trajectory_csv/ (tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/trajectory_csv.h"

namespace {
using namespace pba;
using namespace pba::crosscheck;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_trajectory_csv: %s: %s\n", what, detail.c_str());
  std::abort();
}

// dt = 0.5, duration 1: samples at t = 0, 0.5, 1 (as the twoBodies() scene of tests/crosscheck/verify_test.cpp).
const char* const kSpheres = R"toml(name = "fuzz_spheres"
title = "Two spheres (fuzz_trajectory_csv)"
note = "Two free spheres in 3D, three samples."
dimension = 3
gravity = [0.0, -9.81, 0.0]
dt = 0.5
duration = 1.0

[[bodies]]
name = "a"
shape = "sphere"
radius = 0.5
mass = 1.0
position = [0.0, 0.0, 0.0]

[[bodies]]
name = "b"
shape = "sphere"
radius = 0.5
mass = 2.0
position = [0.0, 3.0, 0.0]
velocity = [1.0, 0.0, 0.0]
)toml";

// dt = 0.25, duration 0.5: samples at t = 0, 0.25, 0.5.
const char* const kRigid = R"toml(name = "fuzz_rigid"
title = "A box and a polygon (fuzz_trajectory_csv)"
note = "Two 2D rigid bodies, three samples: the CSV needs the angle column."
dimension = 2
gravity = [0.0, -9.81, 0.0]
dt = 0.25
duration = 0.5

[[bodies]]
name = "crate"
shape = "box"
size = [1.0, 0.5]
mass = 1.0
position = [0.0, 2.0, 0.0]
angular_velocity = 1.0

[[bodies]]
name = "wedge"
shape = "polygon"
vertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
mass = 1.0
position = [3.0, 2.0, 0.0]
)toml";

Scene load(const char* text, const char* name) {
  try {
    return parseSceneText(text, name).scene;
  } catch (const InputError& e) {
    fail("the embedded scene does not load", e.what());
  }
}

const Scene& spheres() {
  static const Scene s = load(kSpheres, "fuzz_spheres.toml");
  return s;
}
const Scene& rigid() {
  static const Scene s = load(kRigid, "fuzz_rigid.toml");
  return s;
}

void readAs(const std::string& text, const Scene& scene) {
  try {
    const Trajectory tr = parseTrajectoryCsv(text, "fuzz.csv", scene, "core");
    // A trajectory that was read covers every step of every body: check the shape and touch the last state.
    const std::size_t samples = static_cast<std::size_t>(scene.stepCount) + 1;
    if (tr.bodyCount != scene.bodies.size() || tr.sampleCount() != samples ||
        tr.states.size() != samples * tr.bodyCount)
      fail("a trajectory read has the wrong shape", std::to_string(tr.states.size()) + " states");
    volatile double sink = tr.at(samples - 1, tr.bodyCount - 1).position.x() + tr.at(0, 0).velocity.y() + tr.time(1);
    (void)sink;
  } catch (const InputError&) {
    // The expected outcome for bad input.
  } catch (const std::exception& e) {
    fail((std::string("an exception other than InputError escaped: ") + typeid(e).name()).c_str(), e.what());
  } catch (...) {
    fail("a non-std exception escaped", "(unknown type)");
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spheres();
  rigid();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  readAs(text, spheres());
  readAs(text, rigid());
  return 0;
}
