// SPDX-License-Identifier: MIT
#include "crosscheck/run/number_format.h"

#include <cmath>
#include <cstdio>

namespace pba::crosscheck {

std::string formatNumber(double v) {
  if (std::isnan(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

}  // namespace pba::crosscheck
