// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/core/per_leg.hpp"

#include <array>
#include <vector>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/gait/path_frame.hpp"

namespace crawlsim {

/// @brief Everything one S1 attempt for leg LT knows (paper Sec. 3.1; docs/model.md):
/// feet as exact points, the stance legs' kinematic margins, TD_min and the exact factor
/// turning a transfer distance into a foot travel: |P − f| ≤ (v_f / v)·TD − 2h.
template <class FT>
struct BasicStepContext {
  using Point = BasicPoint<FT>;
  using Region = BasicConvexRegion<FT>;
  const BasicPathFrame<FT>* frame = nullptr;
  LegId lt = LegId::LF;
  PerLeg<Point> feet;
  PerLeg<FT> km;        ///< lower bounds (exact on straight paths)
  PerLeg<FT> km_upper;  ///< upper bounds (equal on straight paths)
  FT km_min, km_min_upper;             ///< over S, the legs other than LT
  FT foot_per_td;                      ///< v_f / v
  FT two_clearance;                    ///< 2h [m]
  FT td_min;                           ///< TD_min = v·2h/v_f [m]
  double safety_margin = 0.0;

  static BasicStepContext make(const BasicPathFrame<FT>& frame, LegId lt, const PerLeg<Vec2>& feet_W);
  /// Largest foot travel |P − f_LT| for a transfer distance `td` [m] (may be negative).
  FT foot_travel(const FT& td) const { return foot_per_td * td - two_clearance; }
};

/// Area D: TD(P) ≤ min(exit distance of the CoM from SP(S), KM_min) — an inscribed disk
/// around f_LT. `td_d` receives that bound (the largest transfer distance D allows).
template <class FT>
BasicConvexRegion<FT> area_D(const BasicStepContext<FT>& c, const PerLeg<Vec2>& feet_W, int disk_vertices,
                             FT& td_d, FT& exit_sp);
/// Where area O's span ends: KM_min + td, or only td when `relaxed` (the soft area O's second
/// search, docs/model.md "O is soft").
template <class FT>
FT area_O_end(const BasicStepContext<FT>& c, const FT& td, bool relaxed = false) {
  return relaxed ? td : c.km_min_upper + td;
}
/// Area O: P in LT's reach from touchdown (σ ≥ TD_min) until area_O_end (td = TD_D by default).
template <class FT>
BasicConvexRegion<FT> area_O(const BasicStepContext<FT>& c, const FT& td, bool relaxed = false);
/// @brief A sampled lift instant s_L of NLT and LT's largest foot travel by then,
/// (v_f / v)·(s_L − TD_min) — exactly zero at the first sample, s_L = TD_min.
template <class FT>
struct LiftInstant {
  FT s;
  FT travel;
};

/// The lift instants s_L sampled for NLT; empty when NLT cannot make a minimal step in time.
template <class FT>
std::vector<LiftInstant<FT>> lift_instants(const BasicStepContext<FT>& c, LegId nlt, int samples);
/// One piece of A ∩ B ∩ C at lift instant s_L, intersected with `od` (= O ∩ D) when given:
/// {TD(P) ≤ s_L} ∩ {c(s_L), c(s_L + TD_min) ∈ T(P)} ∩ {P in reach over [s_L, s_L + k·TD_min]}.
/// With `trace`, also records the piece's components (A, B, C, landed-by) clipped to `window`.
/// `o_span` (straight paths): also in reach over that σ span (area O's), merged into C's span, so
/// that translates of one area are never clipped by each other's coinciding edges.
template <class FT>
BasicConvexRegion<FT> abc_piece(const BasicStepContext<FT>& c, LegId nlt, const LiftInstant<FT>& lift, int lookahead,
                                const BasicConvexRegion<FT>* od, int disk_vertices, double arc_step,
                                BasicPieceTrace<FT>* trace = nullptr, const BasicConvexRegion<FT>* window = nullptr,
                                const std::pair<FT, FT>* o_span = nullptr);

/// Area C, second part (docs/model.md): the leg after NLT, `nlt2`, can be lifted at
/// s_L2 = s_L + TD_min + fraction·(latest − s_L − TD_min), latest = min(KM_nlt2, KM_other) − TD_min:
/// c(s_L2) ∈ triangle(P, f_other, NLT's estimated foothold), NLT's foothold estimated at the
/// front of its reach at s_L: where the ray from `nlt_line_B` (a point of NLT's area in B: its
/// centre, or the centre moved by the side clearance) along the motion leaves the area.
/// Clips `piece`; empty when impossible.
template <class FT>
BasicConvexRegion<FT> clip_next_lift(const BasicStepContext<FT>& c, LegId nlt, LegId nlt2, const FT& s_lift,
                                     const BasicConvexRegion<FT>& piece, double fraction, const Vec2& nlt_line_B);

using StepContext = BasicStepContext<exact::FT>;

/// clip_next_lift's half-planes (two per critical point of the CoM at s_L2), independent of the
/// piece they clip: computed once per lift instant and applied to each ring's piece. Nothing
/// when the next lift is impossible.
template <class FT>
std::optional<std::vector<BasicLine<FT>>> next_lift_wedges(const BasicStepContext<FT>& c, LegId nlt, LegId nlt2,
                                                           const FT& s_lift, double fraction, const Vec2& nlt_line_B);
/// `piece` clipped by each line in turn (positive sides); empty when `lines` is nothing.
template <class FT>
BasicConvexRegion<FT> clip_by(const BasicConvexRegion<FT>& piece, const std::optional<std::vector<BasicLine<FT>>>& lines);

/// @brief One ring of O ∩ D (docs/model.md, area O): footholds with |P − f_LT| ≤ r whose leg stays
/// in reach from touchdown until the CoM has travelled o_end [m].
template <class FT>
struct AreaORing {
  FT r;
  FT o_end;
  BasicConvexRegion<FT> od;
};

/// The two stance legs other than LT and NLT.
std::array<LegId, 2> remaining_pair(LegId lt, LegId nlt);

}  // namespace crawlsim
