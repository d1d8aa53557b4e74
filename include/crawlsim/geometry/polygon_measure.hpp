// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Double-precision measures of convex polygons: the inner distance of a point and the chord along a line.

#include <utility>
#include <vector>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// Signed distance (double) from p to the boundary of a convex counter-clockwise polygon,
/// positive inside: the smallest signed distance to an edge line.
double convex_inner_distance(const std::vector<Vec2>& ccw, const Vec2& p);

/// The interval [lo, hi] of t for which p + t·u lies in a convex counter-clockwise polygon
/// (lo > hi when the line misses it). For reports, chords and margins (double).
std::pair<double, double> convex_line_interval(const std::vector<Vec2>& ccw, const Vec2& p, const Vec2& u);

}  // namespace crawlsim
