// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

namespace crawlsim {

/// Gait modes: the paper's wave and random readings of the free crab gait (Sec. 3.1, Fig. 13),
/// and the classical periodic wave(-crab) gait of McGhee & Frank as a baseline (no foothold search).
enum class GaitMode { Wave, Random, Periodic };
std::string gait_mode_name(GaitMode m);
/// Parses "wave", "random" or "periodic".
std::optional<GaitMode> parse_gait_mode(const std::string& name);

/// Exact tie-break among footholds of equal (maximum) KM (docs/model.md, "Selection").
enum class TieBreak { NearestNominal, Lexicographic };
std::string tie_break_name(TieBreak t);

/// @brief The number kernel of the gait generator's geometry (docs/performance.md): `filtered`
/// decides with certified intervals and recomputes a decision exactly when they cannot decide;
/// `exact` computes every decision with exact rationals. Both give the same decisions.
enum class KernelKind { Filtered, Exact };
std::string kernel_name(KernelKind k);
/// Parses "filtered" or "exact".
std::optional<KernelKind> parse_kernel(const std::string& name);

/// Which transfer distance area O adds to KM_min (docs/model.md, area O).
enum class AreaOTransfer { Largest, Minimal };
/// Area O as a hard condition (`Strict`: no foothold meets KM_min + TD → T10) or a soft one
/// (`Soft`: then S1 searches again with area O asking only for reach during the transfer, so
/// that a leg whose whole reach cannot beat KM_min + TD still steps; docs/model.md, area O).
enum class AreaOMode { Soft, Strict };

/// @brief Gait-generator settings (docs/configs.md, gait file); every default lives here.
struct GaitParams {
  GaitMode mode = GaitMode::Wave;
  double control_period = 0.005;  ///< period of the S0/S1 state machine [s]
  TieBreak tie_break = TieBreak::NearestNominal;
  /// Kinematic margins closer than this are ties [m] (docs/model.md, "Ties"): in S0's leg
  /// preference, the NLT preference and the selection (a foothold within this of the maximum KM
  /// and nearest the nominal foothold is taken), so that no decision hangs on an exact equality.
  double km_tolerance = 0.005;
  /// The nominal foothold that ties are broken towards: the area's centroid, or the front end of
  /// the area's chord through the centroid along the motion (where a periodic wave gait lands).
  bool nominal_stroke_front = true;
  /// Side clearance [m] (docs/model.md, "Side clearance"): on straight paths LT's foothold keeps
  /// this distance from the CoM path's line on the side of LT's crawl label (left or right of the
  /// motion) where the combined area allows it, and the lines along the motion through which the
  /// nominal foothold and NLT's foothold estimate are taken keep it too; 0 switches it off.
  double side_clearance = 0.05;
  int disk_vertices = 16;          ///< vertices of inscribed disks (D, landed-by pieces)
  int lift_samples = 7;            ///< sampled NLT lift instants s_L for A ∩ B ∩ C
  int wave_lookahead = 3;          ///< k of area C: LT stays in reach k·TD_min after s_L (wave)
  int o_rings = 4;                 ///< O ∩ D as rings |P − f| ≤ r_i, each with its own TD bound
  bool next_lift_check = true;
  /// Where in its window [s_L + TD_min, latest] the leg after NLT must be liftable: 1 = at the
  /// latest instant (lets the gait fall behind), 0.5 = midway (docs/model.md). Unset: the mode's
  /// default, next_lift_fraction_or_default().
  std::optional<double> next_lift_fraction;
  /// 0.2 in wave mode (tight turns: docs/model.md, "C, second part"), 0.5 otherwise.
  double next_lift_fraction_or_default() const { return next_lift_fraction.value_or(mode == GaitMode::Wave ? 0.2 : 0.5); }
  /// Pieces of the foothold area smaller than this are dropped [m²] (sound: an inner
  /// approximation may drop anything); slivers made decisions flip on 1e-12 m differences.
  double min_piece_area = 1e-6;
  bool strict_wave_nlt = false;    ///< wave mode: NLT only the next wave leg (T10 otherwise); paper: fall back
  AreaOTransfer area_o_transfer = AreaOTransfer::Largest;
  AreaOMode area_o = AreaOMode::Soft;
  double arc_sample_step = 0.02;   ///< curved paths: pose sampling step for "in reach over [s1, s2]" [m]
  /// Periodic mode: duty factor β in [3/4, 1); unset: the largest β whose stroke fits the
  /// reachable area's chord along the motion (docs/model.md, "Periodic wave gait").
  std::optional<double> duty_factor;
};

}  // namespace crawlsim
