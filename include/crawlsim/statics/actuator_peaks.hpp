// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/statics/actuator_sampler.hpp"

namespace crawlsim {

/// Two samples of a quantity whose values differ by less than this fraction of the peak are the
/// same peak: the statics chain (pseudo-inverse, Jacobians) rounds at ~1e-14 relative, so a
/// constant load sampled twice can differ by that much; the tables print 4 significant digits.
inline constexpr double kPeakTieTolerance = 1e-9;

/// @brief A running maximum with the instant [s] and leg where it occurred: of several equal
/// samples (equal within kPeakTieTolerance) the first in time is the peak.
struct Peak {
  double value = 0.0;
  double t = 0.0;
  std::optional<LegId> leg;
  bool seen = false;
  /// Folds in a sample taken at `at`, later than every sample offered before.
  void offer(double v, double at, std::optional<LegId> where);
  /// Folds in another peak over other samples (any instant): ties go to the earlier instant.
  void merge(const Peak& other);
  nlohmann::json to_json() const;
};

/// The `joint` of a JointLimitExcursion when the foot is out of the links' reach.
inline constexpr const char* kReachExcursion = "reach";

/// @brief The start of a joint-limit excursion of one leg: the joint named `joint` left its
/// limits (at angle `q`), or `joint` is kReachExcursion: the foot is out of the links' reach.
struct JointLimitExcursion {
  double t = 0.0;
  LegId leg = LegId::LF;
  std::string joint;
  std::optional<double> q;
  bool swing = true;
  nlohmann::json to_json() const;  ///< the `joint_limit` event of events.jsonl
};

/// The joints of a sweep's torque columns (max_velocity.csv, the checkpoint's peak_torque_Nm),
/// in their order: the robot's joint names (RobotModel::joint_names); a robot without joint
/// models keeps the three-dof leg's names, its columns empty, so its tables have their layout.
std::vector<std::string> envelope_joint_names(const RobotModel& robot);

/// @brief The few figures a sweep keeps per run: envelopes over legs [N], [-], [N·m], [rad/s],
/// [W]. peak_torque_Nm holds one peak per joint of the names the envelope was taken for
/// (envelope_joint_names), in their order, 0 for a joint no leg has.
struct ActuatorEnvelope {
  bool forces = false, joints = false;
  double peak_normal_force_N = 0.0;
  double max_friction_coefficient = 0.0;
  std::vector<double> peak_torque_Nm;
  double peak_joint_speed_rad_s = 0.0;
  double peak_power_W = 0.0;
  int limit_excursions = 0;
};

/// @brief The actuator requirements of one run (Fig. 4's outputs, peaks over its samples):
/// peak normal force, the largest friction coefficient |f_t|/f_n needed, negative normal
/// forces, and per leg and joint the peak |τ| [N·m], |q̇| [rad/s] and |τ·q̇| [W]; joint-limit
/// excursions of the swing (and stance) feet. Joints are named by each leg's LegKinematics.
class ActuatorPeaks {
 public:
  ActuatorPeaks(bool forces, bool joints, double mass_kg, double com_height_m, double sample_period);

  /// Folds in one sample; returns the events that start at it (events.jsonl): `joint_limit`
  /// (a joint of a leg leaves its limits) and `negative_normal_force` (a stance foot would
  /// have to be pulled by the ground).
  std::vector<nlohmann::json> add(const ActuatorSample& s);

  /// The envelope with one torque peak per name of `joint_names`, in that order.
  ActuatorEnvelope envelope(const std::vector<std::string>& joint_names) const;
  /// How many joint-limit excursions started over the run.
  int limit_excursions() const { return static_cast<int>(excursions_.size()); }
  /// The `actuators` object of summary.json (docs/outputs.md).
  nlohmann::json to_json() const;

 private:
  struct JointPeaks {
    Peak torque, speed, power;
  };
  /// One leg's joints, named by its model when its first joint sample arrives.
  struct LegJointPeaks {
    bool seen = false;
    std::vector<std::string> names;
    std::vector<JointPeaks> joints;
    std::vector<bool> outside;  ///< per joint, then the reach
  };
  void meet_joints(LegJointPeaks& leg, const LegKinematics& model);
  std::size_t joint_slot(const std::string& name) const;

  bool forces_, joints_;
  double mass_kg_, com_height_m_, sample_period_;
  long samples_ = 0;
  Peak normal_force_, friction_;
  long negative_samples_ = 0;
  std::optional<nlohmann::json> first_negative_;
  PerLeg<bool> negative_{};
  PerLeg<Peak> leg_normal_force_, leg_friction_;
  PerLeg<LegJointPeaks> legs_;
  std::vector<std::string> joint_names_;  ///< over legs, in the order met
  std::vector<Peak> worst_excess_;        ///< per joint of joint_names_, over legs [rad]
  long samples_outside_ = 0;
  long singular_samples_ = 0;
  std::vector<JointLimitExcursion> excursions_;
};

}  // namespace crawlsim
