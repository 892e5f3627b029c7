// SPDX-License-Identifier: MIT
// The end of a run (run_end.h).
#include "crosscheck/cli/run_end.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "crosscheck/report/report.h"
#include "crosscheck/run/number_format.h"

namespace pba::crosscheck {

void RunTimes::finished(const CaseDone& d, const std::string& scene) {
  if (d.seconds <= longest) return;
  longest = d.seconds;
  longestScene = scene;
}

void RunTimes::addRuns(const std::vector<SceneResult>& results) {
  for (const SceneResult& r : results)
    for (const auto& [profile, seconds] : r.runSeconds) runSeconds[profile] += seconds;
}

namespace {
// "crosscheck: engine runs 30.12 s in all (each run's wall time, summed): jolt 9.41 s, ...", most first; "" if none.
std::string engineRunsLine(const std::map<std::string, double>& runSeconds) {
  if (runSeconds.empty()) return "";
  std::vector<std::pair<std::string, double>> most(runSeconds.begin(), runSeconds.end());
  std::stable_sort(most.begin(), most.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  double all = 0.0;
  for (const auto& p : most) all += p.second;
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "crosscheck: engine runs " << all
       << " s in all (each run's wall time, summed):";
  const char* separator = " ";
  for (const auto& [profile, seconds] : most) {
    line << separator << profile << " " << seconds << " s";
    separator = ", ";
  }
  return line.str() + "\n";
}
}  // namespace

void RunTimes::print(std::ostream& out, std::size_t scenes, const RunOptions& opt, double total) const {
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "crosscheck: " << scenes << " scene(s) in " << total
       << " s of wall time (" << (opt.inProcess ? std::string("in process") : "-j " + std::to_string(opt.jobs))
       << "): loading " << loaded << " s, running " << ran - loaded << " s, the report " << total - ran << " s";
  if (!longestScene.empty()) line << "; the longest case " << longestScene << " " << longest << " s";
  out << line.str() << "\n" << engineRunsLine(runSeconds);
}

void printFailures(const SceneResult& r) {
  for (const Row& w : r.rows) {
    if (!isFailure(w.verdict)) continue;
    std::cout << verdictText(w.verdict) << ": " << w.scene << " " << w.engine << " " << w.check << " " << w.quantity
              << " measured=" << formatNumber(w.measured) << " reference=" << formatNumber(w.reference)
              << " tolerance=" << formatNumber(w.tolerance) << (w.note.empty() ? "" : " (" + w.note + ")") << "\n";
  }
}

int closeRun(const std::vector<SceneResult>& results, std::size_t internalErrors, int skipCode) {
  const Tally t = tally(results);
  if (internalErrors) {
    std::cerr << "crosscheck: internal error in " << internalErrors << " scene(s): an engine crashed or a"
              << " worker failed; the rows it cost are verdict error, with the reason\n";
  }
  std::cout << "crosscheck: " << t.passed << " passed, " << t.failed << " failed, " << t.skipped << " skipped\n";
  if (internalErrors) return 3;
  if (t.failed) return 1;
  return t.passed == 0 ? skipCode : 0;  // nothing judged: every row n/a or info (skipCode is 0 unless --skip-code)
}

}  // namespace pba::crosscheck
