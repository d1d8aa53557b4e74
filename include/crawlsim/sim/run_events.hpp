// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_generator.hpp"

namespace crawlsim {

/// @brief A foot leaves the ground (S2 begins): from where, to which foothold, landing when.
struct LiftEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  Vec2 from_W{0.0, 0.0}, to_W{0.0, 0.0};
  double touchdown_t = 0.0;
};

/// @brief A foot lands (S2 ends) and is a support leg again.
struct TouchdownEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  Vec2 at_W{0.0, 0.0};
};

/// @brief One S1 attempt (decision event), as the gait generator returned it (the decision is
/// the simulator's: valid during the observer's callback only).
struct DecisionEvent {
  const FootholdDecision* decision = nullptr;
};

/// @brief The run's end: success at the duration, or the failure with its reason and leg.
struct EndEvent {
  double t = 0.0;
  bool success = true;
  std::string reason;
  std::optional<LegId> leg;
};

/// @brief An event that another layer formats itself (the statics layer's `joint_limit`).
struct OtherEvent {
  nlohmann::json json;
};

/// @brief What happened during a run, one value per line of events.jsonl (docs/outputs.md).
using RunEvent = std::variant<LiftEvent, TouchdownEvent, DecisionEvent, EndEvent, OtherEvent>;

/// The events.jsonl line of an event (one JSON document, no newline).
std::string event_line(const RunEvent& event);

}  // namespace crawlsim
