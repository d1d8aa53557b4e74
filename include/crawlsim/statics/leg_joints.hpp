// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/statics/body_wrench.hpp"

namespace crawlsim {

/// The three joints of the Fig. 2b leg, in the order q1, q2, q3.
inline constexpr std::array<const char*, 3> kJointNames{"hip_yaw", "hip_pitch", "knee"};

/// One leg's joint state at one instant. SI units: [rad], [rad/s], [N·m].
struct JointState {
  bool reachable = false;        ///< inverse kinematics has a solution (limits aside)
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  bool speed_valid = false;      ///< J(q) invertible
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  std::array<bool, 3> outside_limits{false, false, false};
  Eigen::Vector3d excess = Eigen::Vector3d::Zero();  ///< how far q_i is beyond its limits [rad], 0 inside
};

/// @brief Fig. 4, component 5 ("Jacobian relations") for one 3-DOF leg of Fig. 2b on a level
/// body: the foot's position, velocity and force in W become joint angles q (inverse
/// kinematics), joint speeds q̇ = J(q)⁻¹ ṗ_L and actuator torques τ = J(q)ᵀ (−f_L).
/// Leg frame L: origin at the pivot (`height` above the ground), x along `mount_yaw` in B,
/// z up. f is the ground reaction force on the foot, so −f is the force the foot applies to
/// the ground; τ_i > 0 drives q_i up, and τ_i·q̇_i > 0 is power delivered by the actuator.
class LegJoints {
 public:
  LegJoints(const ThreeDofLegParams& params, const Vec2& pivot_B);

  /// Foot position and velocity relative to the pivot, leg frame [m], [m/s].
  Eigen::Vector3d to_leg_frame(const Eigen::Vector3d& foot_W, const Vec2& body_origin_W, double yaw) const;
  Eigen::Vector3d rotate_to_leg(const Eigen::Vector3d& v_W, double yaw) const;

  JointState solve(const Eigen::Vector3d& foot_L, const Eigen::Vector3d& foot_velocity_L,
                   const Eigen::Vector3d& ground_force_L) const;

  const ThreeDofLeg& leg() const { return leg_; }

 private:
  ThreeDofLeg leg_;
  Vec2 pivot_B_;
};

}  // namespace crawlsim
