// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief Fig. 4, component 3 ("feet trajectory generators"): the rectangular step profile of
/// the paper's Fig. 3 in 3-D. From the foothold `from_W` the foot rises vertically to the
/// clearance h, moves horizontally to above `to_W` and lands vertically, all at one foot speed
/// v_f (V1 = V2 = V3), so the step lasts (|to − from| + 2h)/v_f. Positions in W [m] (ground
/// z = 0), velocities [m/s]; at a corner the velocity is that of the phase that begins.
class StepProfile {
 public:
  StepProfile(const Vec2& from_W, const Vec2& to_W, double t_lift, double clearance, double foot_speed);

  Eigen::Vector3d position_W(double t) const;
  Eigen::Vector3d velocity_W(double t) const;
  double t_touchdown() const { return t_lift_ + (2.0 * clearance_ + (to_W_ - from_W_).norm()) / speed_; }

 private:
  Vec2 from_W_, to_W_;
  double t_lift_, clearance_, speed_;
};

}  // namespace crawlsim
