// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "crawlsim/gait/foothold_areas.hpp"

namespace crawlsim {

/// @brief The chosen foothold of one S1 attempt.
template <class FT>
struct BasicSelectedFoothold {
  BasicPoint<FT> point;  ///< the foothold: point_W as a number of FT
  Vec2 point_W;          ///< the settled maximiser (moved inward if needed), proven to lie in its piece
  FT km;                 ///< LT's kinematic margin there, counted from now (Fig. 8)
  std::size_t piece = 0;
};

/// @brief Foothold selection of paper Fig. 8: the maximum kinematic margin of LT over the
/// combined area (a union of convex pieces), with an exact, deterministic tie-break:
/// nearest to `nominal_W` (the area's nominal foothold) or lexicographically smallest. Among
/// points whose squared distances to the nominal foothold differ by less than 1e-9 m², the
/// first (in piece, then edge order) is taken, so that a point shared by several pieces never
/// needs an exact equality to be decided (docs/model.md, "Ties").
///
/// On straight paths KM is the minimum of linear functions (one per exit edge), so its maximum
/// over a convex piece lies at a vertex of the piece or where an edge crosses a line on which
/// two of them are equal; the crossing is taken clamped to its edge (a value, not a decision:
/// outside the edge it is the edge's end, already a candidate), and the maximum is exact. On arcs the piece vertices are ranked by their
/// (bracketed) margins. The exact maximiser is settled (geometry/exact.hpp); when the settled
/// point falls outside its piece it is moved towards the piece's vertex mean until it is inside.
template <class FT>
std::optional<BasicSelectedFoothold<FT>> select_foothold(const BasicStepContext<FT>& c,
                                                         const std::vector<BasicConvexRegion<FT>>& pieces,
                                                         const Vec2& nominal_W, TieBreak rule, double tolerance = 0.0);

}  // namespace crawlsim
