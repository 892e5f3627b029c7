// SPDX-License-Identifier: MIT
// index.html's scene × profile matrix: each cell the worst verdict of a profile's checks in a scene, in short lines so
// that 16 columns fit a 1280 px window, with a tooltip for what the label leaves out.
#include "crosscheck/report/html_matrix.h"

#include <string>
#include <vector>

#include "crosscheck/checks/checks.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/html_text.h"
#include "crosscheck/report/plots.h"
#include "crosscheck/report/summary.h"
#include "crosscheck/run/number_format.h"

namespace pba::crosscheck {
namespace {

// A matrix header: the profile's name in two lines at its first '-' (the table fits a 1280 px window), its style.
std::string matrixHeader(const std::string& p) {
  const std::size_t dash = p.find('-');
  const std::string name = dash == std::string::npos
                               ? escapeHtml(p)
                               : escapeHtml(p.substr(0, dash + 1)) + "<br>" + escapeHtml(p.substr(dash + 1));
  return "<th scope=\"col\" title=\"" + escapeHtml(columnDescription(p)) + "\">" + name + "<br>" + profileStyleSvg(p) +
         "</th>";
}

// What a matrix cell's tooltip says beyond its label: the row behind an info cell's departure, the checks a
// reference cell is the reference of, the reason a profile did not run.
std::string cellTitle(const SceneResult& r, const std::string& p, const MatrixCell& c) {
  if (c.departing)
    return "largest departure from the reference: " + departureSentence(*c.departing) + " in " + c.departing->check +
           " (" + formatUse(rowUse(*c.departing)) + " times the judged profiles' tolerance); reported, not judged";
  std::string s;
  if (c.isReference()) {
    s = "reference of " + std::to_string(c.referenceChecks) + " check" + (c.referenceChecks > 1 ? "s" : "") + ":";
    for (const CheckSpec& check : r.file.checks)
      if (check.reference == p) s += " " + check.metric + (check.body.empty() ? "" : "(" + check.body + ")") + ";";
    s += " their judged rows: " + std::to_string(c.referencePassed) + " of " + std::to_string(c.referenceJudged) +
         " pass" + (c.referenceUntil > 0.0 ? ", on the runs up to t = " + formatNumber(c.referenceUntil) + " s" : "");
  }
  for (const ReportedRun& tr : r.runs)
    if (tr.profile == p && !tr.ok() && !tr.message.empty()) s += (s.empty() ? "" : ". The whole run: ") + tr.message;
  if (s.empty() && c.judged) s = "worst |deviation| / tolerance of its judged rows: " + formatUse(c.worst);
  return s;
}

// A matrix cell's label in short lines, so that the table fits a 1280 px window: "pass 3<br>(0.42)",
// "ref 8:<br>16/16 pass<br>t ≤ 0.6 s", "FAIL 1/3<br>(2.10)<br>diverged".
std::string cellLines(const std::string& label) {
  std::string s = escapeHtml(label);
  for (const char* at : {" (", ": ", ", "}) {
    for (std::size_t i = s.find(at); i != std::string::npos; i = s.find(at, i + 4))
      s.replace(i, 2, at[0] == ' ' ? "<br>(" : std::string(1, at[0]) + "<br>");
  }
  return s;
}

// A scene's row: its name, a link to its section, then its cell in each of the `shown` profiles' columns.
std::string matrixRowHtml(const SceneResult& r, const std::vector<std::string>& shown) {
  const std::string& name = r.file.scene.name;
  std::string s = "<tr data-scene=\"" + escapeHtml(name) + "\"><th scope=\"row\"><a href=\"#" + escapeHtml(name) +
                  "\">" + escapeHtml(name) + "</a></th>";
  for (const std::string& p : shown) {
    const MatrixCell c = matrixCell(r, p);
    const std::string title = cellTitle(r, p, c);
    s += "<td class=\"" + cellClass(c) + "\"" + (title.empty() ? "" : " title=\"" + escapeHtml(title) + "\"") + ">" +
         cellLines(c.label()) + "</td>";
  }
  return s + "</tr>\n";
}

}  // namespace

std::string matrixHtml(const std::vector<SceneResult>& results) {
  const std::vector<std::string> shown = shownProfiles(results);
  std::string s = "<section id=\"matrix-section\"><h2>Scene × profile</h2>\n<p>";
  for (const ExplanationPiece& piece : matrixExplanation())
    s += piece.cellText ? "<em>" + escapeHtml(piece.text) + "</em>" : escapeHtml(piece.text);
  s += " Hover a cell for its detail, a profile for what it is. <span "
       "class=\"v-pass key\">pass</span> <span class=\"v-fail key\">FAIL</span> <span class=\"v-info key\">info: "
       "reported, not judged</span> <span class=\"v-ref key\">ref: a reference</span> <span class=\"v-error "
       "key\">diverged / error</span> <span class=\"v-na key\">n/a: the engine cannot express the scene</span></p>\n"
       "<div id=\"matrix-box\"><table id=\"matrix\"><thead><tr><th scope=\"col\">scene</th>";
  for (const std::string& p : shown) s += matrixHeader(p);
  s += "</tr></thead><tbody>\n";
  for (const SceneResult& r : results) s += matrixRowHtml(r, shown);
  const std::string missing = notBuiltSentence(results);
  return s + "</tbody></table></div>" + (missing.empty() ? "" : "<p>" + escapeHtml(missing) + "</p>") + "</section>\n";
}

}  // namespace pba::crosscheck
