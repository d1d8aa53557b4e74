// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/motion/motion_source.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/statics/body_wrench.hpp"
#include "crawlsim/statics/leg_joints.hpp"

namespace crawlsim {

/// Where a foot is and how it moves in W at one instant ([m], [m/s]; ground z = 0).
struct FootInput {
  bool contact = true;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
};

/// One leg at one instant: its ground reaction force [N] (W, zero while lifted) and, for a
/// leg with a joint model, its joint state.
struct LegSample {
  bool contact = true;
  Eigen::Vector3d foot_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
  std::optional<JointState> joints;
  const LegKinematics* kinematics = nullptr;  ///< the model `joints` is of (owned by the sampler)
};

/// @brief Everything ActuatorPeaks folds in at one instant t [s]: the body state and every leg.
struct ActuatorSample {
  double t = 0.0;
  BodyState body;
  PerLeg<LegSample> legs;
};

/// @brief The abstraction layer of the paper's Fig. 4 evaluated along a run: from the motion
/// profile the body wrench (Fig. 1's moving mass), its distribution over the stance feet
/// (component 1, ForceDistribution) and, per 3-DOF leg, joint angles, speeds and torques
/// (component 5, LegJoints) with the swing feet on the Fig. 3 profile (component 3).
/// Forces need `body.mass`; joints need legs with a joint model (LegModel::joint_model).
class ActuatorSampler {
 public:
  ActuatorSampler(const RobotModel& robot, const MotionSource& motion);

  bool has_forces() const { return robot_.body.mass_kg.has_value(); }
  bool has_joints() const { return robot_.has_leg_kinematics(); }

  ActuatorSample sample(double t, const PerLeg<FootInput>& feet) const;

  /// The timeline columns this sampler adds (each starting with a comma), and their values: per
  /// leg with a joint model <leg>_z, then <leg>_q<k>, <leg>_qd<k> and <leg>_tau<k> for its
  /// joints k = 1..n.
  std::string csv_header() const;
  std::string csv_fields(const ActuatorSample& s) const;

 private:
  const RobotModel& robot_;
  const MotionSource& motion_;
  PerLeg<std::optional<LegJoints>> joints_;
};

}  // namespace crawlsim
