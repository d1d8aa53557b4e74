// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/robot/leg_kinematics.hpp"

namespace crawlsim {

/// @brief The 3-DOF leg of the paper's Fig. 2b: hip yaw q1 about z at the pivot, then a coxa
/// of length `coxa` [m], hip pitch q2 and knee q3 about horizontal axes, femur and tibia links.
/// The leg points along `mount_yaw` [rad] in B when q1 = 0. The pivot is `height` [m] above
/// the ground. Joint limits in [rad]. Knee convention: q3 = 0 is a straight leg; the tibia
/// angle below horizontal is q2 + q3 (q2 positive downward).
struct ThreeDofLegParams {
  double coxa = 0.05;
  double femur = 0.3;
  double tibia = 0.35;
  double height = 0.3;
  double mount_yaw = 0.0;
  Eigen::Vector2d hip_yaw_limits{-0.5, 0.5};
  Eigen::Vector2d hip_pitch_limits{-1.0, 1.0};
  Eigen::Vector2d knee_limits{0.0, 2.5};
  int arc_segments = 8;  ///< chords approximating the outer arc of the area
};

/// @brief The LegKinematics of the Fig. 2b leg (joints hip_yaw, hip_pitch, knee) and the
/// derivation of a convex polygon lying inside the leg's true reachable area at walking height
/// (the foothold search needs convex areas, docs/model.md).
class ThreeDofLeg final : public LegKinematics {
 public:
  explicit ThreeDofLeg(const ThreeDofLegParams& params) : p_(params) {}

  const std::vector<std::string>& joint_names() const override;
  Eigen::Vector2d limits(int joint) const override;
  double pivot_height() const override { return p_.height; }
  double mount_yaw() const override { return p_.mount_yaw; }

  /// Foot position relative to the pivot, leg frame (x along the mount direction), z up.
  Eigen::Vector3d forward(const JointVector& q) const override;
  /// Joint angles reaching `foot_L` (leg frame, relative to the pivot) within the limits.
  std::optional<JointVector> inverse(const Eigen::Vector3d& foot_L) const override;
  /// Joint angles reaching `foot_L` whatever the joint limits (the knee branch of `inverse`,
  /// q3 ≥ 0 first); nothing if the point is out of the links' reach or on the yaw axis.
  std::optional<JointVector> inverse_ignoring_limits(const Eigen::Vector3d& foot_L) const override;
  /// J(q) = ∂forward/∂q [m/rad], columns hip yaw, hip pitch, knee.
  FootJacobian jacobian(const JointVector& q) const override;
  /// Radial interval [rho_min, rho_max] (from the yaw axis) reachable at z = −height,
  /// shrunk inward slightly; nothing if no foot position is reachable at that height.
  std::optional<Eigen::Vector2d> radial_interval() const;
  /// The convex polygon (pivot frame rotated by mount_yaw into B, relative to the pivot) inside
  /// the reachable area: bounded by the hip-yaw rays, the tangent of the inner circle at
  /// mid-yaw and chords of the outer circle.
  std::vector<Vec2> inner_polygon_relative_B() const;

  const ThreeDofLegParams& params() const { return p_; }

 private:
  ThreeDofLegParams p_;
};

}  // namespace crawlsim
