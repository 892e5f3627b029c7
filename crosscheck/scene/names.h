// SPDX-License-Identifier: MIT
// Names the scene loader validates against: metrics (profiles: crosscheck/profiles/profile_registry.h).
#pragma once
#include <string>
#include <vector>

namespace pba::crosscheck {
/// Every metric a check may name.
const std::vector<std::string>& metricNames();
/// Metrics taken over all bodies of the scene: their checks have no `body`.
bool isSceneWideMetric(const std::string& metric);
/// The items a metric measures, by the label a check's `quantities` names them with (metrics*.cpp, checks.cpp give
/// them these labels): a pattern ends in <n> (1, 2, …: apex_<n>), <t> (a time: ke_t<t>) or <dt> (a dt of the
/// sweep: sign_dt_<dt>). `rigid`: the body is a box or polygon (omega, d_angle are measured for those only).
std::vector<std::string> metricQuantities(const std::string& metric, bool rigid);
/// The quantities every item of `metric` carries for its expressions (t, k, v_impact, ...): the one list of them.
/// Empty for an unknown metric.
const std::vector<std::string>& metricItemQuantities(const std::string& metric);
}  // namespace pba::crosscheck
