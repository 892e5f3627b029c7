// SPDX-License-Identifier: MIT
// index.html's scene × profile matrix (html_matrix.cpp).
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// The matrix section of index.html (id "matrix-section"): the key to its colours, then a row per scene and a column
/// per profile of shownProfiles(), each cell its matrixCell() label with a tooltip saying more, then
/// notBuiltSentence() under the table when some profile was not built.
std::string matrixHtml(const std::vector<SceneResult>& results);

}  // namespace pba::crosscheck
