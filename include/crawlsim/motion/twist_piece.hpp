// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief One piece of a commanded reference: a constant twist along an exact arc or line,
/// traversed with a trapezoid time law (docs/configs.md, "Commanded motion").

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/motion/motion_reference.hpp"

namespace crawlsim {

/// @brief The time law of a piece: the progress σ(τ) [s of full twist] after τ [s] in the
/// piece, with σ̇ = λ ∈ [0, 1] the fraction of the full twist. λ rises from 0 to its peak at
/// slope 1 / ramp, holds, and falls back to 0 at σ = length (a trapezoid, or a triangle when
/// the piece is too short to reach the full twist). ramp = 0: λ ≡ 1 and σ = τ (no ramps).
struct TrapezoidLaw {
  double length = 0.0;  ///< σ at the end [s]
  double ramp = 0.0;    ///< time from rest to the full twist [s]

  double duration() const;  ///< τ at the end [s] (length + ramp for a full trapezoid)
  struct Point {
    double sigma = 0.0, rate = 0.0, rate_dot = 0.0;  ///< σ [s], λ = σ̇ [1], λ̇ [1/s]
  };
  Point at(double tau) const;  ///< τ clamped to [0, duration()]
};

/// @brief A constant twist (the full twist) applied from a start pose for progress σ: in B
/// (`body_frame`: v rotates with the body, the CoM moves on an exact circular arc) or in W
/// (the CoM moves on a straight line while the yaw changes linearly).
struct TwistPiece {
  double t0 = 0.0;         ///< start time [s]
  Vec2 start_com_W{0.0, 0.0};
  double start_yaw = 0.0;  ///< [rad]
  Vec2 v{0.0, 0.0};        ///< full-twist velocity [m/s], in B or W
  double omega = 0.0;      ///< full-twist yaw rate [rad/s]
  bool body_frame = true;
  TrapezoidLaw law;

  double end_time() const { return t0 + law.duration(); }
  /// The reference at time t in [t0, end_time()].
  ReferenceSample at(double t) const;
  /// The pose at progress σ (com_W and yaw of the sample; the twist fields are 0).
  ReferenceSample pose_at(double sigma) const;
};

}  // namespace crawlsim
