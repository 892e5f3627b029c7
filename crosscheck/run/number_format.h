// SPDX-License-Identifier: MIT
// The one formatting of numbers in every report file and message ("%.9g"): a run's divergence message (runner.cpp)
// is its first user, hence this stage; the report and the commands write every number with it.
#pragma once
#include <string>

namespace pba::crosscheck {

/// Fixed formatting of numbers in every report file ("" for NaN).
std::string formatNumber(double v);

}  // namespace pba::crosscheck
