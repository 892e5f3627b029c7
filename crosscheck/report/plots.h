// SPDX-License-Identifier: MIT
// SVG plots (plots.cpp): heights against time for every profile, and apex heights with the tolerance band.
#pragma once
#include <string>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// The same colour (Okabe–Ito palette, safe for the common colour-vision deficiencies) and dash pattern for a
/// profile in every plot and replay: chosen by its place in the catalog.
const char* profileColour(const std::string& profile);
const char* profileDash(const std::string& profile);

std::string trajectorySvg(const SceneResult& r);
std::string angleSvg(const SceneResult& r);          ///< theta(t) of every box and polygon; "" when the scene has none
std::string apexSvg(const SceneResult& r);           ///< "" when the scene has no apex_heights check
bool hasApexPlot(const SceneResult& r);              ///< whether apexSvg(r) is non-empty, without drawing it
std::string apexDeviationSvg(const SceneResult& r);  ///< judged profiles only: measured - reference, band ± tolerance

}  // namespace pba::crosscheck
