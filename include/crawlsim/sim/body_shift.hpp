// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

/// A discontinuous gait phase (the free gaits of Estremera, Cobano & de Santos): where the body
/// can move, every foot on the ground, so that `leg` may be lifted. The CoM positions in W (the
/// body's yaw kept) that keep each foot of `s` inside its reachable area eroded by
/// `reach_margin_m`, within the support triangle of the three other feet eroded by
/// `support_margin_m`: a convex polygon (exact); the target is its vertex mean, or nothing when
/// the polygon is empty.
std::optional<Vec2> body_shift_target(const RobotModel& robot, const SimState& s, double yaw, LegId leg,
                                      double reach_margin_m, double support_margin_m);

}  // namespace crawlsim
