// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/gait/path_frame.hpp"

namespace crawlsim {

/// @brief Everything one S1 attempt for leg LT knows (paper Sec. 3.1; docs/model.md):
/// feet as exact points, the stance legs' kinematic margins, TD_min and the exact factor
/// turning a transfer distance into a foot travel: |P − f| ≤ (v_f / v)·TD − 2h.
struct StepContext {
  const PathFrame* frame = nullptr;
  LegId lt = LegId::LF;
  std::array<exact::Point, kLegCount> feet;
  std::array<exact::FT, kLegCount> km;        ///< lower bounds (exact on straight paths)
  std::array<exact::FT, kLegCount> km_upper;  ///< upper bounds (equal on straight paths)
  exact::FT km_min, km_min_upper;             ///< over S, the legs other than LT
  exact::FT foot_per_td;                      ///< v_f / v
  exact::FT two_clearance;                    ///< 2h [m]
  exact::FT td_min;                           ///< TD_min = v·2h/v_f [m]
  double safety_margin = 0.0;

  static StepContext make(const PathFrame& frame, LegId lt, const std::array<Vec2, kLegCount>& feet_W);
  /// Largest foot travel |P − f_LT| for a transfer distance `td` [m] (may be negative).
  exact::FT foot_travel(const exact::FT& td) const { return foot_per_td * td - two_clearance; }
};

/// Area D: TD(P) ≤ min(exit distance of the CoM from SP(S), KM_min) — an inscribed disk
/// around f_LT. `td_d` receives that bound (the largest transfer distance D allows).
ConvexRegion area_D(const StepContext& c, int disk_vertices, exact::FT& td_d, exact::FT& exit_sp);
/// Area O: P in LT's reach from touchdown (σ ≥ TD_min) until KM_min + td (td = TD_D by default).
ConvexRegion area_O(const StepContext& c, const exact::FT& td);
/// The lift instants s_L sampled for NLT; empty when NLT cannot make a minimal step in time.
std::vector<exact::FT> lift_instants(const StepContext& c, LegId nlt, int samples);
/// One piece of A ∩ B ∩ C at lift instant s_L, intersected with `od` (= O ∩ D) when given:
/// {TD(P) ≤ s_L} ∩ {c(s_L), c(s_L + TD_min) ∈ T(P)} ∩ {P in reach over [s_L, s_L + k·TD_min]}.
/// With `trace`, also records the piece's components (A, B, C, landed-by) clipped to `window`.
ConvexRegion abc_piece(const StepContext& c, LegId nlt, const exact::FT& s_lift, int lookahead,
                       const ConvexRegion* od, int disk_vertices, double arc_step,
                       struct PieceTrace* trace = nullptr, const ConvexRegion* window = nullptr);

/// Area C, second part (docs/model.md): the leg after NLT, `nlt2`, can be lifted at
/// s_L2 = s_L + TD_min + fraction·(latest − s_L − TD_min), latest = min(KM_nlt2, KM_other) − TD_min:
/// c(s_L2) ∈ triangle(P, f_other, NLT's estimated foothold), NLT's foothold estimated at the
/// front of its reach (along the motion) at s_L. Clips `piece`; empty when impossible.
ConvexRegion clip_next_lift(const StepContext& c, LegId nlt, LegId nlt2, const exact::FT& s_lift,
                            const ConvexRegion& piece, double fraction = 0.5);

/// The two stance legs other than LT and NLT.
std::array<LegId, 2> remaining_pair(LegId lt, LegId nlt);

}  // namespace crawlsim
