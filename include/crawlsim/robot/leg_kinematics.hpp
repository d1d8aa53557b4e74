// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace crawlsim {

/// Joint angles [rad], speeds [rad/s] or torques [N·m] of one leg, one entry per joint in the
/// order of LegKinematics::joint_names.
using JointVector = Eigen::VectorXd;
/// The foot Jacobian ∂p/∂q [m/rad]: rows x, y, z of the foot in the leg frame, one column per joint.
using FootJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// @brief The joint model of one leg in its leg frame L: origin at the pivot, `pivot_height`
/// [m] above the ground, x along `mount_yaw` [rad] in B, z up. It names its joints (the names
/// the actuator tables, summary.json and gait.svg show), gives their limits, the foot position
/// and Jacobian for joint angles and the joint angles for a foot position.
class LegKinematics {
 public:
  virtual ~LegKinematics() = default;

  /// The joints from the body outwards; their count is the size of every JointVector.
  virtual const std::vector<std::string>& joint_names() const = 0;
  int joint_count() const { return static_cast<int>(joint_names().size()); }
  /// [lower, upper] limit of joint `joint` [rad].
  virtual Eigen::Vector2d limits(int joint) const = 0;

  virtual double pivot_height() const = 0;
  virtual double mount_yaw() const = 0;

  /// Foot position relative to the pivot, leg frame [m].
  virtual Eigen::Vector3d forward(const JointVector& q) const = 0;
  /// J(q) = ∂forward/∂q, one column per joint.
  virtual FootJacobian jacobian(const JointVector& q) const = 0;
  /// Joint angles reaching `foot_L` (leg frame, relative to the pivot) within the limits.
  virtual std::optional<JointVector> inverse(const Eigen::Vector3d& foot_L) const = 0;
  /// Joint angles reaching `foot_L` whatever the limits; nothing if it is out of the links' reach.
  virtual std::optional<JointVector> inverse_ignoring_limits(const Eigen::Vector3d& foot_L) const = 0;

  /// Per joint: true when q_i lies outside its limits.
  std::vector<bool> outside_limits(const JointVector& q) const;
  /// Per joint: how far q_i lies beyond its limits [rad], 0 inside.
  JointVector limit_excess(const JointVector& q) const;
};

/// A foot position counts as reachable when some joint angles meet it with every joint within
/// this of its limits [rad]: polygon edges laid on a joint limit (the Fig. 2b area's hip-yaw rays)
/// are then in reach whatever the rounding of atan2 (about 1e-9 m at the feet).
inline constexpr double kJointLimitSlack = 1e-9;

/// True when `leg` reaches `foot_L` within its limits up to kJointLimitSlack.
bool reaches(const LegKinematics& leg, const Eigen::Vector3d& foot_L);

}  // namespace crawlsim
