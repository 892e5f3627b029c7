// SPDX-License-Identifier: MIT
// The force tables of a scene file between bodies: [[springs]] (F8) and [[attractions]] (F9).
#pragma once
#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck::detail {

/// One [[springs]] table: `bodies` (one body and an `anchor`, or two bodies), `k` (N/m, > 0), `rest_length`
/// (m, >= 0). Particles and spheres of a 3D scene only.
void readSpring(const TableReader& r, Scene& s, const ObjectNames& names);
/// One [[attractions]] table: `bodies` (two different bodies), `G` (N m²/kg², > 0); a pair is given once.
void readAttraction(const TableReader& r, Scene& s, const ObjectNames& names);

}  // namespace pba::crosscheck::detail
