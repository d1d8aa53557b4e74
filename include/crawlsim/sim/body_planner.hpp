// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <string>

#include "crawlsim/sim/gait_policy.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

/// @brief What a body-motion planner did (events.jsonl's `action`, docs/outputs.md).
enum class PlannerAction { Stop, Resume, Slow, SpeedUp, Shift };
/// The actions' names in events.jsonl, in the enum's order.
inline constexpr std::array<std::string_view, 5> kPlannerActionNames{"stop", "resume", "slow", "speed_up", "shift"};
/// @brief The name of an action in events.jsonl.
inline std::string_view planner_action_name(PlannerAction a) { return kPlannerActionNames[static_cast<std::size_t>(a)]; }

/// @brief An intervention of a body-motion planner, recorded as a `planner` event.
struct PlannerIntervention {
  PlannerAction action = PlannerAction::Stop;
  std::string reason;
};

/// @brief The body-motion planner seam (the free gaits of Estremera, Cobano & de Santos have
/// one; the paper's future work asks for a limiter): in the control gap, after the gait has
/// acted, it may change how the body moves on. Implemented by MotionGuard.
class BodyPlanner {
 public:
  virtual ~BodyPlanner() = default;
  /// A new run begins.
  virtual void reset() {}
  /// Acts at state.t, having seen what the gait did (`gait`, and the policy that did it, in the
  /// state it is in now); an intervention when it changed course.
  virtual std::optional<PlannerIntervention> plan(const SimState& state, const GaitAction& gait,
                                                  const GaitPolicy& policy) = 0;
};

}  // namespace crawlsim
