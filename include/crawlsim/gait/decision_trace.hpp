// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

/// @brief What one piece of A ∩ B ∩ C was made of (paper Fig. 7: the areas combined).
/// The wedges are unbounded; they are recorded clipped to the decision's display window.
template <class FT>
struct BasicPieceTrace {
  using Region = BasicConvexRegion<FT>;
  LegId nlt = LegId::LF;
  FT s_lift;
  Region landed;     ///< {TD(P) ≤ s_L}: LT has landed by the lift instant
  Region area_b;     ///< B: c(s_L) ∈ T(P) (NLT can be lifted at s_L)
  Region area_a;     ///< A: c(s_L + TD_min) ∈ T(P) (NLT can make a minimal step)
  Region area_c;     ///< C: LT in reach over [s_L, s_L + k·TD_min]
  Region next_lift;  ///< C, second part: the leg after NLT can still be lifted (wave)
  Region piece;      ///< the piece, ∩ O ∩ D
};

/// @brief Everything the gait generator computed in one S1 attempt, recorded on the very code
/// path of the decision (GaitGenerator::calculate with a trace), for `crawlsim explain`.
template <class FT>
struct BasicDecisionTrace {
  using Region = BasicConvexRegion<FT>;
  Region window;               ///< display window around LT's foot
  Region D;
  std::vector<Region> O_rings; ///< O for each ring bound, largest ring first
  std::vector<Region> OD;      ///< O ∩ D pieces
  std::vector<BasicPieceTrace<FT>> pieces;    ///< every piece tried, every NLT
  /// On terrain: the accepted NLT's pieces before the forbidden zones were cut away (a decision
  /// that failed: every NLT's).
  std::vector<Region> uncut;
  std::vector<Region> combined;  ///< the accepted NLT's non-empty pieces (on allowed ground)
  std::optional<BasicPoint<FT>> chosen;
  /// Forgets everything after area D (S1 searches again with area O relaxed).
  void clear_search() {
    O_rings.clear();
    OD.clear();
    pieces.clear();
    uncut.clear();
    combined.clear();
    chosen.reset();
  }
};

using PieceTrace = BasicPieceTrace<exact::FT>;
/// The exact kernel's trace (a struct, so that headers can forward-declare it).
struct DecisionTrace : BasicDecisionTrace<exact::FT> {};

}  // namespace crawlsim
