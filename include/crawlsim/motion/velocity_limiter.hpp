// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The velocity limiter (docs/model.md, "Body-motion planner"): a commanded motion
/// clamped to a gait's envelope before its reference is built.

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/motion/command_spec.hpp"
#include "crawlsim/motion/velocity_envelope.hpp"

namespace crawlsim {

/// @brief A planar twist in B: the CoM velocity and the yaw rate.
struct BodyTwist {
  Vec2 v_B{0.0, 0.0};  ///< [m/s]
  double omega = 0.0;  ///< [rad/s]
};

/// The twist scaled so that its speed is at most the envelope at its crab angle atan2(vy, vx)
/// and curvature ω/|v| (the yaw rate scaled by the same factor, so the radius stays); a twist
/// that is not faster, or has no speed, is returned as it is.
BodyTwist clamp_twist(const BodyTwist& twist, const EnvelopeTable& envelope);

/// @brief A commanded motion clamped to an envelope, and how many of its entries were slowed.
struct ClampedCommand {
  CommandSpec spec;
  int clamps = 0;  ///< segments, stream rows and path legs whose speed the envelope lowered
};

/// Clamps each segment (speed and yaw rate scaled together; its time at full twist stretched
/// so its path stays), each stream row (vx, vy, omega scaled together) and each path leg (its
/// cruise speed, at most the envelope's lowest value over the crab angles it sweeps, curvature
/// 0) so that the speed is at most the envelope. The path's legs start at `start_com_W`,
/// `start_yaw` (as make_reference's). ConfigError naming the command file and the segment or
/// waypoint when the envelope allows no speed there, or when a slowed segment or leg would take
/// longer than `max_time` [s] at full twist (io/limits.hpp's duration bound).
ClampedCommand clamp_command(const CommandSpec& spec, const EnvelopeTable& envelope, const Vec2& start_com_W,
                             double start_yaw, double max_time);

}  // namespace crawlsim
