// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "crawlsim/gait/foothold_areas.hpp"

namespace crawlsim {

/// @brief The chosen foothold of one S1 attempt.
struct SelectedFoothold {
  exact::Point point;   ///< exact maximiser
  Vec2 point_W;         ///< its double, proven (exactly) to lie in the combined area
  exact::FT km;         ///< LT's kinematic margin there, counted from now (Fig. 8)
  std::size_t piece = 0;
};

/// @brief Foothold selection of paper Fig. 8: the maximum kinematic margin of LT over the
/// combined area (a union of convex pieces), with an exact, deterministic tie-break:
/// nearest to `nominal_W` (the area's nominal foothold) or lexicographically smallest.
///
/// On straight paths KM is the minimum of linear functions (one per exit edge), so its maximum
/// over a convex piece lies at a vertex of the piece cut by the lines where two of them are
/// equal; these candidates are compared exactly. On arcs the piece vertices are ranked in double.
std::optional<SelectedFoothold> select_foothold(const StepContext& c, const std::vector<ConvexRegion>& pieces,
                                                const Vec2& nominal_W, TieBreak rule, double tolerance = 0.0);

}  // namespace crawlsim
