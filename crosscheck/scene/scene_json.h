// SPDX-License-Identifier: MIT
// `crosscheck scene S --json`: a loaded scene with every default and material resolved, in the schema of
// docs/solver-protocol.md, for a solver written in any language.
#pragma once
#include <cstddef>
#include <ostream>

#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// The schema's version: the "schema_version" key. A change that a reader of the previous version could misread
/// (a key renamed, removed or given another meaning or unit) increments it; a key added does not.
inline constexpr int kSceneSchemaVersion = 1;

/// Entries of `contacts` (every pair that can touch) the JSON holds at most. Each is a line of about 130 bytes, and
/// about 680 bytes once Python's json.load holds it (elastic_gas, 500 spheres: 124 750 pairs, 16 MB, 85 MB in Python,
/// measured): 10^6 pairs, eight times the suite's largest, are 130 MB of text and 700 MB in Python. More is refused.
inline constexpr std::size_t kMaxSceneJsonContacts = 1000000;
/// The entries `contacts` would have, counted without listing them.
std::size_t contactCount(const Scene& scene);
/// Throws InputError ("file:1:1: bodies: …", exit 4) when the scene has more than kMaxSceneJsonContacts pairs.
void requireSceneJsonSize(const SceneFile& file);

/// Writes `scene` as JSON (docs/solver-protocol.md): its keys in a fixed order, numbers that read back exactly, pure
/// ASCII; the same scene gives the same bytes.
void writeSceneJson(const Scene& scene, std::ostream& out);

}  // namespace pba::crosscheck
