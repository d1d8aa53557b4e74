// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// @brief The omni-directional moving mass of the paper's Fig. 1 at one instant: where the
/// CoM is and how it moves, in W (z up, ground at z = 0). The gait's inputs are its CoM
/// location and velocity (Sec. 1); the statics layer needs its acceleration.
struct BodyState {
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();    ///< [m], z = CoM height
  double yaw = 0.0;                                    ///< [rad]
  Eigen::Vector3d v_com_W = Eigen::Vector3d::Zero();  ///< [m/s]
  double yaw_rate = 0.0;                               ///< [rad/s], about +z
  Eigen::Vector3d a_com_W = Eigen::Vector3d::Zero();  ///< [m/s²]

  /// Velocity [m/s] in W of the body point at `p_W` (rigid body, rotation about z).
  Eigen::Vector3d body_point_velocity_W(const Eigen::Vector3d& p_W) const;
};

/// @brief The body state of a motion at time t [s]: constant speed along the path, so the
/// acceleration is zero on straight paths and v²/r towards the centre on circles; the yaw
/// rate is v·dψ/ds (v/r on normal turns, 0 on crab turns).
BodyState body_state(const MotionProfile& motion, double t, double com_height_m);

}  // namespace crawlsim
