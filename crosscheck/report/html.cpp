// SPDX-License-Identifier: MIT
// index.html: the report as one self-contained page (docs/report.md); its matrix is html_matrix.cpp's. Every text
// that comes from a file is escaped; the replay data is sampled to a fixed budget so the page stays small; no network
// is needed to open it.
#include "crosscheck/report/html.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/errata.h"
#include "crosscheck/report/html_matrix.h"
#include "crosscheck/report/html_text.h"
#include "crosscheck/report/plots.h"
#include "crosscheck/report/report.h"
#include "crosscheck/report/report_assets.h"  // generated from report_assets/: kReportCss, kReportJs
#include "crosscheck/report/summary.h"
#include "crosscheck/run/number_format.h"

namespace pba::crosscheck {
namespace {
using Json = nlohmann::ordered_json;

// ---- Replay data -------------------------------------------------------------------------------------------------

// The frames themselves are sampled in the worker, to a budget (reportedRuns(), checks/scene_result.cpp).
// Canvas width: up to six views on a row of a 1400 px page, 180 to 300 px each.
double canvasWidth(std::size_t views) {
  return std::clamp(1300.0 / static_cast<double>(std::min<std::size_t>(views, 6)) - 14.0, 180.0, 300.0);
}
constexpr double kQuanta = 2000;         // positions in units of the view's size / kQuanta (0.15 px)
constexpr double kAngleQuantum = 0.002;  // rad

double boundingRadius(const Body& b) {
  if (b.shape == Shape::Sphere) return b.radius;
  double r = 0.0;
  for (const Vec2& v : outline(b)) r = std::max(r, v.norm());
  return r;
}

std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return b;
}
Json num(double v) { return std::strtod(shortNumber(v).c_str(), nullptr); }  // dumped as its 6 digits

struct View {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(double x, double y, double r) {
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  }
  double w = 0.0, h = 0.0;  ///< its size once replayView() has framed it (the widened side as computed, not x1 - x0)
};

struct Replay {
  Json data;
  std::size_t frames = 0, stride = 1;
  int width = 0, height = 0;
  std::vector<const ReportedRun*> runs;
};

// The view: everything that moves or stands, over every frame of every run, with a margin. One scale on both axes;
// a flat or tall view is widened about its middle to a canvas of sensible shape.
View replayView(const Scene& sc, const std::vector<const ReportedRun*>& runs) {
  View v;
  for (const ReportedRun* run : runs)
    for (std::size_t f = 0; f < run->replay.count(); ++f)
      for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
        const BodyState& s = run->replay.at(f, b);
        v.add(s.position.x(), s.position.y(), boundingRadius(sc.bodies[b]));
      }
  for (const StaticSphere& s : sc.staticSpheres) v.add(s.center.x(), s.center.y(), s.radius);
  for (const Triangle& t : sc.triangles)
    for (const Vec3& p : {t.a, t.b, t.c}) v.add(p.x(), p.y(), 0.0);
  for (const Spring& s : sc.springs)
    if (s.anchored()) v.add(s.anchor.x(), s.anchor.y(), 0.0);
  double w = v.x1 - v.x0, h = v.y1 - v.y0;
  const double extent = std::max({w, h, 1e-3});
  v.x0 -= 0.06 * extent, v.x1 += 0.06 * extent, v.y0 -= 0.06 * extent, v.y1 += 0.06 * extent;
  w = v.x1 - v.x0, h = v.y1 - v.y0;
  const double aspect = std::clamp(h / w, 0.3, 1.6);
  if (h < aspect * w) v.y0 -= (aspect * w - h) / 2, v.y1 += (aspect * w - h) / 2, h = aspect * w;
  if (w < h / aspect) v.x0 -= (h / aspect - w) / 2, v.x1 += (h / aspect - w) / 2, w = h / aspect;
  v.w = w, v.h = h;
  return v;
}

// What stands in the scene and the shapes of its bodies, as the page draws them.
void addSceneShapes(Json& d, const Scene& sc) {
  d["bodies"] = Json::array();
  for (const Body& b : sc.bodies) {
    if (b.shape == Shape::Particle) d["bodies"].push_back({{"s", "dot"}});
    else if (b.shape == Shape::Sphere) d["bodies"].push_back({{"s", "circle"}, {"r", num(b.radius)}});
    else {
      Json vs = Json::array();
      for (const Vec2& p : outline(b)) vs.push_back(num(p.x())), vs.push_back(num(p.y()));
      d["bodies"].push_back({{"s", "poly"}, {"v", vs}});
    }
  }
  d["planes"] = Json::array();
  for (const Plane& p : sc.planes) {
    const double nx = p.normal.x(), ny = p.normal.y(), len = std::hypot(nx, ny);
    if (len < 1e-9) continue;  // parallel to the view (a front or back wall)
    d["planes"].push_back({num(p.point.x()), num(p.point.y()), num(nx / len), num(ny / len)});
  }
  d["spheres"] = Json::array();
  for (const StaticSphere& s : sc.staticSpheres)
    d["spheres"].push_back({num(s.center.x()), num(s.center.y()), num(s.radius)});
  d["triangles"] = Json::array();
  for (const Triangle& t : sc.triangles)
    d["triangles"].push_back({num(t.a.x()), num(t.a.y()), num(t.b.x()), num(t.b.y()), num(t.c.x()), num(t.c.y())});
  auto bodyIndex = [&](const std::string& name) {
    for (std::size_t i = 0; i < sc.bodies.size(); ++i)
      if (sc.bodies[i].name == name) return static_cast<int>(i);
    return -1;
  };
  d["springs"] = Json::array();
  for (const Spring& s : sc.springs) {
    if (s.anchored()) d["springs"].push_back({bodyIndex(s.first), -1, num(s.anchor.x()), num(s.anchor.y())});
    else d["springs"].push_back({bodyIndex(s.first), bodyIndex(s.second)});
  }
}

// A run's frames: frame-major, k channels per body (x, y, angle), each the change since the previous frame in
// quanta (positions in q, angles in kAngleQuantum).
Json replayDeltas(const SampledStates& frames, double q, std::size_t k) {
  Json values = Json::array();
  std::vector<long long> last(frames.bodyCount * k, 0);
  for (std::size_t f = 0; f < frames.count(); ++f)
    for (std::size_t b = 0; b < frames.bodyCount; ++b) {
      const BodyState& s = frames.at(f, b);
      const double channel[3] = {s.position.x() / q, s.position.y() / q, s.angle / kAngleQuantum};
      for (std::size_t j = 0; j < k; ++j) {
        const long long now = std::llround(channel[j]);
        values.push_back(now - last[b * k + j]);
        last[b * k + j] = now;
      }
    }
  return values;
}

Replay buildReplay(const SceneResult& r) {
  Replay rp;
  const Scene& sc = r.file.scene;
  for (const ReportedRun& run : r.runs)
    if (run.replay.count() > 0) rp.runs.push_back(&run);
  if (rp.runs.empty()) return rp;
  rp.frames = rp.runs.front()->replay.count();
  rp.stride = rp.runs.front()->replay.every;
  const View v = replayView(sc, rp.runs);
  rp.width = static_cast<int>(canvasWidth(rp.runs.size()));
  rp.height = static_cast<int>(std::lround(rp.width * v.h / v.w));
  const double q = num(std::max(v.w, v.h) / kQuanta).get<double>();  // as the page reads it
  const std::size_t k = sc.hasRigid2D() ? 3 : 2;

  Json& d = rp.data;
  d["scene"] = sc.name;
  d["frames"] = rp.frames;
  d["frameDt"] = num(static_cast<double>(rp.stride) * sc.timeStep);
  d["view"] = {num(v.x0), num(v.y0), num(v.x1), num(v.y1)};
  d["q"] = num(q);
  d["aq"] = kAngleQuantum;
  d["k"] = k;
  addSceneShapes(d, sc);
  d["runs"] = Json::array();
  for (const ReportedRun* run : rp.runs) {
    d["runs"].push_back(
        {{"profile", run->profile}, {"colour", profileColour(run->profile)}, {"d", replayDeltas(run->replay, q, k)}});
  }
  return rp;
}

// ---- Page sections -----------------------------------------------------------------------------------------------

std::string headerHtml(const std::vector<SceneResult>& results) {
  const Tally t = tally(results);
  std::string s =
      "<header><h1>Crosscheck report</h1>\n<p>Generated by <code>crosscheck run</code>; never edited by "
      "hand. Formula ids (F1–F29) are the course's, listed in <code>docs/formulas.md</code>. The same results as "
      "<code>summary.md</code>, <code>checks.csv</code> and <code>results.json</code> beside this file.</p>\n";
  s += "<p class=\"tally\"><code>crosscheck: " + std::to_string(t.passed) + " passed, " + std::to_string(t.failed) +
       " failed, " + std::to_string(t.skipped) +
       " skipped</code> (counted per check and profile; <em>info</em> rows are reported, not judged).</p>\n"
       "<p>How to read it: the matrix gives each scene's verdict per engine profile; a scene's section (folded: click "
       "its title, or a scene in the matrix) then says what it teaches, replays every profile side by side, plots "
       "the trajectories, and lists every check with the reason for its tolerance. After the scenes: the errata (the "
       "course's printed formulas against the corrected ones, measured) and the profiles and their settings.</p>\n"
       "</header>\n";
  return s;
}

// The table of contents: the matrix, every scene (folded sections), the errata and the profiles.
std::string tocHtml(const std::vector<SceneResult>& results) {
  std::string s =
      "<nav id=\"toc\"><h2>Contents</h2>\n<p><a href=\"#matrix-section\">Scene × profile matrix</a> · <a "
      "href=\"#errata\">Errata</a> · <a href=\"#profiles\">Profiles and their settings</a> · <button "
      "type=\"button\" id=\"open-all\">open every section</button> <button type=\"button\" id=\"fold-all\">fold "
      "every section</button></p>\n<ol class=\"scenes\">";
  for (const SceneResult& r : results)
    s += "<li><a href=\"#" + escapeHtml(r.file.scene.name) + "\" title=\"" + escapeHtml(r.file.scene.title) + "\">" +
         escapeHtml(r.file.scene.name) + "</a></li>";
  return s + "</ol></nav>\n";
}

std::string profilesHtml(const std::vector<SceneResult>& results) {
  std::string s =
      "<section id=\"profiles\"><details class=\"fold\"><summary><h2>Profiles and their "
      "settings</h2></summary>\n<table "
      "class=\"profiles\"><thead><tr><th>profile</th>"
      "<th>what it is</th><th>settings</th></tr></thead><tbody>\n";
  for (const auto& [p, settings] : profileSettings(results)) {
    s += "<tr><td><span class=\"swatch\" style=\"background:" + std::string(profileColour(p)) + "\"></span>" +
         profileStyleSvg(p) + " <code>" + escapeHtml(p) + "</code></td><td>" + escapeHtml(columnDescription(p)) +
         "</td><td><details><summary>settings</summary>" + escapeHtml(settings) + "</details></td></tr>\n";
  }
  return s + "</tbody></table></details></section>\n";
}

std::string errataHtml(const std::vector<SceneResult>& results) {
  std::string s =
      "<section id=\"errata\"><details class=\"fold\"><summary><h2>Errata: the printed formulas against the "
      "corrected ones</h2></summary>\n<p>Where "
      "<code>docs/formulas.md</code> corrects the course, <code>core-printed</code> runs the formula as printed "
      "and a <em>differ</em> check pins the difference as a fact; the corrected form runs in "
      "<code>core</code> (<code>core-rk4</code> for the spring and the orbit, whose explicit-Euler errors "
      "are its own).</p>\n<div class=\"scroll\"><table class=\"errata\"><thead><tr><th>id</th><th>what</th>"
      "<th>as printed</th><th>corrected</th><th>scene</th><th>printed form (core-printed)</th><th>corrected "
      "form</th></tr></thead><tbody>\n";
  for (const Erratum& e : errata()) {
    s += "<tr><td>" + escapeHtml(e.id) + "</td><td>" + escapeHtml(e.what) + "</td><td><code>" + escapeHtml(e.printed) +
         "</code></td><td><code>" + escapeHtml(e.corrected) + "</code></td><td><a href=\"#" + escapeHtml(e.scene) +
         "\">" + escapeHtml(e.scene) + "</a></td><td>" + escapeHtml(erratumMeasured(results, e, true)) + "</td><td>" +
         escapeHtml(erratumMeasured(results, e, false)) + "</td></tr>\n";
  }
  return s + "</tbody></table></div></details></section>\n";
}

std::string replayHtml(const SceneResult& r, const Replay& rp) {
  const Scene& sc = r.file.scene;
  std::string s;
  if (rp.runs.empty()) return "<p class=\"sampling\">No replay: no profile ran this scene to the end.</p>\n";
  s += "<div class=\"replay\" data-scene=\"" + escapeHtml(sc.name) + "\" data-frame=\"0\" data-frames=\"" +
       std::to_string(rp.frames) +
       "\">\n<div class=\"controls\"><button type=\"button\" class=\"play\">Play</button> "
       "<input type=\"range\" class=\"time\" min=\"0\" max=\"" +
       std::to_string(rp.frames - 1) +
       "\" value=\"0\" step=\"1\" aria-label=\"time\"> <label>speed <select class=\"speed\">";
  for (const char* speed : {"0.1", "0.25", "0.5", "1", "2", "4"})
    s += std::string("<option value=\"") + speed + "\"" + (std::string(speed) == "1" ? " selected" : "") + ">" + speed +
         "×</option>";
  s += "</select></label> <span class=\"clock\">t = 0 s</span></div>\n<div class=\"views\">";
  for (const ReportedRun* tr : rp.runs) {
    const MatrixCell c = matrixCell(r, tr->profile);
    s += "<figure><canvas width=\"" + std::to_string(rp.width) + "\" height=\"" + std::to_string(rp.height) +
         "\" aria-label=\"replay of " + escapeHtml(tr->profile) +
         "\"></canvas><figcaption><span class=\"swatch\" style=\"background:" + profileColour(tr->profile) +
         "\"></span>" + escapeHtml(tr->profile) + " <span class=\"" + cellClass(c) + " key\">" + escapeHtml(c.label()) +
         "</span></figcaption></figure>";
  }
  s += "</div>\n<p class=\"sampling\">Seen along −z, the same scale in every view. One frame every " +
       shortNumber(rp.stride * sc.timeStep) + " s (" + std::to_string(rp.stride) + " step" +
       (rp.stride > 1 ? "s" : "") + "), " + std::to_string(rp.frames) + " frames, positions to " +
       shortNumber(100.0 / kQuanta) + " % of the view: a replay to look at; the checks use every step.";
  s += "</p>\n";
  std::string failed, cannot;
  std::size_t cannotCount = 0;
  for (const ReportedRun& tr : r.runs) {
    if (tr.ok()) continue;
    const std::string item = "<li><code>" + escapeHtml(tr.profile) + "</code>: " + escapeHtml(tr.message) + "</li>";
    if (tr.status == RunStatus::Diverged || tr.status == RunStatus::Error) failed += item;
    else cannot += item, ++cannotCount;
  }
  if (!failed.empty()) s += "<ul class=\"notes\">" + failed + "</ul>\n";
  if (cannotCount)
    s += "<details class=\"sampling\"><summary>Not shown: " + std::to_string(cannotCount) + " profile" +
         (cannotCount > 1 ? "s" : "") + " did not run this scene (why)</summary><ul>" + cannot + "</ul></details>\n";
  return s + "</div>\n";
}

// The rows of check `i` (or kSchemeCheck) as a table, then their notes.
std::string rowsTableHtml(const SceneResult& r, std::size_t i) {
  std::string s =
      "<div class=\"scroll\"><table "
      "class=\"checks\"><thead><tr><th>profile</th><th>quantity</th><th>measured</th><th>reference"
      "</th><th>deviation</th><th>tolerance</th><th>use</th><th>unit</th><th>verdict</th></tr></thead><tbody>\n";
  std::set<std::string> notes;
  for (const Row& w : r.rows) {
    if (w.checkIndex != i) continue;
    s += "<tr><td>" + escapeHtml(w.engine) + "</td><td>" + escapeHtml(w.quantity) + "</td><td>" +
         formatNumber(w.measured) + "</td><td>" + formatNumber(w.reference) + "</td><td>" + formatNumber(w.deviation) +
         "</td><td>" + formatNumber(w.tolerance) + "</td><td>" + formatUse(rowUse(w)) + "</td><td>" +
         escapeHtml(w.unit) + "</td><td class=\"" + verdictClass(w.verdict) + "\">" +
         escapeHtml(w.verdict == Verdict::Fail ? std::string("FAIL") : verdictText(w.verdict)) + "</td></tr>\n";
    if (!w.note.empty()) notes.insert(w.engine + ": " + w.note);
    if (w.verdict == Verdict::Info)
      notes.insert(w.engine + " is informational, not judged." + largestDepartureOf(r, i, w.engine) +
                   " Why it differs: " + columnDescription(w.engine) + ".");
  }
  s += "</tbody></table></div>\n";
  if (!notes.empty()) {
    s += "<ul class=\"notes\">";
    for (const std::string& n : notes) s += "<li>" + escapeHtml(n) + "</li>";
    s += "</ul>\n";
  }
  return s;
}

// A check's heading: its number, metric and bodies, what it is compared with (a reference profile or an expected
// value, an expected offset), its window and its tolerance.
std::string checkHeading(const CheckSpec& c, std::size_t i) {
  std::string head = "Check " + std::to_string(i + 1) + ": <code>" + escapeHtml(c.metric) + "</code> of " +
                     (c.body.empty() ? std::string("all bodies") : "<code>" + escapeHtml(c.body) + "</code>") + " " +
                     (c.mode == CheckMode::Differ ? "must <strong>differ</strong> from " : "against ");
  if (c.reference.empty()) {
    head += "<code>" + escapeHtml(c.expected) + "</code>";
  } else {
    head += "<code>" + escapeHtml(c.reference) + "</code>";
    if (!c.expected.empty()) head += " (expected <code>" + escapeHtml(c.expected) + "</code>)";
  }
  if (!c.offset.empty())
    head += ", expected offset <code>" + escapeHtml(c.offset) + "</code> " + metricDef(c.metric).offsetUnit;
  if (c.until > 0.0) head += ", on the runs up to t = " + formatNumber(c.until) + " s";
  return head + ", tolerance <code>" + escapeHtml(c.tolerance) + "</code>";
}

std::string checkHtml(const SceneResult& r, std::size_t i) {
  const CheckSpec& c = r.file.checks[i];
  std::string s = "<div class=\"check\"><h3>" + checkHeading(c, i) +
                  "</h3>\n<p class=\"why\">Why this tolerance: " + escapeHtml(c.why) + "</p>\n";
  const std::string use = checkUseSentence(r, i);
  if (!use.empty()) s += "<p class=\"use\">" + escapeHtml(use) + "</p>\n";
  return s + rowsTableHtml(r, i) + "</div>\n";
}

// A solver column's scheme rows (kSchemeCheck): verify's test of the integrator, beside the scene's checks.
std::string schemeHtml(const SceneResult& r) {
  if (std::none_of(r.rows.begin(), r.rows.end(), [](const Row& w) { return w.checkIndex == kSchemeCheck; })) return "";
  return "<div class=\"check\"><h3>Scheme of each solver column</h3>\n<p class=\"why\">Its run's RMS distance to the "
         "claimed scheme's, against half the distance between the two schemes on this scene; it fails when the run is "
         "the other scheme (verify's scheme line).</p>\n" +
         rowsTableHtml(r, kSchemeCheck) + "</div>\n";
}

std::string figure(const std::string& svg, const std::string& caption) {
  return "<figure class=\"plot\">" + svg + "<figcaption>" + caption + "</figcaption></figure>\n";
}

// A folded scene's line after its title: its rows by verdict ("32 pass, 1 FAIL, 12 info").
std::string sceneDigest(const SceneResult& r) {
  int pass = 0, fail = 0, info = 0, other = 0;
  for (const Row& w : r.rows)
    pass += w.verdict == Verdict::Pass, fail += w.verdict == Verdict::Fail, info += w.verdict == Verdict::Info,
        other += isFailure(w.verdict) && w.verdict != Verdict::Fail;
  std::string s = std::to_string(pass) + " pass";
  if (fail) s += ", " + std::to_string(fail) + " FAIL";
  if (other) s += ", " + std::to_string(other) + " diverged or error";
  if (info) s += ", " + std::to_string(info) + " info";
  return s + " rows";
}

std::string sceneHtml(const SceneResult& r, const Replay& rp) {
  const Scene& sc = r.file.scene;
  std::string s = "<section class=\"scene\" id=\"" + escapeHtml(sc.name) + "\"><details class=\"fold\"><summary><h2>" +
                  escapeHtml(sc.name) + ": " + escapeHtml(sc.title) + "</h2> <span class=\"digest\">" +
                  escapeHtml(sceneDigest(r)) +
                  "</span></summary>\n<p><a class=\"top\" href=\"#matrix-section\">matrix ↑</a></p>\n<p "
                  "class=\"note\">" +
                  escapeHtml(sc.note) + "</p>\n";
  s += "<p class=\"facts\">dt = " + formatNumber(sc.timeStep) + " s, " + std::to_string(sc.stepCount) + " steps (" +
       formatNumber(sc.duration()) + " s), " + std::to_string(sc.bodies.size()) + " bodies, " +
       std::to_string(sc.planes.size()) + " planes.</p>\n";
  s += replayHtml(r, rp);
  s += "<div class=\"plots\">" +
       figure(trajectorySvg(r), sc.gravity.norm() == 0.0 ? "x against time, every profile"
                                                         : "height of the lowest point against time, every profile");
  if (sc.hasRigid2D()) s += figure(angleSvg(r), "angle θ(t) of every box and polygon");
  if (hasApexPlot(r)) {
    s += figure(apexSvg(r), "apex heights; grey: reference ± tolerance");
    s += figure(apexDeviationSvg(r), "apex − reference for the judged profiles; grey: ± tolerance");
  }
  s += "</div>\n";
  for (std::size_t i = 0; i < r.file.checks.size(); ++i) s += checkHtml(r, i);
  return s + schemeHtml(r) + "</details></section>\n";
}

// JSON inside <script>: "<" never appears outside strings in JSON, and inside them \u003c means the same, so no
// "</script>" or "<!--" from a file can end the block.
std::string scriptJson(const Json& j) {
  const std::string raw = j.dump(-1, ' ', true);
  std::string o;
  o.reserve(raw.size());
  for (char c : raw) o += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return o;
}
}  // namespace

std::string indexHtml(const std::vector<SceneResult>& results) {
  std::string sections;
  Json replays = Json::array();
  for (const SceneResult& r : results) {
    Replay rp = buildReplay(r);
    sections += sceneHtml(r, rp);
    if (!rp.runs.empty()) replays.push_back(std::move(rp.data));
  }
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"viewport\" "
      "content=\"width=device-width, initial-scale=1\">\n<title>Crosscheck report</title>\n<style>\n";
  s += kReportCss;
  s += "</style></head>\n<body>\n" + headerHtml(results) + tocHtml(results) + matrixHtml(results) + sections +
       errataHtml(results) + profilesHtml(results);
  s += "<script type=\"application/json\" id=\"replay-data\">" + scriptJson(replays) + "</script>\n<script>\n";
  s += kReportJs;
  return s + "</script>\n</body></html>\n";
}

}  // namespace pba::crosscheck
