// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

/// @brief SP(·): the convex hull of the stance feet, eroded by the safety margin [m]
/// (paper Sec. 2, Fig. 2a; docs/model.md). Exact: the hull and its erosion are built from the
/// feet as rationals, the erosion rounded so that it removes at least the margin.
template <class FT>
BasicConvexRegion<FT> support_pattern(const std::vector<Vec2>& feet_W, double safety_margin);

/// Exact test "p ∈ SP(feet)" (closed). Without a safety margin it uses exact orientation
/// predicates on the doubles directly (p is in the hull iff it is in a triangle of three feet),
/// which is much cheaper than building the hull; with a margin it builds the eroded hull with
/// the filtered kernel and decides exactly when the intervals cannot.
bool supports(const std::vector<Vec2>& feet_W, const Vec2& p_W, double safety_margin);

/// Signed distance (double) from p to the boundary of the convex hull of the feet, positive
/// inside (for reports: stability margin, without erosion).
double support_margin(const std::vector<Vec2>& feet_W, const Vec2& p_W);

/// McGhee–Frank longitudinal stability margin: the distance from p to the boundary of the hull
/// of the feet along ±u, the smaller one; negative when p is outside (double, for reports/tests).
double longitudinal_stability_margin(const std::vector<Vec2>& feet_W, const Vec2& p_W, const Vec2& u);
/// The convex hull of the feet, counter-clockwise (its vertices are input points: exact).
std::vector<Vec2> support_hull(const std::vector<Vec2>& feet_W);
/// support_margin() and longitudinal_stability_margin() of a hull support_hull() returned, for a
/// caller that asks many times for one stance.
double hull_margin(const std::vector<Vec2>& hull, const Vec2& p_W);
double hull_longitudinal_margin(const std::vector<Vec2>& hull, const Vec2& p_W, const Vec2& u);

/// @brief The wedge {P : c ∈ triangle(P, a, b)} as two half-planes through c
/// (docs/model.md: c ∈ T(P) ⇔ P ∈ c + cone(c − a, c − b)). Clip a bounded region by both
/// lines (positive sides) to intersect with the wedge. Nothing when the cone is degenerate
/// (c, a, b collinear): then the set has empty interior, and dropping it is sound.
template <class FT>
std::optional<std::pair<BasicLine<FT>, BasicLine<FT>>> lift_wedge(const BasicPoint<FT>& c, const BasicPoint<FT>& a,
                                                                  const BasicPoint<FT>& b);

/// Signed distance (double) from p to the boundary of a convex region; positive inside.
/// The region's lines, settled (geometry/exact.hpp) and normalised: (a, b, c) with |(a, b)| = 1,
/// so that both kernels evaluate the same double distances.
template <class FT>
std::vector<Eigen::Vector3d> settled_unit_lines(const BasicConvexRegion<FT>& region);
/// Signed distance (double) from p to the boundary of the region given by settled_unit_lines;
/// positive inside, −∞ for an empty region.
double signed_inner_distance(const std::vector<Eigen::Vector3d>& unit_lines, const Vec2& p);

}  // namespace crawlsim
