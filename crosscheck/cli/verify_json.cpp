// SPDX-License-Identifier: MIT
// `crosscheck verify --json` (see verify_json.h).
#include "crosscheck/cli/verify_json.h"

#include <nlohmann/json.hpp>

#include "crosscheck/checks/verdict.h"

namespace pba::crosscheck {
namespace {
using Json = nlohmann::ordered_json;

// A prose section without its leading blank line and trailing newline.
std::string trimmed(std::string s) {
  while (!s.empty() && s.front() == '\n') s.erase(s.begin());
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

Json rowJson(const Row& r) {
  return {{"quantity", r.quantity},
          {"measured", r.measured},
          {"reference", r.reference},
          {"deviation", r.deviation},
          {"tolerance", r.tolerance},
          {"unit", r.unit},
          {"verdict", verdictText(r.verdict)},
          {"use", rowUse(r)},
          {"note", r.note}};
}

Json checkJson(const VerifyReport& v, std::size_t k) {
  const GradedCheck& g = v.graded[k];
  const CheckSpec& c = v.file.checks[g.index];
  Json rows = Json::array();
  for (const Row& r : g.rows) rows.push_back(rowJson(r));
  return {{"check", g.index + 1},
          {"metric", c.metric},
          {"body", c.body},
          {"mode", c.mode == CheckMode::Differ ? "differ" : "agree"},
          {"against", c.reference.empty() ? c.expected : c.reference},
          {"tolerance", c.tolerance},
          {"why", c.why},
          {"judged", g.judges},
          {"graded_from_file", g.cannot.empty()},
          {"not_graded_because", g.cannot},
          {"failed", v.checks[k].failed},
          {"rows", rows},
          {"hint", trimmed(v.checks[k].hint)}};
}

Json readingJson(const FollowedReading& r) {
  if (!r.alternative) return nullptr;
  return {{"follows", r.engine},
          {"nearest_model", r.nearest},
          {"distance_m", r.distance},
          {"distance_to_claimed_m", r.asDistance}};
}
}  // namespace

void writeVerifyJson(std::ostream& out, const VerifyReport& v) {
  const Scene& scene = v.file.scene;
  Json checks = Json::array(), models = Json::array();
  for (std::size_t k = 0; k < v.graded.size(); ++k) checks.push_back(checkJson(v, k));
  for (const auto& [model, d] : v.nearest.distances) models.push_back({{"model", model}, {"distance_m", d}});
  const VerifyCounts& n = v.counts;
  const Json j = {{"schema_version", 1},
                  {"trajectory", v.options.trajectory},
                  {"as", v.options.as},
                  {"scene", scene.name},
                  {"title", scene.title},
                  {"dt", scene.timeStep},
                  {"steps", scene.stepCount},
                  {"header", trimmed(v.head)},
                  {"reading", readingJson(v.reading)},
                  {"checks", checks},
                  {"nearest_models", models},
                  {"scheme", {{"line", trimmed(v.schemeLine)}, {"other_scheme", n.otherScheme}}},
                  {"passed", n.judged - n.failed},
                  {"failed", n.failed},
                  {"not_applicable", n.skipped},
                  {"exit_code", v.exitCode()},
                  {"closing", trimmed(v.closing)}};
  out << j.dump(2) << "\n";
}

}  // namespace pba::crosscheck
