// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/statics/actuator_sampler.hpp"

namespace crawlsim {

/// A running maximum with the instant [s] and leg where it occurred.
struct Peak {
  double value = 0.0;
  double t = 0.0;
  std::optional<LegId> leg;
  bool seen = false;
  void offer(double v, double at, std::optional<LegId> where);
  nlohmann::json to_json() const;
};

/// The start of a joint-limit excursion of one leg: `joint` 0..2 (q1..q3) left its limits,
/// or 3: the foot is out of the links' reach.
struct JointLimitExcursion {
  double t = 0.0;
  LegId leg = LegId::LF;
  int joint = 0;
  double q = 0.0;
  bool swing = true;
  nlohmann::json to_json() const;  ///< the `joint_limit` event of events.jsonl
};

/// The few figures a sweep keeps per run: envelopes over legs [N], [-], [N·m], [rad/s], [W].
struct ActuatorEnvelope {
  bool forces = false, joints = false;
  double peak_normal_force_N = 0.0;
  double max_friction_coefficient = 0.0;
  std::array<double, 3> peak_torque_Nm{0.0, 0.0, 0.0};
  double peak_joint_speed_rad_s = 0.0;
  double peak_power_W = 0.0;
  int limit_excursions = 0;
};

/// @brief The actuator requirements of one run (Fig. 4's outputs, peaks over its samples):
/// peak normal force, the largest friction coefficient |f_t|/f_n needed, negative normal
/// forces, and per leg and joint the peak |τ| [N·m], |q̇| [rad/s] and |τ·q̇| [W]; joint-limit
/// excursions of the swing (and stance) feet.
class ActuatorPeaks {
 public:
  ActuatorPeaks(bool forces, bool joints, double mass_kg, double com_height_m, double sample_period);

  /// Folds in one sample; returns the events that start at it (events.jsonl): `joint_limit`
  /// (a joint of a leg leaves its limits) and `negative_normal_force` (a stance foot would
  /// have to be pulled by the ground).
  std::vector<nlohmann::json> add(const ActuatorSample& s);

  ActuatorEnvelope envelope() const;
  /// The `actuators` object of summary.json (docs/outputs.md).
  nlohmann::json to_json() const;

 private:
  struct JointPeaks {
    Peak torque, speed, power;
  };
  bool forces_, joints_;
  double mass_kg_, com_height_m_, sample_period_;
  long samples_ = 0;
  Peak normal_force_, friction_;
  long negative_samples_ = 0;
  std::optional<nlohmann::json> first_negative_;
  std::array<bool, kLegCount> negative_{};
  std::array<Peak, kLegCount> leg_normal_force_, leg_friction_;
  std::array<bool, kLegCount> has_leg_{};
  std::array<std::array<JointPeaks, 3>, kLegCount> legs_{};
  std::array<std::array<bool, 4>, kLegCount> outside_{};
  long samples_outside_ = 0;
  std::array<Peak, 3> worst_excess_;  ///< per joint, over legs [rad]
  long singular_samples_ = 0;
  std::vector<JointLimitExcursion> excursions_;
};

}  // namespace crawlsim
