// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/robot/joint_chain.hpp"

namespace crawlsim {

/// @brief Settings of the reachable-area derivation from a leg's kinematics (docs/model.md,
/// "Reachable areas from kinematics"). Heights are the base's height above the ground [m].
struct ChainAreaParams {
  double ray_step = 1.0 / 250.0;   ///< march along each ray from the centre [the leg's reach bound]
  int rays = 180;                  ///< rays of the star-shaped boundary
  double check_step = 1.0 / 125.0; ///< spacing of the dense check, inside and along the edges [the reach bound]
  /// The polygon is simplified to at most this many vertices (the gait's cost grows with them).
  int max_vertices = 16;
  std::optional<Eigen::Vector2d> height_range;  ///< every height in [lo, hi] (else base_height)
  int range_heights = 5;           ///< heights sampled evenly over height_range
};

/// @brief A reachable area derived from kinematics and the evidence for it.
struct ChainArea {
  std::vector<Vec2> vertices_B;  ///< convex, counter-clockwise, in B [m]; empty when none
  Vec2 centre_B{0.0, 0.0};       ///< the star's centre: the deepest reachable point found
  long checked_points = 0;       ///< points of the dense check, all reachable
  int cuts = 0;                  ///< rounds of cuts the dense check asked for
  bool from_fig2b = false;       ///< the chain is the Fig. 2b layout: its analytic polygon
  std::string failure;           ///< why there is no polygon (empty when there is one)
};

/// True when the foot at `foot_B` (ground, x–y in B) is reachable inside the limits at every
/// height of `heights` (base heights above the ground [m]).
bool chain_reaches(const JointChainLeg& leg, const Vec2& foot_B, const std::vector<double>& heights);

/// The heights a derivation checks: the base height, or `range_heights` over the range.
std::vector<double> area_heights(const JointChainParams& chain, const ChainAreaParams& params);

/// A convex polygon inside the set of ground points the leg reaches inside its joint limits (at
/// every height of the range): the Fig. 2b polygon for that layout (ThreeDofLeg, at one height),
/// else (1) a coarse grid finds the deepest reachable point c (the mean of tied points when it is
/// in reach); (2) each of `rays` rays from c is marched until the foot is out of reach (the star:
/// in each sector the chord at the smaller of its two rays' reach); (3) the star's convex hull is
/// cut by star chords until it lies in the star (each chord once); (4) simplified to max_vertices
/// by dropping vertices; (5) every point of a grid anchored at c and of the edges (check_step)
/// must be reachable, else the polygon is cut at each point out of reach (by the line normal to
/// the ray from c, one check step nearer c), simplified again and checked again (at most
/// kChainAreaCutRounds times). Steps scale with the leg's reach bound. `failure` says why there is
/// no polygon.
ChainArea derive_chain_area(const JointChainParams& chain, const ChainAreaParams& params);

/// @brief The dense check of step (5) on any polygon: the number of points checked and the points
/// out of reach (the first, and up to kChainAreaCheckFailures of them).
struct AreaCheck {
  long checked = 0;
  std::optional<Vec2> unreachable_B;
  std::vector<Vec2> all_unreachable_B;
};
inline constexpr std::size_t kChainAreaCheckFailures = 256;
inline constexpr int kChainAreaCutRounds = 16;
/// The grid's points are anchor_B + (i, j)·step_m (mirror images of a leg get mirror-image grids
/// when anchored at mirror-image points).
AreaCheck check_chain_area(const JointChainLeg& leg, const std::vector<Vec2>& vertices_B, const std::vector<double>& heights,
                           double step_m, const Vec2& anchor_B);

}  // namespace crawlsim
