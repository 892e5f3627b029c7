// SPDX-License-Identifier: MIT
// `crosscheck scene S --json`: a loaded scene with every default and material resolved, in the schema of
// docs/solver-protocol.md, for a solver written in any language.
#pragma once
#include <ostream>

#include "core/api/scene.h"

namespace pba::crosscheck {

/// The schema's version: the "schema_version" key. A change that a reader of the previous version could misread
/// (a key renamed, removed or given another meaning or unit) increments it; a key added does not.
inline constexpr int kSceneSchemaVersion = 1;

/// Writes `scene` as JSON (docs/solver-protocol.md): its keys in a fixed order, numbers that read back exactly, pure
/// ASCII; the same scene gives the same bytes.
void writeSceneJson(const Scene& scene, std::ostream& out);

}  // namespace pba::crosscheck
