// SPDX-License-Identifier: MIT
// index.html: text from files is escaped, the page follows the DOM the browser test drives (folded sections, a table
// of contents, the matrix in its box), the replay data decodes back to the runs within the stated quantum; the
// matrix cells say an informational profile's departure and what a reference was the reference of; every profile
// has its own plot style, readable on white.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/html.h"
#include "crosscheck/report/plots.h"
#include "crosscheck/report/summary.h"
#include "crosscheck/run/runner.h"
#include "crosscheck/scene/suite.h"

namespace {
using namespace pba::crosscheck;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

SceneResult bounce(const std::vector<std::string>& engines) {
  return runScene(loadSuite({"bounce_e08"}, PBA_SCENES_DIR).front(), engines);
}

nlohmann::json replayData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t a = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
}

TEST(IndexHtml, EscapesTextFromSceneFiles) {
  SceneResult r = bounce({"core"});
  r.file.scene.title = "<b>bold</b> & \"quoted\"";
  r.file.scene.note = "</script><script>alert(1)</script><!--";
  const std::string html = indexHtml({r});
  EXPECT_NE(html.find("&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;"), std::string::npos);
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(count(html, "</script>"), 2u) << "only the page's own two script blocks may close";
  EXPECT_EQ(html.find("<!--"), std::string::npos);
}

TEST(IndexHtml, EscapesNamesInsideTheReplayData) {
  SceneResult r = bounce({"core"});
  r.file.scene.name = "x</script><script>y";
  const std::string html = indexHtml({r});
  EXPECT_EQ(count(html, "</script>"), 2u);
  EXPECT_EQ(replayData(html)[0]["scene"], "x</script><script>y") << "the JSON still reads back as the name";
}

TEST(IndexHtml, FollowsTheBrowserTestsContract) {
  const SceneResult r = bounce({"core", "core-symplectic"});
  const std::string html = indexHtml({r});
  EXPECT_NE(html.find("<table id=\"matrix\">"), std::string::npos);
  EXPECT_NE(html.find("<tr data-scene=\"bounce_e08\">"), std::string::npos);
  EXPECT_NE(html.find("<section class=\"scene\" id=\"bounce_e08\">"), std::string::npos);
  EXPECT_NE(html.find("<div class=\"replay\" data-scene=\"bounce_e08\" data-frame=\"0\""), std::string::npos);
  EXPECT_EQ(count(html, "<canvas "), 2u) << "one view per profile that ran";
  EXPECT_NE(html.find("<button type=\"button\" class=\"play\">"), std::string::npos);
  EXPECT_NE(html.find("class=\"time\""), std::string::npos);
  EXPECT_NE(html.find("class=\"speed\""), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos) << "plots inline";
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg")) << "no address but the SVG namespace";
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(IndexHtml, ScenesAreFoldedSectionsUnderATableOfContents) {
  const std::string html = indexHtml({bounce({"core"})});
  EXPECT_NE(html.find("<nav id=\"toc\">"), std::string::npos);
  EXPECT_NE(html.find("<li><a href=\"#bounce_e08\""), std::string::npos) << "the scene in the table of contents";
  EXPECT_NE(html.find("<section class=\"scene\" id=\"bounce_e08\"><details class=\"fold\"><summary><h2>"),
            std::string::npos);
  EXPECT_EQ(html.find("<details class=\"fold\" open"), std::string::npos) << "every section folded until opened";
  EXPECT_NE(html.find("<section id=\"errata\"><details class=\"fold\">"), std::string::npos);
  EXPECT_NE(html.find("<div id=\"matrix-box\"><table id=\"matrix\">"), std::string::npos);
  EXPECT_NE(html.find("addEventListener(\"hashchange\""), std::string::npos) << "a deep link opens its section";
}

namespace {
Row row(const std::string& engine, double measured, double reference, double tolerance, const std::string& unit,
        Verdict verdict, std::size_t check = 0) {
  Row w;
  w.engine = engine, w.quantity = "apex_1", w.check = "apex_heights(ball) vs analytic", w.unit = unit;
  w.measured = measured, w.reference = reference, w.deviation = measured - reference, w.tolerance = tolerance;
  w.verdict = verdict, w.checkIndex = check;
  return w;
}
}  // namespace

// Oracle: the definition, (measured - reference) / |reference| in %, by hand.
TEST(ReportDeparture, InPercentOfTheReferenceOrAbsoluteWhereTheReferenceIsWithinTheToleranceOfZero) {
  const Row apex = row("bullet-defaults", 2.09063377, 6.4, 0.014, "m", Verdict::Info);
  EXPECT_TRUE(departure(apex).percent);
  EXPECT_EQ(departure(apex).text(), "-67.3 %");  // (2.0906 - 6.4) / 6.4 = -0.6733
  EXPECT_EQ(departureSentence(apex), "apex_1 -4.30936623 m (-67.3 %)");
  const Row spin = row("bullet-defaults", 0.671517244, -6.89e-16, 1e-9, "rad/s", Verdict::Info);
  EXPECT_FALSE(departure(spin).percent) << "a reference of 1e-16 makes a percentage meaningless";
  EXPECT_EQ(departure(spin).text(), "+0.672 rad/s");
  EXPECT_EQ(departureSentence(spin), "apex_1 0.671517244 rad/s");
  EXPECT_EQ(departure(row("x", -0.0509, 0.0, 1e-6, "1", Verdict::Info)).text(), "-0.0509") << "dimensionless";
  EXPECT_EQ(departure(row("x", 1.0 + 5.7e-8, 1.0, 0.0, "m", Verdict::Info)).text(), "+5.7e-06 %");
}

TEST(ReportDeparture, TheLargestIsTheRowOfLargestUseWhateverItsUnit) {
  const Row small = row("p", 10.5, 10.0, 0.01, "m", Verdict::Info);  // 5 %, 50 tolerances
  const Row large = row("p", 0.2, 0.1, 1.0, "m/s", Verdict::Info);   // 100 %, 0.1 tolerance
  const Row none = row("p", NAN, 1.0, 0.1, "m", Verdict::Info);      // nothing measured
  EXPECT_EQ(largestDeparture({&large, &small, &none}), &small);
  EXPECT_EQ(largestDeparture({&none}), nullptr);
}

// A scene where analytic's whole run is not applicable, but one windowed check takes it as its reference, with a
// judged profile (two rows: one passes, one fails) and an informational one.
SceneResult windowedReference() {
  SceneResult r;
  CheckSpec c;
  c.metric = "rebound_velocity", c.body = "box", c.reference = "analytic", c.until = 0.6;
  r.file.checks = {c};
  for (const char* p : {"analytic", "core", "bullet-defaults"}) {
    ReportedRun run;
    run.profile = p;
    if (run.profile == "analytic") run.status = RunStatus::NotApplicable, run.message = "lost a contact at t = 1 s";
    r.profiles.push_back(p), r.runs.push_back(run);
  }
  r.rows = {row("core", 1.0, 1.0, 0.1, "m/s", Verdict::Pass), row("core", 2.0, 1.0, 0.1, "m/s", Verdict::Fail),
            row("bullet-defaults", 0.25, 1.0, 0.1, "m/s", Verdict::Info)};
  return r;
}

TEST(MatrixCell, AReferenceSaysWhatItWasTheReferenceOfNotNa) {
  const SceneResult r = windowedReference();
  const MatrixCell analytic = matrixCell(r, "analytic");
  EXPECT_TRUE(analytic.isReference());
  EXPECT_EQ(analytic.label(), "ref 1: 1/2 pass, t ≤ 0.6 s");
  EXPECT_FALSE(matrixCell(r, "core").isReference());
  EXPECT_EQ(matrixCell(r, "core").label(), "FAIL 1/2 (10.00)");
  const std::string html = indexHtml({r});
  EXPECT_NE(html.find("<td class=\"v-ref\" title=\"reference of 1 check: rebound_velocity(box); their judged rows: 1 "
                      "of 2 pass, on the runs up to t = 0.6 s. The whole run: lost a contact at t = 1 s\">ref "
                      "1:<br>1/2 pass,<br>t ≤ 0.6 s</td>"),
            std::string::npos);
}

TEST(MatrixCell, AnInformationalCellGivesItsLargestDepartureNotARatioToAToleranceNobodyJudges) {
  const SceneResult r = windowedReference();
  EXPECT_EQ(matrixCell(r, "bullet-defaults").label(), "info (-75.0 %)");
  EXPECT_NE(indexHtml({r}).find(">info<br>(-75.0 %)</td>"), std::string::npos);
}

double contrastOnWhite(const std::string& hex) {
  double lum = 0.0;
  const double weights[3] = {0.2126, 0.7152, 0.0722};
  for (int i = 0; i < 3; ++i) {
    const double c = std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
    lum += weights[i] * (c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return 1.05 / (lum + 0.05);  // WCAG's contrast ratio against white (luminance 1)
}

TEST(ProfileStyles, EveryProfileHasItsOwnColourDashAndMarkerEachReadableOnWhite) {
  std::set<std::tuple<std::string, std::string, Marker>> styles;
  for (const std::string& p : reportColumns()) {
    styles.emplace(profileColour(p), profileDash(p), profileMarker(p));
    EXPECT_GE(contrastOnWhite(profileColour(p)), 3.0) << p << "'s " << profileColour(p) << " on white";
  }
  EXPECT_EQ(styles.size(), reportColumns().size()) << "two profiles share colour, dash and marker";
  EXPECT_GE(reportColumns().size(), 12u);
}

// Oracle: the run itself. Each frame's position is the sample's, rounded to the quantum q (error ≤ q/2 per
// channel, summed deltas being exact integers).
TEST(IndexHtml, ReplayDataDecodesToTheRunWithinHalfAQuantum) {
  const SceneResult r = bounce({"core"});
  const Trajectory full = runProfile(r.file.scene, "core");  // every state: the worker sends only the frames
  const nlohmann::json sc = replayData(indexHtml({r}))[0];
  const double q = sc["q"];
  const int frames = sc["frames"], k = sc["k"];
  ASSERT_EQ(k, 2);
  const double frameDt = sc["frameDt"];
  const int stride = static_cast<int>(std::lround(frameDt / r.file.scene.timeStep));
  ASSERT_GT(frames, 100);
  const nlohmann::json& d = sc["runs"][0]["d"];
  ASSERT_EQ(d.size(), static_cast<std::size_t>(frames * k));
  long long x = 0, y = 0;
  for (int f = 0; f < frames; ++f) {
    x += d[static_cast<std::size_t>(f * k)].get<long long>();
    y += d[static_cast<std::size_t>(f * k + 1)].get<long long>();
    const pba::BodyState& s = full.at(static_cast<std::size_t>(f * stride), 0);
    ASSERT_NEAR(x * q, s.position.x(), q / 2 + 1e-12) << "frame " << f;
    ASSERT_NEAR(y * q, s.position.y(), q / 2 + 1e-12) << "frame " << f;
  }
}
}  // namespace
