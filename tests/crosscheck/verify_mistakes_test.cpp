// SPDX-License-Identifier: MIT
// `crosscheck verify` catches and names each classic student mistake (docs/verify.md): the student's CSV comes from
// the mistake's model (and, for robustness, from solvers written by hand), verify runs on the scene that catches it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "crosscheck/cli/verify.h"
#include "crosscheck/cli/verify_models.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "shell.h"
#include "student_csv.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {
namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::shell;
using pba::testing::writeStudentCsv;

const SceneFile& suiteScene(const std::string& name) {
  static const std::vector<SceneFile> suite = loadSuite({}, PBA_SCENES_DIR);
  for (const SceneFile& f : suite)
    if (f.scene.name == name) return f;
  throw std::runtime_error("no suite scene " + name);
}

// verify in-process on the CSV of `model` run on `scene`; returns its exit code and output.
Result verifyModel(const std::string& scene, const std::string& model, const std::string& as = "core") {
  const fs::path dir = freshDir("mistake_" + scene);
  const Scene& s = suiteScene(scene).scene;
  writeStudentCsv(runProfile(s, model), s, dir / "mine.csv");
  std::ostringstream out;
  int code = 4;
  try {
    code = runVerify({scene, (dir / "mine.csv").string(), as, PBA_SCENES_DIR}, out);
  } catch (const InputError&) {  // a diverged model's run is short: not a trajectory verify grades
  }
  fs::remove_all(dir);
  return {code, out.str(), ""};
}

// The hint line that names the mistake: the first words of its cause.
std::string causeOf(const std::string& model) {
  return "hint: " + mistakeCause(profileInfo(model).core->mistake).substr(0, 40);
}

// verify through the command, on a CSV already in `dir`.
Result verifyCommand(const fs::path& dir, const std::string& scene, const std::string& as = "core") {
  return shell(dir, std::string("'") + PBA_CROSSCHECK_EXE + "' --scenes '" PBA_SCENES_DIR "' verify --scene " + scene +
                        " --trajectory mine.csv --as " + as);
}

// For each classic mistake (a hint model of the registry, after the course's scheme), the suite scene that catches
// it: verify fails the model's run there and the hint names the mistake.
struct Caught {
  const char* model;
  const char* scene;
};
const Caught kCaught[] = {
    {"core+no-correction", "bounce_e08"},
    {"core+whole-restitution", "triangle_ramp"},
    {"core+e-for-one-plus-e", "head_on"},
    {"core+no-radius", "bounce_e08"},
    {"core+separating-impulse", "separating_overlap"},
    {"core+force-not-over-mass", "simultaneous_drop"},
    {"core+gravity-sign", "free_fall"},
    {"core+angular-sign", "box_drop_tilted"},
    {"core+no-inverse-inertia", "torque"},
    {"core+corner-inertia", "torque"},
    {"core+depth-correction", "head_on_correction"},
    {"core+depth-correction", "oblique_bounce"},
};

// The models kCaught names (a model may have several scenes).
std::size_t modelsWithAScene() {
  std::set<std::string> models;
  for (const Caught& c : kCaught) models.insert(c.model);
  return models.size();
}

// Oracle: the model's own cause (mistakeCause), and exit code 1; the table covers every mistake of the registry.
TEST(VerifyMistakes, EachMistakeIsCaughtAndNamedOnItsScene) {
  std::size_t models = 0;
  for (const ProfileInfo& p : profileTable())
    if (p.kind == ProfileKind::HintModel && p.core->integrator == Integrator::ExplicitEuler) ++models;
  EXPECT_EQ(models, modelsWithAScene()) << "a mistake of the registry has no scene here";
  for (const Caught& c : kCaught) {
    const fs::path dir = freshDir("mistake_cli");
    const Scene& s = suiteScene(c.scene).scene;
    writeStudentCsv(runProfile(s, c.model), s, dir / "mine.csv");
    const Result r = verifyCommand(dir, c.scene);
    EXPECT_EQ(r.code, 1) << c.model << " on " << c.scene << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(causeOf(c.model)), std::string::npos) << c.model << " on " << c.scene << "\n" << r.out;
    fs::remove_all(dir);
  }
}

// The other side of every hint: a solver without a mistake passes every suite scene that grades its scheme from a
// file (the course's scheme's own run, written with every digit). A check that no file can pass would fail it.
TEST(VerifyMistakes, ACorrectSolverPassesEverySceneThatGradesIt) {
  for (const std::string as : {"core", "core-symplectic"}) {
    std::size_t graded = 0;
    for (const SceneFile& f : loadSuite({}, PBA_SCENES_DIR)) {
      const Result r = verifyModel(f.scene.name, as, as);
      if (r.code == 4) continue;  // a scene that cannot grade `as` from a file (VerifyScenes.*)
      ++graded;
      EXPECT_EQ(r.code, 0) << as << " on " << f.scene.name << "\n" << r.out;
    }
    EXPECT_GE(graded, 30u) << as << ": most suite scenes grade the course's schemes from a file";
  }
}

// A box mistake on a 2D scene, from a CSV written with 12 digits (round-off of 1e-12 relative, not our bits):
// the models now run on boxes, the distance counts the angle, and the hint still names the mistake.
TEST(VerifyMistakes, BoxMistakesAreNamedFromARoundedCsv) {
  const Caught boxes[] = {{"core+angular-sign", "box_drop_tilted"},
                          {"core+no-correction", "box_overlap"},
                          {"core+e-for-one-plus-e", "box_drop_tilted"},
                          {"core+corner-inertia", "box_drop_tilted"}};
  for (const Caught& c : boxes) {
    const fs::path dir = freshDir("mistake_box");
    const Scene& s = suiteScene(c.scene).scene;
    writeStudentCsv(runProfile(s, c.model), s, dir / "mine.csv", 12);
    const Result r = verifyCommand(dir, c.scene);
    EXPECT_EQ(r.code, 1) << c.model << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(causeOf(c.model)), std::string::npos) << c.model << "\n" << r.out;
    EXPECT_EQ(r.out.find("nan m"), std::string::npos) << r.out;
    fs::remove_all(dir);
  }
}

// Hand-written student solvers (crosscheck/cli/examples/bounce_solver.cpp, not core's code): each bug is caught
// on bounce_e08 and named by measurement on its trajectory.
TEST(VerifyMistakes, HandWrittenSolverBugsAreNamed) {
  const std::pair<const char*, const char*> bugs[] = {{"no-radius", "core+no-radius"},
                                                      {"e-for-one-plus-e", "core+e-for-one-plus-e"}};
  for (const auto& [bug, model] : bugs) {
    const fs::path dir = freshDir("mistake_hand");
    ASSERT_EQ(
        std::system(("cd '" + dir.string() + "' && '" PBA_BOUNCE_SOLVER_EXE "' --bug " + bug + " > mine.csv").c_str()),
        0);
    const Result r = verifyCommand(dir, "bounce_e08");
    EXPECT_EQ(r.code, 1) << bug << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(causeOf(model)), std::string::npos) << bug << "\n" << r.out;
    fs::remove_all(dir);
  }
}

// Oracle: by hand. Two runs of one box that differ only by 0.1 rad: its farthest point (the corner, sqrt(0.5) m
// from G) moves sqrt(0.5) x 0.1 m; positions alone see nothing. The angle reaches 20.3 rad, so adding 0.1 rounds
// by up to ulp(20) / 2 = 1.8e-15 rad: 1e-14 m covers it.
TEST(VerifyMistakes, TheDistanceOfRigidRunsCountsTheAngle) {
  const Scene& s = suiteScene("free_spin").scene;
  Trajectory a = runProfile(s, "core"), b = a;
  for (BodyState& st : b.states) st.angle += 0.1;
  EXPECT_EQ(rmsDistance(a, b), 0.0);
  EXPECT_NEAR(rmsDistance(a, b, s), std::sqrt(0.5) * 0.1, 1e-14);
}

// A failure this scene cannot attribute: core's own run with the box turned 1e-6 rad at the end fails rest_tilt
// (1e-9); the nearest model is core, which on a flat drop equals the angular mistakes: verify says so and names a
// scene where they differ.
TEST(VerifyMistakes, ASceneThatCannotTellTwoModelsApartSaysWhichCan) {
  const fs::path dir = freshDir("mistake_tie");
  const Scene& s = suiteScene("box_drop_flat").scene;
  Trajectory run = runProfile(s, "core");
  run.states.back().angle += 1e-6;
  writeStudentCsv(run, s, dir / "mine.csv");
  const Result r = verifyCommand(dir, "box_drop_flat");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("cannot tell: on scene box_drop_flat core and core+angular-sign run within round-off"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("scene box_drop_tilted tells them apart"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// Not a test, a tool (disabled; run it with --gtest_also_run_disabled_tests): prints which suite scenes fail (F) and
// name (N) each model's run, to choose kCaught's scenes. PBA_MISTAKE_MATRIX_AS and PBA_MISTAKE_MATRIX_MODEL restrict
// it to one claimed scheme or one model (each line takes about a minute).
TEST(VerifyMistakes, DISABLED_PrintTheMatrix) {
  const char* only = std::getenv("PBA_MISTAKE_MATRIX_AS");
  for (const std::string& as : profilesFor(kVerifyAs))
    for (const HintModel& m : hintModels(as)) {
      if (only && as != only) continue;
      const char* model = std::getenv("PBA_MISTAKE_MATRIX_MODEL");
      if (model && m.engine != model) continue;
      if (!(profileInfo(m.engine).kind == ProfileKind::HintModel)) continue;
      std::string line = as + " " + m.engine + ":";
      for (const std::string& path : suiteFiles(PBA_SCENES_DIR)) {
        const std::string name = fs::path(path).stem().string();
        const Result r = verifyModel(name, m.engine, as);
        if (r.code != 1) continue;
        line += " " + name + (r.out.find(causeOf(m.engine)) != std::string::npos ? "(FN)" : "(F)");
      }
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    }
}

}  // namespace
}  // namespace pba::crosscheck
