// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// Maps a point of W to SVG coordinates.
using SvgMap = std::function<std::pair<double, double>(const Vec2&)>;

/// @brief Draws the forbidden ground of `terrain` within the box [lo_W, hi_W] as group `terrain`
/// (dark fill), the layer under run.svg's footprints and explain.svg's areas.
void draw_terrain(SvgWriter& svg, const Terrain& terrain, const Vec2& lo_W, const Vec2& hi_W, const SvgMap& to_svg);

/// @brief A terrain on its own (`crawlsim terrain --svg`): the box [lo_W, hi_W] with a metre grid,
/// the forbidden ground and the realised fraction of forbidden cells.
std::string terrain_figure(const Terrain& terrain, const Vec2& lo_W, const Vec2& hi_W, const std::string& title);

}  // namespace crawlsim
