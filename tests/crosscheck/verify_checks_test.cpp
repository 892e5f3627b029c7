// SPDX-License-Identifier: MIT
// What verify checks besides the scene's checks (crosscheck/cli/verify_checks.cpp): the scheme a run is, the digits
// of its CSV, a scene that cannot grade the profile, the closing lines without `nan m` or placeholders, and the
// divergence rule of an engine's run applied to a trajectory read from a file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "crosscheck/run/runner.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"
#include "crosscheck/scene/trajectory_csv.h"
#include "shell.h"
#include "student_csv.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {
namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::shell;
using pba::testing::writeStudentCsv;

Result verifyCsv(const fs::path& dir, const std::string& scene, const std::string& csv, const std::string& as = "") {
  return shell(dir, std::string("'") + PBA_CROSSCHECK_EXE + "' --scenes '" PBA_SCENES_DIR "' verify --scene " + scene +
                        " --trajectory " + csv + (as.empty() ? "" : " --as " + as));
}

// The example solver's CSV of bounce_e08 (docs/verify.md), its rows as text.
std::vector<std::string> solverRows(const fs::path& dir, const std::string& bug) {
  const std::string solver = std::string("'") + PBA_BOUNCE_SOLVER_EXE + "'" + (bug.empty() ? "" : " --bug " + bug);
  EXPECT_EQ(std::system(("cd '" + dir.string() + "' && " + solver + " > solver.csv").c_str()), 0);
  std::ifstream in(dir / "solver.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

// The solver's CSV rewritten: each row's y and vy through `edit` (t, y, vy, step) and printed with `format`.
void rewrite(const fs::path& file, const std::vector<std::string>& rows, const char* format,
             double (*edit)(double y, int k) = nullptr) {
  std::ofstream out(file);
  out << rows.front() << "\n";  // t,body,x,y,vx,vy
  for (std::size_t k = 1; k < rows.size(); ++k) {
    double t = 0, y = 0, vy = 0;
    ASSERT_EQ(std::sscanf(rows[k].c_str(), "%lf,ball,0,%lf,0,%lf", &t, &y, &vy), 3) << rows[k];
    if (edit) y = edit(y, static_cast<int>(k - 1));
    char b[160];
    std::snprintf(b, sizeof b, "%.17g,ball,0,", t);
    out << b;
    std::snprintf(b, sizeof b, format, y);
    out << b << ",0,";
    std::snprintf(b, sizeof b, format, vy);
    out << b << "\n";
  }
}

std::string lineWith(const std::string& text, const std::string& start) {
  const std::size_t at = text.find(start);
  return at == std::string::npos ? "" : text.substr(at, text.find('\n', at) - at);
}

// Item 1: a run of the other Euler scheme is said and fails; the course's one is said to be its scheme.
TEST(VerifyScheme, TheRunIsNamedTheSchemeItIs) {
  const fs::path d = freshDir("verify_scheme");
  rewrite(d / "good.csv", solverRows(d, ""), "%.17g");
  const Result good = verifyCsv(d, "bounce_e08", "good.csv");
  EXPECT_EQ(good.code, 0) << good.out << good.err;
  EXPECT_NE(lineWith(good.out, "scheme: ").find("0 m RMS from core, "), std::string::npos) << good.out;
  EXPECT_NE(lineWith(good.out, "scheme: ").find(": it is core"), std::string::npos) << good.out;
  rewrite(d / "newv.csv", solverRows(d, "new-velocity"), "%.17g");
  const Result newv = verifyCsv(d, "bounce_e08", "newv.csv");
  EXPECT_EQ(newv.code, 1) << newv.out;
  EXPECT_NE(lineWith(newv.out, "scheme: ").find("FAIL: it is core-symplectic, not core"), std::string::npos)
      << newv.out;
  EXPECT_NE(newv.out.find(", not the claimed scheme\n"), std::string::npos) << newv.out;
  // Graded as what it is, it is that scheme.
  const Result asSymplectic = verifyCsv(d, "bounce_e08", "newv.csv", "core-symplectic");
  EXPECT_NE(lineWith(asSymplectic.out, "scheme: ").find(": it is core-symplectic"), std::string::npos)
      << asSymplectic.out;
}

// Item 2: the fallback hint names the real scene and a command that writes the file it names.
TEST(VerifyHints, NoPlaceholderInAHint) {
  const fs::path d = freshDir("verify_placeholder");
  // 1 cm lower from the first step on: max_depth fails, and no model is near enough to name a cause.
  rewrite(d / "low.csv", solverRows(d, ""), "%.17g", [](double y, int k) { return k == 0 ? y : y - 0.01; });
  const Result r = verifyCsv(d, "bounce_e08", "low.csv");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_EQ(r.out.find("<scene>"), std::string::npos) << r.out;
  EXPECT_EQ(lineWith(r.out, "  hint: compare").find('<'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hint: compare your trajectory with core's step by step: `crosscheck run bounce_e08 --engine "
                       "core --out verify-core` writes it to verify-core/trajectories/bounce_e08/core.csv"),
            std::string::npos)
      << r.out;
}

// Item 3: every model of the closing line has a distance in metres or the reason it has none, never `nan m`.
TEST(VerifyHints, AModelWithoutADistanceSaysWhy) {
  const fs::path d = freshDir("verify_nan");
  const Scene scene = loadSuite({"box_drop_flat"}, PBA_SCENES_DIR).front().scene;
  writeStudentCsv(runProfile(scene, "core"), scene, d / "box.csv");
  const Result r = verifyCsv(d, "box_drop_flat", "box.csv");
  const std::string models = lineWith(r.out, "nearest models");
  ASSERT_FALSE(models.empty()) << r.out << r.err;
  EXPECT_EQ(models.find("nan"), std::string::npos) << models;
  std::istringstream each(models.substr(models.find(':') + 1));
  for (std::string model; std::getline(each, model, ';');) {
    if (model.find_first_not_of(' ') == std::string::npos) continue;
    EXPECT_TRUE(model.size() > 2 &&
                (model.compare(model.size() - 2, 2, " m") == 0 || model.find(" not run: ") != std::string::npos ||
                 model.find(" not compared: ") != std::string::npos))
        << model;
  }
}

// Item 4: a CSV of 6 significant digits (std::cout's default) cannot decide the 1e-9 m trajectory check of
// bounce_e08: bad input at the file, line and column of the value; 12 digits round by 5e-11 m: a warning only.
TEST(VerifyDigits, TooFewDigitsAreFoundAndSaid) {
  const fs::path d = freshDir("verify_digits");
  const std::vector<std::string> rows = solverRows(d, "");
  rewrite(d / "six.csv", rows, "%.6g");
  const Result six = verifyCsv(d, "bounce_e08", "six.csv");
  EXPECT_EQ(six.code, 4) << six.out << six.err;
  EXPECT_NE(
      six.err.find("six.csv:2:10: y: written with at most 6 significant digits (10.5): rounding moves a value by up to "
                   "5e-05 m, at least the tolerance 1e-09 m of check 4 (trajectory, max_deviation)"),
      std::string::npos)
      << six.err;
  EXPECT_EQ(six.out.find("check "), std::string::npos) << six.out;  // nothing graded
  EXPECT_NE(six.err.find("at least the tolerance 1e-12 m of check 6 (max_depth)"), std::string::npos) << six.err;
  // 12 digits round by 5e-11 m: enough for the 1e-9 m check, not for max_depth's 1e-12 m; 15 (5e-14 m) for both.
  rewrite(d / "twelve.csv", rows, "%.12g");
  const Result twelve = verifyCsv(d, "bounce_e08", "twelve.csv");
  EXPECT_EQ(twelve.code, 4) << twelve.out << twelve.err;
  EXPECT_EQ(twelve.err.find("check 4"), std::string::npos) << twelve.err;
  EXPECT_NE(
      twelve.err.find("twelve.csv:2:10: y: written with at most 12 significant digits (10.5): rounding moves a value "
                      "by up to 5e-11 m, at least the tolerance 1e-12 m of check 6 (max_depth)"),
      std::string::npos)
      << twelve.err;
  rewrite(d / "fifteen.csv", rows, "%.15g");
  const Result fifteen = verifyCsv(d, "bounce_e08", "fifteen.csv");
  EXPECT_EQ(fifteen.code, 0) << fifteen.out << fifteen.err;
  EXPECT_NE(fifteen.out.find("warning: fifteen.csv:2:10: y: written with at most 15 significant digits (10.5)"),
            std::string::npos)
      << fifteen.out;
  rewrite(d / "full.csv", rows, "%.17g");
  EXPECT_EQ(verifyCsv(d, "bounce_e08", "full.csv").out.find("warning"), std::string::npos);
}

// Item 4: a file without velocities at 6 digits: the velocities taken from its positions carry their rounding
// twice over dt, which head_on's final_velocity checks cannot take.
TEST(VerifyDigits, VelocitiesFromShortPositionsAreFound) {
  const fs::path d = freshDir("verify_digits_v");
  const Scene scene = loadSuite({"head_on"}, PBA_SCENES_DIR).front().scene;
  const Trajectory tr = runProfile(scene, "core");
  {
    std::ofstream out(d / "pos.csv");
    out << "t,body,x,y\n";
    char b[200];
    for (std::size_t k = 0; k < tr.sampleCount(); ++k)
      for (std::size_t i = 0; i < tr.bodyCount; ++i) {
        std::snprintf(b, sizeof b, "%.17g,%s,%.6g,%.6g\n", tr.time(k), scene.bodies[i].name.c_str(),
                      tr.at(k, i).position.x(), tr.at(k, i).position.y());
        out << b;
      }
  }
  const Result r = verifyCsv(d, "head_on", "pos.csv");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("rounding moves the velocity vx taken from it by up to"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(final_velocity, vx)"), std::string::npos) << r.err;
}

// Item 4, the reader: short columns found from their inexact values; exact decimals (0.25) are no evidence.
TEST(VerifyDigits, TheReaderFindsShortColumnsOnly) {
  Scene s;
  s.timeStep = 0.5;
  s.stepCount = 40;
  Body a;
  a.name = "a";
  s.bodies = {a};
  auto shortOf = [&](const char* format) {
    std::string text = "t,body,x,y\n";
    char b[128];
    for (int k = 0; k <= 40; ++k) {
      std::snprintf(b, sizeof b, "%g,a,%.3f,", 0.5 * k, 0.25 * k);  // x: exact decimals
      text += b;
      std::snprintf(b, sizeof b, format, 10.0 - 0.1 * k * k / 3.0);
      text += std::string(b) + "\n";
    }
    std::vector<ShortColumn> out;
    parseTrajectoryCsv(text, "m.csv", s, "core", &out);
    return out;
  };
  const std::vector<ShortColumn> six = shortOf("%.6g");
  ASSERT_EQ(six.size(), 2u);
  EXPECT_EQ(six[0].column, "y");
  EXPECT_EQ(six[0].digits, 6);
  EXPECT_DOUBLE_EQ(six[0].rounding, 0.5e-4);  // the largest |y| is 43.3: its last digit is 1e-4
  // The file gives no velocities: vy = (y_k - y_{k-1}) / dt carries two roundings of y over dt = 0.5 s.
  EXPECT_EQ(six[1].column, "vy");
  EXPECT_EQ(six[1].from, "y");
  EXPECT_DOUBLE_EQ(six[1].rounding, 2e-4);
  EXPECT_TRUE(shortOf("%.17g").empty());
}

// Item 5: a scene with no check that grades the profile from a file is bad input that names the scenes that do.
TEST(VerifyScenes, ASceneThatCannotGradeTheProfileIsBadInput) {
  const fs::path d = freshDir("verify_nocheck");
  std::ofstream(d / "mine.csv") << "t,body,x,y\n";
  const Result r = verifyCsv(d, "spring_convergence", "mine.csv");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("(command line):1:1: --scene: scene 'spring_convergence' has no check that grades 'core' from "
                       "a trajectory file (convergence_order: it runs the scene at other time steps"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the scenes that do: bounce_e05, bounce_e08"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("spring_convergence,"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// Item 5: a check that cannot grade a file is n/a with its reason, not a verdict on core's own engine.
TEST(VerifyScenes, StabilityLimitIsNotGradedFromAFile) {
  const fs::path d = freshDir("verify_stability");
  const Scene scene = loadSuite({"spring_damped"}, PBA_SCENES_DIR).front().scene;
  writeStudentCsv(runProfile(scene, "core"), scene, d / "core.csv");
  const Result r = verifyCsv(d, "spring_damped", "core.csv");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("stability_limit of puck, not graded from a file\n  n/a  it takes single steps"),
            std::string::npos)
      << r.out;
}

// An explicit Euler solver of spring_diverge (F8, F4), written as a student would: every step, 17 digits. `stop`
// ends the file after the first row beyond 1e12; `nan` writes nan from then on.
std::string springDiverge(bool stop, bool nan) {
  std::string text = "t,body,x,y,vx,vy\n";
  double x = 0.1, v = 0.0;
  char b[160];
  for (int k = 0; k <= 80; ++k) {
    const bool out = std::fabs(x) > 1e12 || std::fabs(v) > 1e12;
    if (nan && out) std::snprintf(b, sizeof b, "%.17g,bob,nan,0,nan,0\n", k * 0.025);
    else std::snprintf(b, sizeof b, "%.17g,bob,%.17g,0,%.17g,0\n", k * 0.025, x, v);
    text += b;
    if (stop && out) break;
    const double vOld = v;
    v += -10000.0 * x * 0.025;
    x += vOld * 0.025;
  }
  return text;
}

// Item 6: a trajectory read from a file diverges by the rule of an engine's run, so a correct solver passes
// spring_diverge; one that stops writing at the divergence or writes nan does too.
TEST(VerifyDivergence, ACorrectSolversCsvPassesSpringDiverge) {
  const fs::path d = freshDir("verify_diverge");
  for (const auto& [name, text] :
       {std::make_pair("all.csv", springDiverge(false, false)), std::make_pair("stop.csv", springDiverge(true, false)),
        std::make_pair("nan.csv", springDiverge(false, true))}) {
    std::ofstream(d / name) << text;
    const Result r = verifyCsv(d, "spring_diverge", name);
    EXPECT_EQ(r.code, 0) << name << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("pass  step: measured 27"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("diverged at step 27 (t = 0.675 s): body 'bob' "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan m"), std::string::npos) << r.out;
  }
}

// Item 6, the rule: a run given to RunCache is cut at its first diverged sample; a window that ends before it is Ok.
TEST(VerifyDivergence, AnInjectedRunDivergesAsAnEngineRun) {
  const Scene scene = loadSuite({"spring_diverge"}, PBA_SCENES_DIR).front().scene;
  Trajectory tr;
  tr.dt = scene.timeStep;
  tr.bodyCount = 1;
  tr.states.resize(static_cast<std::size_t>(scene.stepCount) + 1);
  tr.states[12].position.x() = 2e12;
  RunCache runs(scene);
  runs.inject("core", tr);
  const Trajectory& whole = runs.get("core");
  EXPECT_EQ(whole.status, RunStatus::Diverged);
  EXPECT_EQ(whole.sampleCount(), 12u);
  EXPECT_EQ(whole.message.rfind("diverged at step 12 (t = 0.3 s): body 'bob' left the bounds", 0), 0u) << whole.message;
  runs.setWindow(0.25);  // 10 steps: before the divergence
  EXPECT_TRUE(runs.get("core").ok()) << runs.get("core").message;
}

}  // namespace
}  // namespace pba::crosscheck
