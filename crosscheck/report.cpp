// SPDX-License-Identifier: MIT
// Report files. Deterministic: rows in suite order, fixed number formatting, no timestamps.
#include "crosscheck/report.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "crosscheck/profiles.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {

std::string formatNumber(double v) {
  if (std::isnan(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

namespace {
// Worst verdict of a (check, profile) group: error > diverged > fail > n/a > info > pass.
int rank(const std::string& v) {
  static const std::map<std::string, int> r = {{"pass", 0}, {"info", 1}, {"n/a", 2}, {"fail", 3}, {"diverged", 4}, {"error", 5}};
  return r.at(v);
}

std::map<std::pair<std::size_t, std::string>, std::string> groupVerdicts(const SceneResult& r) {
  std::map<std::pair<std::size_t, std::string>, std::string> g;
  for (const Row& row : r.rows) {
    auto key = std::make_pair(row.checkIndex, row.engine);
    auto it = g.find(key);
    if (it == g.end() || rank(row.verdict) > rank(it->second)) g[key] = row.verdict;
  }
  return g;
}

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string checksCsv(const std::vector<SceneResult>& results) {
  std::string s = "scene,engine,check,quantity,measured,reference,deviation,tolerance,unit,verdict\n";
  for (const SceneResult& r : results) {
    for (const Row& w : r.rows) {
      s += csvField(w.scene) + "," + w.engine + "," + csvField(w.check) + "," + w.quantity + "," + formatNumber(w.measured) +
           "," + formatNumber(w.reference) + "," + formatNumber(w.deviation) + "," + formatNumber(w.tolerance) + "," +
           w.unit + "," + w.verdict + "\n";
    }
  }
  return s;
}

std::string trajectoryCsv(const Trajectory& tr, int every) {
  std::string s = "step,t,body,x,y,z,angle,vx,vy,vz,omega\n";
  for (std::size_t i = 0; i < tr.sampleCount(); i += static_cast<std::size_t>(every)) {
    for (std::size_t b = 0; b < tr.bodyCount; ++b) {
      const BodyState& st = tr.at(i, b);
      s += std::to_string(i) + "," + formatNumber(tr.time(i)) + "," + std::to_string(b);
      for (double v : {st.position.x(), st.position.y(), st.position.z(), st.angle, st.velocity.x(), st.velocity.y(),
                       st.velocity.z(), st.angularVelocity}) {
        s += "," + formatNumber(v);
      }
      s += "\n";
    }
  }
  return s;
}

nlohmann::ordered_json resultsJson(const std::vector<SceneResult>& results) {
  nlohmann::ordered_json j;
  j["scenes"] = nlohmann::ordered_json::array();
  for (const SceneResult& r : results) {
    nlohmann::ordered_json sc = {{"name", r.file.scene.name}, {"title", r.file.scene.title}};
    for (const Trajectory& tr : r.runs) sc["runs"][tr.profile] = {{"status", static_cast<int>(tr.status)}, {"message", tr.message}};
    for (const Row& w : r.rows) {
      sc["rows"].push_back({{"engine", w.engine}, {"check", w.check}, {"quantity", w.quantity},
                            {"measured", formatNumber(w.measured)}, {"reference", formatNumber(w.reference)},
                            {"deviation", formatNumber(w.deviation)}, {"tolerance", formatNumber(w.tolerance)},
                            {"unit", w.unit}, {"verdict", w.verdict}, {"note", w.note}});
    }
    j["scenes"].push_back(sc);
  }
  return j;
}
}  // namespace

Tally tally(const std::vector<SceneResult>& results) {
  Tally t;
  for (const SceneResult& r : results) {
    for (const auto& [key, verdict] : groupVerdicts(r)) {
      if (verdict == "pass") ++t.passed;
      else if (verdict == "n/a") ++t.skipped;
      else if (verdict != "info") ++t.failed;
    }
  }
  return t;
}

std::string summaryMarkdown(const std::vector<SceneResult>& results);  // summary.cpp

void writeReport(const std::vector<SceneResult>& results, const std::string& outDir) {
  const fs::path out = fs::absolute(outDir).lexically_normal();
  const fs::path parent = out.has_filename() ? out.parent_path() : out.parent_path().parent_path();
  const fs::path target = out.has_filename() ? out : out.parent_path();
  fs::create_directories(parent);
  const fs::path tmp = parent / (".crosscheck-tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  try {
    writeFile(tmp / "checks.csv", checksCsv(results));
    writeFile(tmp / "results.json", resultsJson(results).dump(1) + "\n");
    writeFile(tmp / "summary.md", summaryMarkdown(results));
    writeFile(tmp / "index.html", indexHtml(results));
    for (const SceneResult& r : results) {
      const std::string& name = r.file.scene.name;
      writeFile(tmp / "plots" / (name + "_trajectory.svg"), trajectorySvg(r));
      if (r.file.scene.hasRigid2D()) writeFile(tmp / "plots" / (name + "_angle.svg"), angleSvg(r));
      if (hasApexPlot(r)) {
        writeFile(tmp / "plots" / (name + "_apex.svg"), apexSvg(r));
        writeFile(tmp / "plots" / (name + "_apex_deviation.svg"), apexDeviationSvg(r));
      }
      for (const Trajectory& tr : r.runs) {
        if (tr.ok()) writeFile(tmp / "trajectories" / name / (tr.profile + ".csv"), trajectoryCsv(tr, r.file.scene.sampleEvery));
      }
    }
    // The benchmark's files are written by `crosscheck bench`, not by the suite: carry them over.
    for (const char* keep : {"bench.md", "bench.csv", "bench_boxes.md", "bench_boxes.csv"}) {
      if (fs::exists(target / keep)) fs::copy_file(target / keep, tmp / keep);
    }
    // Swap: the old report is moved aside, the new one renamed in, then the old one removed.
    const fs::path old = parent / (".crosscheck-old-" + std::to_string(::getpid()));
    fs::remove_all(old);
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(tmp, target);
    fs::remove_all(old);
  } catch (const std::exception& e) {
    fs::remove_all(tmp);
    throw std::runtime_error(std::string("writing the report: ") + e.what());
  }
}

}  // namespace pba::crosscheck
