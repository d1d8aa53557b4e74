// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/sim/gait_policy.hpp"

namespace crawlsim {

/// @brief The free crab gait (paper Sec. 3.1) as a gait policy: every control period with all
/// feet down, S0 ranks the legs and S1 searches LT's foothold (GaitGenerator::tick); S2, the
/// transfer, is the simulator's. The generator keeps the priority leg between ticks and
/// predicts from the source's path ahead at each one.
class FreeGaitPolicy final : public GaitPolicy {
 public:
  FreeGaitPolicy(const RobotModel& robot, const MotionSource& motion, const GaitParams& params, KernelKind kernel,
                 const Terrain* terrain);
  std::optional<Failure> start(SimState&) override { return std::nullopt; }
  /// S0/S1 when a control tick is due and no leg is in the air.
  GaitAction act(const SimState& state) override;
  /// The next control tick, (tick + 1)·T_c, or `horizon` when sooner.
  Wakeup next_wakeup(const SimState& state, double horizon) const override;
  KernelStats stats() const override { return generator_.stats(); }
  std::unique_ptr<GaitPolicy> clone_for(const MotionSource& motion) const override;

 private:
  FreeGaitPolicy(const FreeGaitPolicy& other, const MotionSource& motion);
  const MotionSource& motion_;
  GaitGenerator generator_;
  double control_period_;
};

}  // namespace crawlsim
