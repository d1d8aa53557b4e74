// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/gait/periodic_gait.hpp"
#include "crawlsim/sim/gait_policy.hpp"

namespace crawlsim {

/// @brief The periodic wave gait (McGhee & Frank 1968; PeriodicGait) as a gait policy: the
/// schedule, not the clock, wakes it; it lifts the scheduled leg towards the front of its
/// chord and refuses to lift while another leg is in the air.
class PeriodicGaitPolicy final : public GaitPolicy {
 public:
  PeriodicGaitPolicy(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params,
                     const Terrain* terrain);
  /// Infeasible speeds and steady-state feet on forbidden ground fail at t = 0.
  std::optional<Failure> start(SimState& state) override;
  /// The lift the schedule named for this instant (SimState::scheduled_lift), if any.
  GaitAction act(const SimState& state) override;
  /// The earliest next lift of a leg in contact before `horizon` (legs in leg order; the first wins ties).
  Wakeup next_wakeup(const SimState& state, double horizon) const override;
  double touchdown_slack() const override;
  FailureKind forbidden_landing() const override { return FailureKind::PeriodicForbidden; }
  nlohmann::json summary() const override;

 private:
  PeriodicGait plan_;
  const Terrain* terrain_;
};

}  // namespace crawlsim
