// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/robot/leg_kinematics.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"

namespace crawlsim {

/// @brief The mass properties of the link a joint moves (fixed children folded in), in the
/// joint's frame: mass [kg], centre of mass [m] and inertia about it [kg·m²].
struct LinkInertial {
  double mass_kg = 0.0;
  Eigen::Vector3d com{0.0, 0.0, 0.0};
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// @brief One revolute joint of a leg, as a URDF gives it: the joint frame's pose in its parent
/// frame at zero angle (`origin_xyz` [m], `origin_rpy` [rad], URDF's fixed-axis roll–pitch–yaw),
/// the unit rotation axis in the joint frame, the limits [rad] and the link it moves.
struct ChainJoint {
  std::string name;
  Eigen::Vector3d origin_xyz{0.0, 0.0, 0.0};
  Eigen::Vector3d origin_rpy{0.0, 0.0, 0.0};
  Eigen::Vector3d axis{0.0, 0.0, 1.0};
  Eigen::Vector2d limits{-1.0, 1.0};
  std::optional<LinkInertial> link;
};

/// @brief A leg as a serial chain of three revolute joints (`kinematics` of type "chain" in the
/// robot config): joint 1's origin is given in the body frame B (B is the URDF base link's
/// frame, body level), each later joint's in the previous joint's frame, the foot point in
/// joint 3's frame. The base is `base_height` [m] above flat ground.
struct JointChainParams {
  std::array<ChainJoint, 3> joints;
  Eigen::Vector3d foot{0.0, 0.0, 0.0};
  double base_height = 0.3;
};

/// Inverse kinematics of a chain (`JointChainLeg`): Newton steps, damped, from the seeds
/// lo + (hi − lo)·{1/6, 1/2, 5/6} per joint (27 seeds); a solution meets the foot within
/// kChainIkTolerance [m]; branches closer than kChainBranchSeparation [rad] (max norm) are one.
inline constexpr double kChainIkTolerance = 1e-12;
inline constexpr int kChainIkIterations = 60;
inline constexpr double kChainBranchSeparation = 1e-6;

/// @brief LegKinematics of any three-revolute-joint chain (generic legs, issue of URDF import):
/// forward kinematics as the product of the joints' transforms, the geometric foot Jacobian and a
/// numerical inverse that finds every branch inside the limits. The leg frame L is B translated
/// to the pivot (joint 1's origin), mount_yaw 0.
class JointChainLeg final : public LegKinematics {
 public:
  explicit JointChainLeg(const JointChainParams& params);

  const std::vector<std::string>& joint_names() const override { return names_; }
  Eigen::Vector2d limits(int joint) const override;
  double pivot_height() const override { return p_.base_height + p_.joints[0].origin_xyz.z(); }
  double mount_yaw() const override { return 0.0; }

  Eigen::Vector3d forward(const JointVector& q) const override;
  FootJacobian jacobian(const JointVector& q) const override;
  /// A branch inside the limits, nothing when none is: for the Fig. 2b layout (as_three_dof) the
  /// three-dof leg's closed form, mapped, when it gives one (it misses feet behind the yaw axis);
  /// otherwise Newton from the limits' middles when that lands
  /// inside the limits, else of all branches the one nearest the middles (each joint's distance
  /// over its range, Euclidean). Deterministic: a function of foot_L alone.
  std::optional<JointVector> inverse(const Eigen::Vector3d& foot_L) const override;
  /// `inverse`, else the solution with the least limit excess; nothing out of reach.
  std::optional<JointVector> inverse_ignoring_limits(const Eigen::Vector3d& foot_L) const override;
  /// Some branch inside the limits from the 8 seeds lo + (hi − lo)·{1/4, 3/4} (it may miss one
  /// the 27 seeds find: for searches where a miss only shrinks an inner approximation).
  std::optional<JointVector> inverse_quick(const Eigen::Vector3d& foot_L) const;
  /// Every branch reaching `foot_L` inside the limits, sorted lexicographically.
  std::vector<JointVector> inverse_all(const Eigen::Vector3d& foot_L) const;
  /// Newton from `seed` alone: a solution (any limits, angles wrapped to within π of the limits'
  /// middles) or nothing.
  std::optional<JointVector> solve_from(const Eigen::Vector3d& foot_L, const JointVector& seed) const;
  /// `solve_from`, kept only when inside the limits.
  std::optional<JointVector> inverse_from(const Eigen::Vector3d& foot_L, const JointVector& seed) const;
  /// The foot in L for a ground point `foot_B` (x–y in B [m]) with the base `base_height_m` above
  /// the ground.
  Eigen::Vector3d ground_foot_L(const Vec2& foot_B, double base_height_m) const;
  /// Each joint's frame (its child link's frame) at angles q, in B [m] (pivot included).
  std::array<Eigen::Isometry3d, 3> joint_frames_B(const JointVector& q) const;
  /// Pivot (joint 1's origin) in B [m].
  Vec2 pivot_B() const { return p_.joints[0].origin_xyz.head<2>(); }
  /// Sum of the link lengths from the pivot to the foot [m]: no foot lies farther from the pivot.
  double reach_bound() const;

  const JointChainParams& params() const { return p_; }

 private:
  std::vector<JointVector> solutions(const Eigen::Vector3d& foot_L, bool inside_only) const;
  /// The Fig. 2b reading (q_fig = sign·q + offset per joint) when the chain is that layout.
  struct Fig2bMap {
    ThreeDofLegParams params;
    Eigen::Vector3d sign, offset;
  };
  std::optional<Fig2bMap> fig2b_;
  std::optional<JointVector> fig2b_inverse(const Eigen::Vector3d& foot_L, bool inside_only) const;
  JointChainParams p_;
  std::vector<std::string> names_;
  std::array<Eigen::Matrix3d, 3> origin_R_;
};

/// The Fig. 2b reading of a chain when it is one (hip yaw about B's z at the pivot, then two
/// parallel horizontal axes, coxa, femur and tibia in one vertical plane through the yaw axis,
/// the coxa horizontal; joint signs and zero offsets mapped): its ThreeDofLegParams with
/// `pivot_height` as height. Nothing for any other layout. Decided to kChainLayoutTolerance.
std::optional<ThreeDofLegParams> as_three_dof(const JointChainParams& chain);
inline constexpr double kChainLayoutTolerance = 1e-12;

}  // namespace crawlsim
