// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief Why a run ended before its duration (paper Sec. 5: a run fails where the robot would
/// fall or a leg would have to leave its reach). Each kind has one message (failure_message),
/// the text runs.csv, summary.json and events.jsonl carry.
enum class FailureKind {
  StanceOutOfReach,     ///< a stance foot left its reachable area (KM ran out)
  ComOutsideSupport,    ///< the CoM left the support pattern, eroded by the safety margin
  LandedOutOfReach,     ///< a transfer ended outside the leg's reachable area
  LandedForbidden,      ///< a free-gait transfer ended on forbidden ground
  PeriodicForbidden,    ///< the periodic schedule put a foot on forbidden ground
  PeriodicTwoInAir,     ///< the periodic schedule lifts a leg while another is in the air
  PeriodicInfeasible,   ///< no periodic gait exists for the speed (detail says why)
};

/// The message of a kind ("stance foot left its reachable area", ...); PeriodicInfeasible has
/// none of its own (its detail is the message).
std::string_view failure_message(FailureKind kind);

/// @brief A failure as the simulator found it: kind, the leg concerned (none for the CoM),
/// and whether the gait's last S1 attempts were blocked only by forbidden ground.
struct Failure {
  FailureKind kind = FailureKind::StanceOutOfReach;
  std::optional<LegId> leg;
  std::string detail;           ///< PeriodicInfeasible: why (PeriodicGait::why_infeasible)
  bool terrain_blocked = false;  ///< appends " (S1 found no foothold on allowed ground)"
  /// The failure_reason text of runs.csv and summary.json.
  std::string reason() const;
};

}  // namespace crawlsim
