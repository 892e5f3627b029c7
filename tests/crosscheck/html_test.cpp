// SPDX-License-Identifier: MIT
// index.html: text from files is escaped, the page follows the DOM the browser test drives, and the replay data
// decodes back to the runs within the stated quantum.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "crosscheck/checks/scene_result.h"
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
