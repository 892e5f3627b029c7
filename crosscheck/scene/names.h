// SPDX-License-Identifier: MIT
// Names the scene loader validates against: profiles (the metrics are in metrics/metric_registry.h).
#pragma once
#include <string>
#include <vector>

namespace pba::crosscheck {
/// Every profile name the harness knows (built or not), in report order.
const std::vector<std::string>& profileNames();
}  // namespace pba::crosscheck
