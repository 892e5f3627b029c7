// SPDX-License-Identifier: MIT
// SVG plots (plots.cpp): heights against time for every profile, and apex heights with the tolerance band.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// The marker a profile's curves carry (a few per curve) and its apex dots are drawn with.
enum class Marker { Circle, Square, Triangle, Diamond, Cross, TriangleDown, Plus };

/// The same colour, dash pattern and marker for a profile in every plot, replay and legend: chosen by its place in
/// the catalog, a distinct triple for each profile, every colour readable on white (plots.cpp kStyles).
const char* profileColour(const std::string& profile);
const char* profileDash(const std::string& profile);
Marker profileMarker(const std::string& profile);
/// One SVG path of `marker` at each point (px), in `colour`: open (white inside) or filled.
std::string markerPath(Marker marker, const std::vector<std::pair<double, double>>& at, const char* colour,
                       bool filled = false);
/// A 36 × 12 px inline SVG of the profile's line and marker, for legends outside the plots.
std::string profileStyleSvg(const std::string& profile);

std::string trajectorySvg(const SceneResult& r);
std::string angleSvg(const SceneResult& r);          ///< theta(t) of every box and polygon; "" when the scene has none
std::string apexSvg(const SceneResult& r);           ///< "" when the scene has no apex_heights check
bool hasApexPlot(const SceneResult& r);              ///< whether apexSvg(r) is non-empty, without drawing it
std::string apexDeviationSvg(const SceneResult& r);  ///< judged profiles only: measured - reference, band ± tolerance

}  // namespace pba::crosscheck
