// SPDX-License-Identifier: MIT
// Small deterministic SVG plots for the report (no dependency: polylines, axes, a legend).
#include "crosscheck/report/plots.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"

namespace pba::crosscheck {
namespace {
// A profile's style in every plot: colour, dash and marker, one triple per profile of the registry, in its order.
// Colours: Okabe–Ito (distinguishable with the common colour-vision deficiencies), its orange and sky blue
// darkened and its yellow replaced by a dark gold so that every stroke has 3:1 contrast on white, then wine and
// grey. The sphere scenes show ten profiles at once, each in its own colour; box2d and box2d-defaults (box scenes
// only, never beside ode) share ode's and ode-defaults' colours with another dash and marker.
struct Style {
  const char* colour;
  const char* dash;
  Marker marker;
};
constexpr Style kStyles[] = {
    {"#000000", "", Marker::Plus},             // analytic
    {"#0072B2", "", Marker::Circle},           // core
    {"#3A98D4", "7 3", Marker::Square},        // core-symplectic
    {"#D55E00", "2 2", Marker::Triangle},      // core-printed
    {"#009E73", "", Marker::Diamond},          // bullet
    {"#C48500", "7 3", Marker::Cross},         // bullet-defaults
    {"#CC79A7", "", Marker::TriangleDown},     // ode
    {"#997700", "8 3 2 3", Marker::Square},    // ode-defaults
    {"#CC79A7", "8 3 2 3", Marker::Circle},    // box2d
    {"#997700", "2 2", Marker::Diamond},       // box2d-defaults
    {"#882255", "8 3 2 3", Marker::Triangle},  // core-midpoint
    {"#666666", "2 2", Marker::Cross},         // core-rk4
};
constexpr std::size_t kStyleCount = sizeof kStyles / sizeof kStyles[0];
const char* kColours[] = {"#000000", "#0072B2", "#3A98D4", "#D55E00", "#009E73",
                          "#C48500", "#CC79A7", "#997700", "#882255", "#666666"};
const char* kDashes[] = {"", "7 3", "2 2", "8 3 2 3"};
constexpr int kMarkerCount = 7;

constexpr double kW = 680, kH = 300, kL = 78, kR = 170, kT = 20, kB = 40;

struct Axes {
  double x0, x1, y0, y1;
  double px(double x) const { return kL + (x - x0) / (x1 - x0) * (kW - kL - kR); }
  double py(double y) const { return kT + (y1 - y) / (y1 - y0) * (kH - kT - kB); }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Tick step of 1, 2 or 5 × 10^n giving about 5 intervals over `span`.
double niceStep(double span) {
  const double raw = span / 5.0, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string tick(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return b;
}

std::string frame(const Axes& a, const std::string& xLabel, const std::string& yLabel, double xStep = 0.0) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kW) + "\" height=\"" + num(kH) +
                  "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"" + num(kW) + "\" height=\"" +
                  num(kH) + "\" fill=\"white\"/>\n";
  s += "<rect x=\"" + num(kL) + "\" y=\"" + num(kT) + "\" width=\"" + num(kW - kL - kR) + "\" height=\"" +
       num(kH - kT - kB) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  const double dx = xStep > 0.0 ? xStep : niceStep(a.x1 - a.x0), dy = niceStep(a.y1 - a.y0);
  for (double x = std::ceil(a.x0 / dx - 1e-9) * dx; x <= a.x1 + 1e-9 * dx; x += dx)
    s += "<text x=\"" + num(a.px(x)) + "\" y=\"" + num(kH - kB + 14) + "\" text-anchor=\"middle\">" + tick(x) +
         "</text>\n";
  for (double y = std::ceil(a.y0 / dy - 1e-9) * dy; y <= a.y1 + 1e-9 * dy; y += dy) {
    s += "<text x=\"" + num(kL - 4) + "\" y=\"" + num(a.py(y) + 4) + "\" text-anchor=\"end\">" + tick(y) + "</text>\n";
    s += "<line x1=\"" + num(kL) + "\" x2=\"" + num(kW - kR) + "\" y1=\"" + num(a.py(y)) + "\" y2=\"" + num(a.py(y)) +
         "\" stroke=\"#eee\"/>\n";
  }
  s += "<text x=\"" + num((kL + kW - kR) / 2) + "\" y=\"" + num(kH - 6) + "\" text-anchor=\"middle\">" + xLabel +
       "</text>\n";
  s += "<text x=\"12\" y=\"" + num(kH / 2) + "\" transform=\"rotate(-90 12 " + num(kH / 2) +
       ")\" text-anchor=\"middle\">" + yLabel + "</text>\n";
  return s;
}

std::string legend(std::size_t slot, const std::string& name, const char* colour, const char* dash,
                   std::optional<Marker> marker = std::nullopt) {
  const double y = kT + 10 + 16 * static_cast<double>(slot);
  std::string s = "<line x1=\"" + num(kW - kR + 6) + "\" y1=\"" + num(y) + "\" x2=\"" + num(kW - kR + 34) + "\" y2=\"" +
                  num(y) + "\" stroke=\"" + colour + "\" stroke-width=\"2\" stroke-dasharray=\"" + dash + "\"/>";
  if (marker) s += markerPath(*marker, {{kW - kR + 20, y}}, colour);
  return s + "<text x=\"" + num(kW - kR + 38) + "\" y=\"" + num(y + 4) + "\">" + name + "</text>\n";
}

// The same style for a profile in every plot: its place in the catalog; a column past the table (a solver's) gets
// a triple of its own from the same colours, dashes and markers.
std::size_t styleIndex(const std::string& profile) {
  const std::vector<std::string> names = reportColumns();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), profile) - names.begin());
}
Style styleOf(const std::string& profile) {
  const std::size_t i = styleIndex(profile);
  if (i < kStyleCount) return kStyles[i];
  return {kColours[i % 10], kDashes[(i / 10 + 1) % 4], static_cast<Marker>((i + i / 10) % kMarkerCount)};
}

// Ramer–Douglas–Peucker on pixel coordinates: keeps the points that a polyline within `eps` px of every dropped
// one needs. Rest phases and straight flights shrink to their ends; the drawing moves by at most eps.
void simplify(const std::vector<std::pair<double, double>>& p, std::size_t a, std::size_t b, double eps,
              std::vector<bool>& keep) {
  if (b <= a + 1) return;
  const double dx = p[b].first - p[a].first, dy = p[b].second - p[a].second, len = std::hypot(dx, dy);
  double worst = -1.0;
  std::size_t at = a;
  for (std::size_t i = a + 1; i < b; ++i) {
    const double ex = p[i].first - p[a].first, ey = p[i].second - p[a].second;
    const double d = len > 0.0 ? std::fabs(dx * ey - dy * ex) / len : std::hypot(ex, ey);
    if (d > worst) worst = d, at = i;
  }
  if (worst <= eps) return;
  keep[at] = true;
  simplify(p, a, at, eps, keep);
  simplify(p, at, b, eps, keep);
}

// Where a curve's markers go: kMarkersPerCurve points spread over it, shifted by the profile's place so that the
// markers of curves that lie on each other do not hide each other.
std::vector<std::pair<double, double>> markerPoints(const std::vector<std::pair<double, double>>& p,
                                                    std::size_t style) {
  constexpr int kMarkersPerCurve = 6;
  std::vector<std::pair<double, double>> at;
  if (p.empty()) return at;
  const double shift = static_cast<double>(style % kStyleCount) / static_cast<double>(kStyleCount);
  for (int m = 0; m < kMarkersPerCurve; ++m) {
    const double f = (m + 0.15 + 0.7 * shift) / kMarkersPerCurve;
    at.push_back(p[static_cast<std::size_t>(std::lround(f * static_cast<double>(p.size() - 1)))]);
  }
  return at;
}

std::string polylinePoints(const std::vector<std::pair<double, double>>& p) {
  constexpr double kEps = 0.2;  // px: below what a 1.2 px stroke shows
  std::vector<bool> keep(p.size(), false);
  if (!p.empty()) keep.front() = keep.back() = true;
  if (p.size() > 2) simplify(p, 0, p.size() - 1, kEps, keep);
  std::string s;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (keep[i]) s += num(p[i].first) + "," + num(p[i].second) + " ";
  return s;
}
}  // namespace

const char* profileColour(const std::string& profile) { return styleOf(profile).colour; }
const char* profileDash(const std::string& profile) { return styleOf(profile).dash; }
Marker profileMarker(const std::string& profile) { return styleOf(profile).marker; }

std::string markerPath(Marker m, const std::vector<std::pair<double, double>>& at, const char* colour, bool filled) {
  constexpr double r = 3.2;  // px
  std::string d;
  for (const auto& [x, y] : at) {
    const std::string X = num(x), Y = num(y);
    switch (m) {
      case Marker::Circle: d += "M" + num(x - r) + "," + Y + "a3.2,3.2 0 1,0 6.4,0a3.2,3.2 0 1,0 -6.4,0"; break;
      case Marker::Square: d += "M" + num(x - r) + "," + num(y - r) + "h6.4v6.4h-6.4z"; break;
      case Marker::Triangle: d += "M" + X + "," + num(y - 3.8) + "l3.6,6.4h-7.2z"; break;
      case Marker::TriangleDown: d += "M" + X + "," + num(y + 3.8) + "l3.6,-6.4h-7.2z"; break;
      case Marker::Diamond: d += "M" + X + "," + num(y - 4) + "l4,4l-4,4l-4,-4z"; break;
      case Marker::Cross: d += "M" + num(x - r) + "," + num(y - r) + "l6.4,6.4m0,-6.4l-6.4,6.4"; break;
      case Marker::Plus: d += "M" + num(x - 4) + "," + Y + "h8m-4,-4v8"; break;
    }
  }
  const bool open = m == Marker::Cross || m == Marker::Plus;
  return "<path d=\"" + d + "\" fill=\"" +
         (open     ? "none"
          : filled ? colour
                   : "white") +
         "\" stroke=\"" + colour + "\" stroke-width=\"1.3\"/>";
}

std::string profileStyleSvg(const std::string& profile) {
  const Style st = styleOf(profile);
  return "<svg class=\"style\" xmlns=\"http://www.w3.org/2000/svg\" width=\"36\" height=\"12\" "
         "aria-hidden=\"true\"><line "
         "x1=\"1\" y1=\"6\" x2=\"35\" y2=\"6\" stroke=\"" +
         std::string(st.colour) + "\" stroke-width=\"2\" stroke-dasharray=\"" + st.dash + "\"/>" +
         markerPath(st.marker, {{18.0, 6.0}}, st.colour) + "</svg>";
}

namespace {
// Every profile's curves on one time axis.
std::string curvesSvg(const SceneResult& r, PlotCurves ReportedRun::*series, const std::string& what) {
  const Scene& s = r.file.scene;
  Axes a{0.0, s.duration(), 1e300, -1e300};
  for (const ReportedRun& tr : r.runs) {
    if (!tr.ok()) continue;
    for (const std::vector<double>& c : (tr.*series).curves)
      for (double h : c) a.y0 = std::min(a.y0, h), a.y1 = std::max(a.y1, h);
  }
  if (a.y0 > a.y1) a.y0 = 0.0, a.y1 = 1.0;  // nothing ran
  if (a.y1 - a.y0 < 1e-9) a.y1 = a.y0 + 1.0;
  const bool mean = s.bodies.size() > kMaxPlottedBodies;
  std::string svg = frame(a, "t (s)", mean ? "mean of " + what : what);
  std::size_t slot = 0;
  for (const ReportedRun& tr : r.runs) {
    if (!tr.ok()) continue;
    const Style st = styleOf(tr.profile);
    for (const std::vector<double>& c : (tr.*series).curves) {
      svg += "<polyline fill=\"none\" stroke=\"" + std::string(st.colour) +
             "\" stroke-width=\"1.2\" stroke-dasharray=\"" + st.dash + "\" points=\"";
      std::vector<std::pair<double, double>> points;
      for (std::size_t k = 0; k < c.size(); ++k) points.emplace_back(a.px(tr.time(k * (tr.*series).every)), a.py(c[k]));
      svg += polylinePoints(points) + "\"/>" +
             markerPath(st.marker, markerPoints(points, styleIndex(tr.profile)), st.colour) + "\n";
    }
    svg += legend(slot++, tr.profile, st.colour, st.dash, st.marker);
  }
  return svg + "</svg>\n";
}

}  // namespace

std::string trajectorySvg(const SceneResult& r) {
  return curvesSvg(r, &ReportedRun::heights,
                   r.file.scene.gravity.norm() == 0.0 ? "x (m)" : "height of lowest point (m)");
}

std::string angleSvg(const SceneResult& r) {
  return r.file.scene.hasRigid2D() ? curvesSvg(r, &ReportedRun::angles, "angle theta (rad)") : std::string();
}

namespace {
// A row of a check whose metric's items are apexes (MetricDef::apexPanel).
bool ofApexCheck(const SceneResult& r, const Row& row) {
  if (row.checkIndex >= r.file.checks.size()) return false;
  const MetricDef* m = findMetric(r.file.checks[row.checkIndex].metric);
  return m && m->apexPanel;
}

// A row the apex plots can show: an apex (quantity apex_<k>) with a reference, of a check that does not differ.
bool plottableApex(const SceneResult& r, const Row& row) {
  return ofApexCheck(r, row) && row.check.find("differs") == std::string::npos && !std::isnan(row.reference) &&
         row.quantity.rfind("apex_", 0) == 0;
}

// Rows of the scene's first apex check, in row order.
std::vector<const Row*> apexRows(const SceneResult& r) {
  std::vector<const Row*> rows;
  for (const Row& row : r.rows) {
    if (plottableApex(r, row) && row.checkIndex == r.rows.front().checkIndex) rows.push_back(&row);
  }
  for (const Row& row : r.rows) {  // the first apex check may not be the first check
    if (rows.empty() && plottableApex(r, row)) {
      for (const Row& w : r.rows)
        if (w.checkIndex == row.checkIndex && plottableApex(r, w)) rows.push_back(&w);
    }
  }
  return rows;
}

double apexIndex(const Row& row) { return std::stod(row.quantity.substr(5)); }

std::vector<std::string> enginesOf(const std::vector<const Row*>& rows) {
  std::vector<std::string> engines;
  for (const Row* row : rows)
    if (std::find(engines.begin(), engines.end(), row->engine) == engines.end()) engines.push_back(row->engine);
  return engines;
}

// One panel: per apex k, the band [lo, hi] of the reference, then a dot per profile.
template <class Band, class Value>
std::string apexPanel(const std::vector<const Row*>& rows, const std::string& yLabel, Band band, Value value,
                      bool judgedOnly) {
  Axes a{0.5, 0.5, 0.0, 0.0};
  for (const Row* row : rows) {
    if (judgedOnly && row->verdict == Verdict::Info) continue;
    a.x1 = std::max(a.x1, apexIndex(*row) + 0.5);
    const auto [lo, hi] = band(*row);
    a.y0 = std::min({a.y0, lo, std::isnan(row->measured) ? 0.0 : value(*row)});
    a.y1 = std::max({a.y1, hi, std::isnan(row->measured) ? 0.0 : value(*row)});
  }
  const double pad = 0.08 * (a.y1 - a.y0 > 0 ? a.y1 - a.y0 : 1.0);
  a.y0 -= pad, a.y1 += pad;
  std::string svg = frame(a, "apex k", yLabel, 1.0);
  for (const Row* row : rows) {
    if (row->engine != rows.front()->engine) continue;
    const double k = apexIndex(*row);
    const auto [lo, hi] = band(*row);
    svg += "<rect x=\"" + num(a.px(k - 0.35)) + "\" y=\"" + num(a.py(hi)) + "\" width=\"" +
           num(a.px(k + 0.35) - a.px(k - 0.35)) + "\" height=\"" + num(std::max(1.0, a.py(lo) - a.py(hi))) +
           "\" fill=\"#cccccc\"/>\n";
  }
  svg += legend(0, "reference ± tolerance", "#cccccc", "");
  std::vector<std::string> engines = enginesOf(rows);
  std::size_t slot = 1;
  for (std::size_t e = 0; e < engines.size(); ++e) {
    const Style st = styleOf(engines[e]);
    std::vector<std::pair<double, double>> at;
    for (const Row* row : rows) {
      if (row->engine != engines[e] || std::isnan(row->measured) || (judgedOnly && row->verdict == Verdict::Info))
        continue;
      const double k = apexIndex(*row) - 0.25 + 0.5 * static_cast<double>(e) / static_cast<double>(engines.size());
      at.emplace_back(a.px(k), a.py(value(*row)));
    }
    if (at.empty()) continue;
    svg += markerPath(st.marker, at, st.colour, true) + "\n";
    svg += legend(slot++, engines[e], st.colour, st.dash, st.marker);
  }
  return svg + "</svg>\n";
}
}  // namespace

bool hasApexPlot(const SceneResult& r) { return !apexRows(r).empty(); }

std::string apexSvg(const SceneResult& r) {
  const std::vector<const Row*> rows = apexRows(r);
  if (rows.empty()) return "";
  return apexPanel(
      rows, "apex height (m)",
      [](const Row& w) { return std::make_pair(w.reference - w.tolerance, w.reference + w.tolerance); },
      [](const Row& w) { return w.measured; }, false);
}

std::string apexDeviationSvg(const SceneResult& r) {
  const std::vector<const Row*> rows = apexRows(r);
  if (rows.empty()) return "";
  return apexPanel(
      rows, "apex - reference (m)", [](const Row& w) { return std::make_pair(-w.tolerance, w.tolerance); },
      [](const Row& w) { return w.deviation; }, true);
}

}  // namespace pba::crosscheck
