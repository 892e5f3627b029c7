// SPDX-License-Identifier: MIT
// Divergence: a run whose state explodes is stopped and reported with the step and its last finite state; the
// scene's other profiles still run; divergence_step judges a predicted divergence and fails a missing one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/report/report.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/suite.h"

namespace {
using namespace pba::crosscheck;

SceneFile diverging() { return loadSuite({"spring_diverge"}, PBA_SCENES_DIR).front(); }

const ReportedRun& runOf(const SceneResult& r, const std::string& profile) {
  return *std::find_if(r.runs.begin(), r.runs.end(), [&](const ReportedRun& t) { return t.profile == profile; });
}

// Oracle: F4 on x'' = -omega^2 x multiplies (x, v/omega) by 1 + i omega dt: x_k - i v_k/omega = A0 (1 + 2.5 i)^k.
TEST(Divergence, ExplicitEulerStopsAtTheStepItExplodesWithItsLastFiniteState) {
  const Trajectory tr = runProfile(diverging().scene, "core");
  ASSERT_EQ(tr.status, RunStatus::Diverged);
  ASSERT_EQ(tr.sampleCount(), 27u) << tr.message;  // steps 0..26 kept; step 27 crossed 1e12
  std::complex<double> z = 0.1;
  for (int k = 0; k < 26; ++k) z *= std::complex<double>(1.0, 2.5);
  EXPECT_NEAR(tr.at(26, 0).position.x(), z.real(), 1e-9 * std::abs(z));
  EXPECT_NEAR(tr.at(26, 0).velocity.x(), -100.0 * z.imag(), 1e-7 * std::abs(z));
  EXPECT_EQ(tr.message.rfind("diverged at step 27 (t = 0.675 s): body 'bob' left the bounds", 0), 0u) << tr.message;
  EXPECT_NE(
      tr.message.find("its last finite state (step 26): x = (1.3642804e+10, 0, 0) m, v = (6.9024323e+11, 0, 0) m/s"),
      std::string::npos)
      << tr.message;
}

TEST(Divergence, TheOtherProfilesOfTheSceneStillRunAndAreJudged) {
  const SceneResult r = runScene(diverging(), {"core", "core-rk4", "analytic"});
  EXPECT_EQ(runOf(r, "core").status, RunStatus::Diverged);
  EXPECT_TRUE(runOf(r, "core-rk4").ok());
  EXPECT_EQ(runOf(r, "core-rk4").sampleCount, 81u);
  EXPECT_TRUE(runOf(r, "analytic").ok());
  for (const Row& w : r.rows) EXPECT_EQ(w.verdict, Verdict::Pass) << w.engine << " " << w.check << " " << w.note;
  EXPECT_EQ(r.rows.size(), 2u);
}

TEST(Divergence, ADivergenceThatDoesNotHappenFailsTheCheck) {
  SceneFile f = diverging();
  f.scene.timeStep = 0.005;  // omega dt = 0.5: semi-implicit Euler is stable below 2
  f.scene.stepCount = 400;
  const SceneResult r = runScene(f, {"core-symplectic"});
  ASSERT_EQ(r.rows.size(), 1u);
  // The scene's predicted step has no value at this dt (the log of a negative number): the row is an error that
  // says both (issue 12: an expected value that is not finite never passes), and it counts as failed.
  EXPECT_EQ(r.rows[0].verdict, Verdict::Error);
  EXPECT_TRUE(std::isnan(r.rows[0].measured));
  EXPECT_EQ(r.rows[0].note.rfind("did not diverge in 400 steps; expected: evaluates to nan", 0), 0u) << r.rows[0].note;
  EXPECT_EQ(tally({r}).failed, 1);
}

TEST(Divergence, ADivergenceNoCheckExpectsIsTheVerdict) {
  SceneFile f = loadSuite({"spring_oscillator"}, PBA_SCENES_DIR).front();
  f.scene.timeStep = 0.5;  // omega dt = 5 for k = 100, m = 1
  f.scene.stepCount = 200;
  const SceneResult r = runScene(f, {"core"});
  ASSERT_FALSE(r.rows.empty());
  for (const Row& w : r.rows) {
    EXPECT_EQ(w.verdict, Verdict::Diverged) << w.check;
    EXPECT_EQ(w.note.rfind("diverged at step ", 0), 0u);
  }
}
}  // namespace
