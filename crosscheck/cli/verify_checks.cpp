// SPDX-License-Identifier: MIT
// verify's own checks and closing lines (see verify_checks.h).
#include "crosscheck/cli/verify_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "crosscheck/cli/verify_models.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"

namespace pba::crosscheck {
namespace {
std::string g3(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", d);
  return b;
}

bool names(const std::vector<std::string>& list, const std::string& p) {
  return std::find(list.begin(), list.end(), p) != list.end();
}

// Whether some check of `file` grades `as` from a file.
bool gradesFrom(const SceneFile& file, const std::string& as) {
  return std::any_of(file.checks.begin(), file.checks.end(),
                     [&](const CheckSpec& c) { return names(c.profiles, as) && whyAFileCannotBeGraded(c).empty(); });
}

// "a, b, c": the suite's scenes with a check that grades `as` from a file; "" when the suite cannot be read.
std::string scenesThatGrade(const std::string& as, const std::string& scenesDir) {
  std::string out;
  try {
    for (const SceneFile& f : loadSuite({}, scenesDir))
      if (gradesFrom(f, as)) out += (out.empty() ? "" : ", ") + f.scene.name;
  } catch (const InputError&) {  // a broken suite file is not this command's problem: the list is left out
  }
  return out;
}

// The columns whose rounding moves a measured value of `unit` (m, m/s, rad, rad/s); empty for other units.
std::vector<std::string> columnsOf(const std::string& unit) {
  if (unit == "m" || unit.rfind("m ", 0) == 0) return {"x", "y", "z"};
  if (unit == "m/s") return {"vx", "vy", "vz"};
  if (unit == "rad") return {"angle"};
  if (unit == "rad/s") return {"omega"};
  return {};
}

// The unit of a state column.
std::string unitOf(const std::string& column) {
  if (column == "angle") return "rad";
  if (column == "omega") return "rad/s";
  return column[0] == 'v' ? "m/s" : "m";
}

// The short column that rounds a value of `unit` the most, or nullptr.
const ShortColumn* coarsest(const std::vector<ShortColumn>& shortColumns, const std::string& unit) {
  const ShortColumn* worst = nullptr;
  for (const ShortColumn& c : shortColumns)
    if (names(columnsOf(unit), c.column) && (!worst || c.rounding > worst->rounding)) worst = &c;
  return worst;
}

// "diverged at step 30 (t = 0.75 s)": a run's message without the detail after its first ": ".
std::string shortReason(const Trajectory& tr) { return tr.message.substr(0, tr.message.find(": ")); }

}  // namespace

std::string whyAFileCannotBeGraded(const CheckSpec& c) {
  const MetricDef& m = metricDef(c.metric);
  if (m.runs == MetricRuns::DtSweep)
    return "it runs the scene at other time steps, and a trajectory read from a file has one";
  if (m.stepsTheEngine) return "it takes single steps of the engine from chosen states, which a trajectory cannot give";
  if (!c.passes.empty())  // F16: the check is about core at these pass counts; a file cannot say how many it used
    return "it runs core at its own collision pass counts (F16), and a trajectory read from a file is one run at "
           "the solver's own count";
  return "";
}

void requireACheckFor(const SceneFile& file, const std::string& as, const std::string& scenesDir) {
  if (gradesFrom(file, as)) return;
  std::string why;
  for (const CheckSpec& c : file.checks)
    if (names(c.profiles, as)) why += (why.empty() ? "" : "; ") + c.metric + ": " + whyAFileCannotBeGraded(c);
  const std::string others = scenesThatGrade(as, scenesDir);
  throw InputError({"(command line):1:1: --scene: scene '" + file.scene.name + "' has no check that grades '" + as +
                    "' from a trajectory file" +
                    (why.empty() ? " (none of its checks judges " + as + ")" : " (" + why + ")") +
                    (others.empty() ? "" : "; the scenes that do: " + others)});
}

void requireDigitsFor(const std::string& csv, const std::vector<ShortColumn>& shortColumns,
                      const std::vector<GradedCheck>& graded, const SceneFile& file) {
  std::vector<std::string> problems;
  for (const GradedCheck& g : graded) {
    if (!g.judges) continue;
    for (const Row& r : g.rows) {
      const ShortColumn* c = coarsest(shortColumns, r.unit);
      if (!c || !(c->rounding >= r.tolerance)) continue;
      problems.push_back(csv + ":" + std::to_string(c->line) + ":" + std::to_string(c->at) + ": " +
                         (c->from.empty() ? c->column : c->from) + ": written with at most " +
                         std::to_string(c->digits) + " significant digits (" + c->text + "): rounding moves " +
                         (c->from.empty() ? "a value" : "the velocity " + c->column + " taken from it") + " by up to " +
                         g3(c->rounding) + " " + unitOf(c->column) + ", at least the tolerance " +
                         formatNumber(r.tolerance) + " " + r.unit + " of check " + std::to_string(g.index + 1) + " (" +
                         file.checks[g.index].metric +
                         (r.quantity == file.checks[g.index].metric ? "" : ", " + r.quantity) +
                         "), which these digits cannot decide; write every value with 17 significant digits "
                         "(printf %.17g, std::setprecision(17), Python repr)");
      break;  // one problem a check
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

void printShortColumns(std::ostream& out, const std::string& csv, const std::vector<ShortColumn>& shortColumns) {
  for (const ShortColumn& c : shortColumns)
    if (c.from.empty())
      out << "warning: " << csv << ":" << c.line << ":" << c.at << ": " << c.column << ": written with at most "
          << c.digits << " significant digits (" << c.text
          << "), not the 17 that read back a double: rounding moves a value by up "
          << "to " << g3(c.rounding) << " " << unitOf(c.column)
          << ", below every judged tolerance in its unit; write %.17g to keep it exact\n";
}

void printNearestModels(std::ostream& out, const Scene& scene, const Trajectory& mine,
                        const std::vector<std::pair<std::string, double>>& distances, const std::string& reading) {
  out << "\nnearest models (RMS distance of positions over the run"
      << (reading.empty() ? "" : ", each under the reading of " + reading) << "):";
  if (!mine.ok()) {
    out << " not compared: your run " << shortReason(mine) << "\n";
    return;
  }
  for (const auto& [engine, d] : distances) {
    if (std::isfinite(d)) {
      out << " " << engine << " " << g3(d) << " m;";
      continue;
    }
    const Trajectory model = runProfile(scene, engine);  // why it has no distance: rare, so run again to say it
    const bool ran = model.ok() || model.status == RunStatus::Diverged;
    out << " " << engine << (ran ? " not compared: " : " not run: ")
        << (model.ok() ? "its bodies are not the file's" : shortReason(model)) << ";";
  }
  out << "\n";
}

SchemeVerdict printScheme(std::ostream& out, const Scene& scene, const Trajectory& mine, const std::string& as,
                          const std::vector<ShortColumn>& shortColumns,
                          const std::vector<std::pair<std::string, double>>& modelDistances,
                          const std::string& claimedEngine, const std::string& otherEngine) {
  using Kind = SchemeVerdict::Kind;
  const std::string other = otherScheme(as);
  out << "scheme: ";
  if (!mine.ok())
    return out << "not compared: your run " << shortReason(mine) << " (the checks judge it)\n", SchemeVerdict{};
  const Trajectory claimedRun = runProfile(scene, claimedEngine), otherRun = runProfile(scene, otherEngine);
  for (const Trajectory* t : {&claimedRun, &otherRun})
    if (!t->ok())
      return out << "not compared: " << t->profile << "'s own run " << shortReason(*t) << "\n", SchemeVerdict{};
  const double apart = rmsDistance(claimedRun, otherRun), toAs = rmsDistance(mine, claimedRun),
               toOther = rmsDistance(mine, otherRun), half = apart / 2.0;
  double rounding = 0.0;  // the most the CSV's digits move a position, m (the norm of its columns' roundings)
  for (const ShortColumn& c : shortColumns)
    if (names(columnsOf("m"), c.column)) rounding = std::hypot(rounding, c.rounding);
  out << "your run is " << g3(toAs) << " m RMS from " << claimedEngine << ", " << g3(toOther) << " m from "
      << otherEngine << "; the two schemes are " << g3(apart) << " m apart on this scene";
  if (!(half > rounding))
    return out << (apart == 0.0 ? ": it cannot tell them apart" : ", no more than twice the CSV's rounding")
               << " (not judged)\n",
           SchemeVerdict{};
  // A run within d of one scheme is at least (apart - d) from the other: half the distance splits them.
  out << ", and a run within half that (" << g3(half) << " m) of one is not the other: ";
  if (toAs < half) return out << "it is " << as << "\n", SchemeVerdict{Kind::Claimed, toAs, half};
  // The other scheme, unless a hint model (the claimed scheme with a mistake) is nearer still: then it is that one.
  const bool nearestIsOther = std::none_of(modelDistances.begin(), modelDistances.end(),
                                           [&](const auto& m) { return m.first != other && m.second < toOther; });
  if (toOther < half && nearestIsOther)
    return out << "FAIL: it is " << other << ", not " << as << " (or grade it with --as " << other << ")\n",
           SchemeVerdict{Kind::Other, toAs, half};
  out << "it is neither (not judged: the checks judge it" << (toOther < half ? "; a hint model is nearer" : "")
      << ")\n";
  return {Kind::Neither, toAs, half};
}

std::string compareStepByStep(const VerifyOptions& o, const std::string& sceneName) {
  const std::string folder = "verify-" + o.as;
  return "compare your trajectory with " + o.as + "'s step by step: `crosscheck run " + o.scene + " --engine " + o.as +
         " --out " + folder + "` writes it to " + folder + "/trajectories/" + sceneName + "/" + o.as +
         ".csv (one row every sample_every steps)";
}
}  // namespace pba::crosscheck
