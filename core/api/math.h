// SPDX-License-Identifier: MIT
// Vector types shared by core, the adapters and the harness (doubles throughout, STYLE.md).
#pragma once
#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>

namespace pba {
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
}  // namespace pba

/// Contract check in core: stays on in every build of this project (tests rely on it).
#define PBA_ASSERT(cond)                                                                \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (0)
