// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "crawlsim/robot/leg_kinematics.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/statics/body_wrench.hpp"

namespace crawlsim {

/// @brief One leg's joint state at one instant, one entry per joint of its LegKinematics.
/// SI units: [rad], [rad/s], [N·m].
struct JointState {
  bool reachable = false;        ///< inverse kinematics has a solution (limits aside)
  JointVector q;
  bool speed_valid = false;      ///< J(q) of full rank: q̇ is defined
  JointVector qd;
  JointVector tau;
  std::vector<bool> outside_limits;
  JointVector excess;  ///< how far q_i is beyond its limits [rad], 0 inside
};

/// @brief Fig. 4, component 5 ("Jacobian relations") for one leg on a level body: the foot's
/// position, velocity and force in W become joint angles q (inverse kinematics of its
/// LegKinematics), joint speeds q̇ = J(q)⁻¹ ṗ_L (for a non-square J the
/// minimum-norm least-squares solution J⁺ ṗ_L) and actuator torques τ = J(q)ᵀ (−f_L). Leg frame L: origin at the pivot
/// (`pivot_height` above the ground), x along `mount_yaw` in B, z up. f is the ground reaction
/// force on the foot, so −f is the force the foot applies to the ground; τ_i > 0 drives q_i up,
/// and τ_i·q̇_i > 0 is power delivered by the actuator.
class LegJoints {
 public:
  LegJoints(std::shared_ptr<const LegKinematics> kinematics, const Vec2& pivot_B);

  /// Foot position and velocity relative to the pivot, leg frame [m], [m/s].
  Eigen::Vector3d to_leg_frame(const Eigen::Vector3d& foot_W, const Vec2& body_origin_W, double yaw) const;
  Eigen::Vector3d rotate_to_leg(const Eigen::Vector3d& v_W, double yaw) const;

  JointState solve(const Eigen::Vector3d& foot_L, const Eigen::Vector3d& foot_velocity_L,
                   const Eigen::Vector3d& ground_force_L) const;

  const LegKinematics& leg() const { return *leg_; }

 private:
  std::shared_ptr<const LegKinematics> leg_;
  Vec2 pivot_B_;
};

}  // namespace crawlsim
