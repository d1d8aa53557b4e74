// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// Standard gravity [m/s²].
inline constexpr double kGravity = 9.80665;

/// Force [N] and moment about the CoM [N·m] in W, stacked (force first).
using Wrench = Eigen::Matrix<double, 6, 1>;

/// @brief The omni-directional moving mass of the paper's Fig. 1 at one instant: where the
/// motion profile puts the CoM and how it moves, in W (z up, ground at z = 0).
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

/// @brief The input of Fig. 4's first component: the wrench the stance feet must supply,
/// F = m (a + g ẑ) [N], and zero moment about the CoM (constant yaw rate, leg mass neglected).
Wrench required_wrench(double mass_kg, const BodyState& body);

}  // namespace crawlsim
