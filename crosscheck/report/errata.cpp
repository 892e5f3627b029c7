// SPDX-License-Identifier: MIT
// The errata report (see errata.h).
#include "crosscheck/report/errata.h"

#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/run/number_format.h"

namespace pba::crosscheck {

const std::vector<Erratum>& errata() {
  static const std::vector<Erratum> list = {
      {"F8", "spring force", "F(1->2) = -k (x2 - x1 - l_rest)",
       "F on 2 = -k (|x2 - x1| - l_rest) u, u = (x2 - x1)/|x2 - x1|", "spring_oscillator", "trajectory",
       "max_deviation", Integrator::RungeKutta4},
      {"F9", "gravitational attraction", "F = -G m1 m2 (x2 - x1) / |x2 - x1| (a 1/r law)",
       "F on 2 = -G m1 m2 (x2 - x1) / |x2 - x1|^3 (Newton's 1/r^2)", "orbit", "period", "", Integrator::RungeKutta4},
      {"F15", "sphere position correction", "p += (1+e) m2/(m1+m2) D N/(N.N)", "p += (1+e) m2/(m1+m2) D n, n = N/|N|",
       "head_on_small", "trajectory", "max_deviation"},
      {"F23", "polygon vs plane: angular update", "omega += PG x jN", "omega += (GP x jN) / I_G", "box_drop_tilted",
       "rebound_velocity", "omega"},
      {"F27", "polygon vs polygon: angular update", "omega1 += PG1 x jN", "omega1 += (G1P x jN) / I1", "box_box",
       "final_velocity", "omega"},
      {"F28", "polygon position correction", "G1 += m1/(m1+m2) D N (the heavier body moves more)",
       "G1 += m2/(m1+m2) D N (the lighter body moves more)", "box_overlap", "mass_center_drift", ""},
  };
  return list;
}

namespace {
std::string md(std::string s) {
  for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

// The first row of `scene` for `engine` whose check is on `metric` (a differ check or not) and whose item is
// `quantity` (any when empty).
const Row* find(const std::vector<SceneResult>& results, const Erratum& e, const std::string& engine, bool differ) {
  for (const SceneResult& r : results) {
    if (r.file.scene.name != e.scene) continue;
    for (const Row& row : r.rows) {
      if (row.engine != engine || row.check.rfind(e.metric, 0) != 0) continue;
      if ((row.check.find("differs from") != std::string::npos) != differ) continue;
      if (!e.quantity.empty() && row.quantity != e.quantity) continue;
      return &row;
    }
  }
  return nullptr;
}

std::string describe(const Row* row) {
  if (!row) return "not measured in this run";
  std::string s = formatNumber(row->measured) + " " + row->unit + " against " + formatNumber(row->reference) + " (" +
                  row->check.substr(row->check.find(' ') + 1) + "), deviation " + formatNumber(row->deviation) + ": " +
                  verdictText(row->verdict);
  return s;
}
}  // namespace

std::string erratumMeasured(const std::vector<SceneResult>& results, const Erratum& e, bool printed) {
  const CoreVariant printedForms{Integrator::ExplicitEuler, FormulaVariant::Printed};
  if (printed) return describe(find(results, e, coreProfileName(printedForms), true));
  return describe(find(results, e, coreProfileName({e.corrected_integrator}), false));
}

std::string errataMarkdown(const std::vector<SceneResult>& results) {
  std::string s =
      "\n## Errata: the printed formulas against the corrected ones\n\n"
      "Where `docs/formulas.md` corrects the course, `core-printed` runs the formula as printed and a `differ` check "
      "pins "
      "the difference as a fact; the corrected form runs in `core`.\n\n"
      "| id | what | as printed | corrected | scene | printed form (core-printed) | corrected form (core; core-rk4 for "
      "the spring and the orbit, whose explicit-Euler errors are its own) |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const Erratum& e : errata()) {
    s += "| " + e.id + " | " + md(e.what) + " | `" + md(e.printed) + "` | `" + md(e.corrected) + "` | [" + e.scene +
         "](#" + e.scene + ") | " + md(erratumMeasured(results, e, true)) + " | " +
         md(erratumMeasured(results, e, false)) + " |\n";
  }
  return s;
}

}  // namespace pba::crosscheck
