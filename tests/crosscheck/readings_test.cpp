// SPDX-License-Identifier: MIT
// Where the course is silent or ambiguous about a box or polygon on a plane (core/api/scene.h PlaneReading,
// docs/formulas.md "Readings where the course is silent"): each reading is run as a student's solver would (core with
// that reading, every step written to a CSV with every digit) and graded by `crosscheck verify`, as core and as
// core-symplectic, on the box scenes with a plane where the checks accept it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/engine/core_engine.h"
#include "crosscheck/scene/loader.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using namespace pba;

// The run of `scene` by core with `variant`, as verify's CSV: every step, every body (docs/verify.md).
std::string studentCsv(const Scene& scene, const CoreVariant& variant, const PlaneReading& reading) {
  CoreEngine engine("student", variant);
  engine.setPlaneReading(reading);
  engine.load(scene);
  std::string csv = "t,body,x,y,angle,vx,vy,omega\n";
  char line[400];
  for (int k = 0; k <= scene.stepCount; ++k) {
    if (k > 0) engine.step();
    const std::vector<BodyState> states = engine.state();
    for (std::size_t b = 0; b < states.size(); ++b) {
      const BodyState& s = states[b];
      std::snprintf(line, sizeof line, "%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k * scene.timeStep, b,
                    s.position.x(), s.position.y(), s.angle, s.velocity.x(), s.velocity.y(), s.angularVelocity);
      csv += line;
    }
  }
  return csv;
}

struct Reading {
  const char* name;
  PlaneReading reading;
  std::vector<const char*> scenes;  ///< the box scenes with a plane where the reading is accepted (measured)
};
// The box scenes with a plane: box_drop_flat, box_drop_tilted, box_stack_3, polygon_drop. The single deepest vertex
// is accepted where no two vertices touch at once; on a tie (box_drop_flat, box_stack_3) it turns the box
// (docs/formulas.md, "Readings where the course is silent": measured, not yet accepted).
const Reading kReadings[] = {
    {"mean-behind+depth",  // core's
     {PlaneContactPoint::MeanBehind, PlanePositionCorrection::Depth},
     {"box_drop_flat", "box_drop_tilted", "box_stack_3", "polygon_drop"}},
    {"mean-behind+(1+e)depth",
     {PlaneContactPoint::MeanBehind, PlanePositionCorrection::OnePlusRestitutionDepth},
     {"box_drop_flat", "box_drop_tilted", "box_stack_3", "polygon_drop"}},
    {"deepest-vertex+depth",
     {PlaneContactPoint::DeepestVertex, PlanePositionCorrection::Depth},
     {"box_drop_tilted", "polygon_drop"}},
    {"deepest-vertex+(1+e)depth",
     {PlaneContactPoint::DeepestVertex, PlanePositionCorrection::OnePlusRestitutionDepth},
     {"box_drop_tilted", "polygon_drop"}},
};

TEST(Readings, TheAcceptedReadingsPassVerify) {
  const fs::path d = pba::testing::freshDir("readings");
  for (const Reading& r : kReadings) {
    for (const char* name : r.scenes) {
      const Scene scene = crosscheck::loadSceneFile(std::string(PBA_SCENES_DIR) + "/" + name + ".toml").scene;
      for (Integrator integrator : {Integrator::ExplicitEuler, Integrator::SymplecticEuler}) {
        CoreVariant variant;
        variant.integrator = integrator;
        std::ofstream(d / "mine.csv") << studentCsv(scene, variant, r.reading);
        const std::string as = integrator == Integrator::ExplicitEuler ? "core" : "core-symplectic";
        const auto res = pba::testing::shell(
            d, std::string(PBA_CROSSCHECK_EXE) + " verify --scene " + name + " --trajectory mine.csv --as " + as);
        EXPECT_EQ(res.code, 0) << name << ", " << r.name << ", as " << as << ":\n" << res.out << res.err;
      }
    }
  }
  fs::remove_all(d);
}

}  // namespace
