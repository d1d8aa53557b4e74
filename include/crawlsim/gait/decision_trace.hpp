// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

/// @brief What one piece of A ∩ B ∩ C was made of (paper Fig. 7: the areas combined).
/// The wedges are unbounded; they are recorded clipped to the decision's display window.
struct PieceTrace {
  LegId nlt = LegId::LF;
  exact::FT s_lift;
  ConvexRegion landed;     ///< {TD(P) ≤ s_L}: LT has landed by the lift instant
  ConvexRegion area_b;     ///< B: c(s_L) ∈ T(P) (NLT can be lifted at s_L)
  ConvexRegion area_a;     ///< A: c(s_L + TD_min) ∈ T(P) (NLT can make a minimal step)
  ConvexRegion area_c;     ///< C: LT in reach over [s_L, s_L + k·TD_min]
  ConvexRegion next_lift;  ///< C, second part: the leg after NLT can still be lifted (wave)
  ConvexRegion piece;      ///< the piece, ∩ O ∩ D
};

/// @brief Everything the gait generator computed in one S1 attempt, recorded on the very code
/// path of the decision (GaitGenerator::calculate with a trace), for `crawlsim explain`.
struct DecisionTrace {
  ConvexRegion window;               ///< display window around LT's foot
  ConvexRegion D;
  std::vector<ConvexRegion> O_rings; ///< O for each ring bound, largest ring first
  std::vector<ConvexRegion> OD;      ///< O ∩ D pieces
  std::vector<PieceTrace> pieces;    ///< every piece tried, every NLT
  std::vector<ConvexRegion> combined;  ///< the accepted NLT's non-empty pieces
  std::optional<exact::Point> chosen;
};

}  // namespace crawlsim
