// SPDX-License-Identifier: MIT
// Report files. Deterministic: rows in suite order, fixed number formatting, no timestamps.
//
// The report folder (report_folder.cpp), designed so that `--out` never deletes or overwrites a file crosscheck did
// not write:
// - Every report folder carries a marker, `.crosscheck-report`: a fixed header line, then the relative path of every
//   file crosscheck wrote there, sorted (no time, no pid: reports/ stays byte-identical from run to run). `bench`
//   adds its files to it.
// - `--out D` is checked before anything runs (bad input, exit 4): D absent or an empty folder is fine; a folder whose
//   marker lists every file in it (and whose sub-folders all lead to one) is a report, which may be replaced.
//   Anything else is refused naming one file that is not crosscheck's (a report from before the marker too): a
//   folder of the user's, a report the user added a file to (we refuse rather than merge: a merge could not be one
//   rename), a file, or a link (links are never followed: D a link is refused, a link inside is an entry of its own).
// - The new report is written completely into `.crosscheck-tmp-PID` next to D, each write checked (close included;
//   SIGXFSZ is ignored so a file size limit is EFBIG). Only then D is checked again, renamed `.crosscheck-old-PID`,
//   the new folder renamed D, and of the old one only the files it lists are removed, then the folders that leaves
//   empty. A failure before the swap removes the temporary folder and leaves D as it was (exit 3).
// - bench's files of an old report are carried over as they are: a file copied, a link recreated as the same link. So
//   is mutants.md, the mutation score scripts/mutants writes, which a report folder may hold unlisted in its marker.
// - A run starts by removing the `.crosscheck-tmp-PID` and `.crosscheck-old-PID` folders next to D whose process is
//   gone (kill(PID, 0) fails with ESRCH); those of a live process (a concurrent run) are left alone, and an old
//   report loses only its own files.
#include "crosscheck/report/report.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/report/html.h"
#include "crosscheck/report/plots.h"
#include "crosscheck/report/report_folder.h"
#include "crosscheck/report/summary.h"
#include "crosscheck/run/number_format.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {

namespace {
// Worst verdict of a (check, profile) group: error > diverged > fail > n/a > info > pass, the order of enum Verdict.
int rank(Verdict v) { return static_cast<int>(v); }

std::map<std::pair<std::size_t, std::string>, Verdict> groupVerdicts(const SceneResult& r) {
  std::map<std::pair<std::size_t, std::string>, Verdict> g;
  for (const Row& row : r.rows) {
    auto key = std::make_pair(row.checkIndex, row.engine);
    auto it = g.find(key);
    if (it == g.end() || rank(row.verdict) > rank(it->second)) g[key] = row.verdict;
  }
  return g;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string checksCsv(const std::vector<SceneResult>& results) {
  std::string s = "scene,engine,check,quantity,measured,reference,deviation,tolerance,unit,verdict,use\n";
  for (const SceneResult& r : results) {
    for (const Row& w : r.rows) {
      s += csvField(w.scene) + "," + w.engine + "," + csvField(w.check) + "," + w.quantity + "," +
           formatNumber(w.measured) + "," + formatNumber(w.reference) + "," + formatNumber(w.deviation) + "," +
           formatNumber(w.tolerance) + "," + w.unit + "," + verdictText(w.verdict) + "," + formatNumber(rowUse(w)) +
           "\n";
    }
  }
  return s;
}

// trajectories/<scene>/<profile>.csv: the run every scene.sampleEvery steps (its csv samples, reportedRuns()).
std::string trajectoryCsv(const ReportedRun& run) {
  std::string s = "step,t,body,x,y,z,angle,vx,vy,vz,omega\n";
  for (std::size_t k = 0; k < run.csv.count(); ++k) {
    const std::size_t i = run.csv.step(k);
    for (std::size_t b = 0; b < run.csv.bodyCount; ++b) {
      const BodyState& st = run.csv.at(k, b);
      s += std::to_string(i) + "," + formatNumber(run.time(i)) + "," + std::to_string(b);
      for (double v : {st.position.x(), st.position.y(), st.position.z(), st.angle, st.velocity.x(), st.velocity.y(),
                       st.velocity.z(), st.angularVelocity}) {
        s += "," + formatNumber(v);
      }
      s += "\n";
    }
  }
  return s;
}

// Each check of the scene with its use over the judged rows and over the informational ones ("" when none).
nlohmann::ordered_json checksJson(const SceneResult& r) {
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.file.checks.size(); ++i) {
    const CheckSpec& c = r.file.checks[i];
    checks.push_back({{"index", i + 1},
                      {"metric", c.metric},
                      {"mode", c.mode == CheckMode::Differ ? "differ" : "agree"},
                      {"use", formatNumber(checkUse(r.rows, i, false))},
                      {"informational_use", formatNumber(checkUse(r.rows, i, true))}});
  }
  return checks;
}

nlohmann::ordered_json resultsJson(const std::vector<SceneResult>& results) {
  nlohmann::ordered_json j;
  j["scenes"] = nlohmann::ordered_json::array();
  for (const SceneResult& r : results) {
    nlohmann::ordered_json sc = {{"name", r.file.scene.name}, {"title", r.file.scene.title}};
    for (const ReportedRun& tr : r.runs)
      sc["runs"][tr.profile] = {{"status", static_cast<int>(tr.status)}, {"message", tr.message}};
    for (const Row& w : r.rows) {
      sc["rows"].push_back({{"engine", w.engine},
                            {"check", w.check},
                            {"quantity", w.quantity},
                            {"measured", formatNumber(w.measured)},
                            {"reference", formatNumber(w.reference)},
                            {"deviation", formatNumber(w.deviation)},
                            {"tolerance", formatNumber(w.tolerance)},
                            {"unit", w.unit},
                            {"verdict", verdictText(w.verdict)},
                            {"use", formatNumber(rowUse(w))},
                            {"note", w.note}});
    }
    sc["checks"] = checksJson(r);
    j["scenes"].push_back(sc);
  }
  return j;
}
}  // namespace

Tally tally(const std::vector<SceneResult>& results) {
  Tally t;
  for (const SceneResult& r : results) {
    for (const auto& [key, verdict] : groupVerdicts(r)) {
      if (verdict == Verdict::Pass) ++t.passed;
      else if (verdict == Verdict::NotApplicable) ++t.skipped;
      else if (verdict != Verdict::Info) ++t.failed;
    }
  }
  return t;
}

void writeReport(const std::vector<SceneResult>& results, const std::string& outDir,
                 const std::vector<ExtraFile>& extra) {
  StagedReport staged(outDir);
  for (const ExtraFile& f : extra) staged.write(f.path, f.bytes);
  staged.write("checks.csv", checksCsv(results));
  staged.write("results.json", resultsJson(results).dump(1) + "\n");
  staged.write("summary.md", summaryMarkdown(results));
  staged.write("index.html", indexHtml(results));
  for (const SceneResult& r : results) {
    const std::string& name = r.file.scene.name;
    staged.write("plots/" + name + "_trajectory.svg", trajectorySvg(r));
    if (r.file.scene.hasRigid2D()) staged.write("plots/" + name + "_angle.svg", angleSvg(r));
    if (hasApexPlot(r)) {
      staged.write("plots/" + name + "_apex.svg", apexSvg(r));
      staged.write("plots/" + name + "_apex_deviation.svg", apexDeviationSvg(r));
    }
    for (const ReportedRun& run : r.runs) {
      if (run.ok()) staged.write("trajectories/" + name + "/" + run.profile + ".csv", trajectoryCsv(run));
    }
  }
  // bench's files (written by `crosscheck bench`) and the mutation score (scripts/mutants) are carried over.
  std::vector<std::string> carried = benchFiles();
  carried.push_back(kMutantsFile);
  staged.replace(carried);
}

}  // namespace pba::crosscheck
