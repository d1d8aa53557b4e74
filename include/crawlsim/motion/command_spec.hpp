// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief What a commanded motion file says (docs/configs.md, "Commanded motion"): segments,
/// a path of waypoints or a command stream. Defaults in one place, mapped 1:1 to the JSON.

#include <string>
#include <variant>
#include <vector>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief How fast a reference may change its twist (top-level `accel_mps2`,
/// `yaw_accel_deg_s2`): every segment and path leg ramps from rest to its twist and back.
struct RampLimits {
  double accel = 0.5;                  ///< accel_mps2: rate of change of the B-frame velocity [m/s²]
  double yaw_accel = 60.0 * kPi / 180;  ///< yaw_accel_deg_s2: rate of change of the yaw rate [rad/s²]
};

/// @brief One entry of `"segments"`: a constant body twist, traversed from rest to rest.
struct CommandSegment {
  double speed = 0.0;       ///< speed: CoM speed [m/s]
  double crab_angle = 0.0;  ///< crab_angle_deg: direction of motion in B [rad]
  double yaw_rate = 0.0;    ///< turn_rate_deg_s, or ±speed / radius_m (left +) [rad/s]
  double duration = 0.0;    ///< duration_s, or distance_m / speed: the time at full twist [s]
  double stop = 0.0;        ///< stop_s: rest after the segment [s]
};

/// @brief `"type": "segments"`.
struct SegmentsCommand {
  std::vector<CommandSegment> segments;
  RampLimits ramp;
};

/// @brief `"type": "path"`: a polyline in W from the start CoM through the waypoints.
struct PathCommand {
  std::vector<Vec2> waypoints_W;  ///< waypoints [m]
  std::vector<double> headings;   ///< headings_deg: the yaw at each waypoint [rad]; empty: keep the start yaw
  double speed = 0.0;             ///< speed: cruise speed of the CoM [m/s]
  /// The cruise speed of the leg to each waypoint [m/s] (the velocity limiter's; not in the
  /// file): empty, every leg cruises at `speed`.
  std::vector<double> leg_speeds;
  double turn_rate = 30.0 * kPi / 180;  ///< turn_rate_deg_s: cruise yaw rate where a leg's heading changes [rad/s]
  RampLimits ramp;
};

/// @brief One row of a CSV command stream: the twist in B that holds from `t` on.
struct StreamCommandRow {
  double t = 0.0;              ///< t [s]
  Vec2 v_B{0.0, 0.0};          ///< vx, vy [m/s]
  double omega = 0.0;          ///< omega [rad/s]
};

/// @brief A CSV command stream (a recorded joystick): taken as given, no ramps.
struct StreamCommand {
  std::vector<StreamCommandRow> rows;
};

/// @brief A commanded motion: one of the three kinds and the file it came from.
struct CommandSpec {
  std::variant<SegmentsCommand, PathCommand, StreamCommand> kind;
  std::string file;  ///< where it was read (messages)
  /// What the file said, for summary.json's config.motion.command: a JSON document's text
  /// (compact) or a command stream's CSV text as read; empty for a spec made in code.
  std::string source;
};

/// "segments", "path" or "stream".
std::string command_type_name(const CommandSpec& spec);

}  // namespace crawlsim
