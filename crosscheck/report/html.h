// SPDX-License-Identifier: MIT
// index.html (html.cpp; its scene × profile matrix: html_matrix.cpp): the whole report as one self-contained page.
#pragma once
#include <string>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// index.html: matrix, errata, then per scene its note, a canvas replay of every profile side by side, the plots
/// inline and the checks tables. No network needed.
std::string indexHtml(const std::vector<SceneResult>& results);

}  // namespace pba::crosscheck
