// SPDX-License-Identifier: MIT
// Where the course is silent or ambiguous about a box or polygon on a plane (core/api/scene.h PlaneReading,
// docs/formulas.md "Readings where the course is silent"): each reading is run as a student's solver would (core with
// that reading, every step written to a CSV with every digit) and graded by `crosscheck verify`, as core and as
// core-symplectic, on every box scene with a plane. Every reading passes; a reading with a classic mistake does not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/engine/core_engine.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "shell.h"
#include "student_csv.h"

namespace {
namespace fs = std::filesystem;
using namespace pba;
using namespace pba::crosscheck;

// The box scenes with a plane: on box_drop_flat and box_stack_3 two vertices touch at once, so the readings of
// F22's contact point differ there; on the others one vertex touches at a time.
const char* const kBoxScenesWithAPlane[] = {"box_drop_flat", "box_drop_tilted", "box_stack_3", "polygon_drop"};
const char* const kSchemes[] = {"core", "core-symplectic"};

Scene suiteScene(const std::string& name) {
  return loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + name + ".toml").scene;
}

// The run of `scene` by core with `variant` (any reading, any mistake: not only the registry's rows).
Trajectory coreRun(const Scene& scene, const CoreVariant& variant) {
  CoreEngine engine("student", variant);
  engine.load(scene);
  Trajectory t;
  t.profile = "student";
  t.bodyCount = scene.bodies.size();
  t.dt = scene.timeStep;
  for (int k = 0; k <= scene.stepCount; ++k) {
    if (k > 0) engine.step();
    for (const BodyState& s : engine.state()) t.states.push_back(s);
  }
  return t;
}

pba::testing::Result verify(const fs::path& dir, const std::string& scene, const std::string& as) {
  return pba::testing::shell(
      dir, std::string(PBA_CROSSCHECK_EXE) + " verify --scene " + scene + " --trajectory mine.csv --as " + as);
}

// The reading models of the registry under `as`'s scheme, and `as` itself (core's reading).
std::vector<std::string> readingsOf(const std::string& as) {
  std::vector<std::string> names = {as};
  for (const std::string& model : readingModelsOf(as)) names.push_back(model);
  return names;
}

TEST(Readings, EveryReadingPassesVerifyOnEveryBoxSceneWithAPlane) {
  const fs::path d = pba::testing::freshDir("readings");
  for (const std::string as : kSchemes) {
    EXPECT_EQ(readingsOf(as).size(), 6u) << "3 contact points x 2 corrections";
    for (const std::string& reading : readingsOf(as)) {
      for (const char* name : kBoxScenesWithAPlane) {
        const Scene scene = suiteScene(name);
        pba::testing::writeStudentCsv(runProfile(scene, reading), scene, d / "mine.csv");
        const auto res = verify(d, name, as);
        EXPECT_EQ(res.code, 0) << name << ", " << reading << ", as " << as << ":\n" << res.out << res.err;
        // Under core's reading verify names none; the single deepest vertex turns a box that lands flat, and verify
        // says that the run follows another reading (with e = 0, box_stack_3's pushes by D and by (1 + e) D are one
        // run: either may be named). Where a box comes to rest on an edge the readings differ a little too.
        const bool named = res.out.find("reading: your run follows " + as + "~deepest-vertex") != std::string::npos;
        if (reading == as) {
          EXPECT_EQ(res.out.find("reading:"), std::string::npos) << name << ":\n" << res.out;
        }
        const bool flat = std::string(name) == "box_drop_flat" || std::string(name) == "box_stack_3";
        if (flat && reading.find("deepest-vertex") != std::string::npos) {
          EXPECT_TRUE(named) << name << ", " << reading << ":\n" << res.out;
        }
      }
    }
  }
  fs::remove_all(d);
}

// The box scenes with a plane where verify fails core with `variant`'s mistake under `reading`, as `as`.
std::vector<std::string> failingBoxScenes(CoreVariant variant, PlaneContactPoint reading, const std::string& as,
                                          const fs::path& d) {
  variant.reading.contactPoint = reading;
  std::vector<std::string> failedOn;
  for (const char* name : kBoxScenesWithAPlane) {
    const Scene scene = suiteScene(name);
    pba::testing::writeStudentCsv(coreRun(scene, variant), scene, d / "mine.csv");
    if (verify(d, name, as).code == 1) failedOn.push_back(name);
  }
  return failedOn;
}

// A reading the course allows does not hide a mistake: each classic mistake that the box scenes with a plane catch
// under core's reading, they still catch under F22's single deepest vertex (first or last on a tie).
TEST(Readings, ALiteralReadingDoesNotHideAMistake) {
  const fs::path d = pba::testing::freshDir("readings_mistake");
  for (const std::string as : kSchemes) {
    for (const ProfileInfo& p : profileTable()) {
      if (p.kind != ProfileKind::HintModel || p.core->integrator != profileInfo(as).core->integrator) continue;
      if (!mistakeAppliesToRigid(p.core->mistake)) continue;
      if (failingBoxScenes(*p.core, PlaneContactPoint::MeanBehind, as, d).empty()) continue;  // caught elsewhere
      for (PlaneContactPoint literal : {PlaneContactPoint::DeepestVertex, PlaneContactPoint::DeepestVertexLastOnTie})
        EXPECT_FALSE(failingBoxScenes(*p.core, literal, as, d).empty())
            << p.name << " with F22's single deepest vertex passes every box scene with a plane";
    }
  }
  fs::remove_all(d);
}

}  // namespace
