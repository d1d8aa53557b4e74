// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

namespace crawlsim {

/// @brief The omni-directional moving mass of paper Fig. 1 as a planar rigid body
/// (`moving_mass` in the robot config, docs/configs.md). Unset values take the defaults
/// RobotModel::moving_mass_kg() and moving_mass_yaw_inertia() state.
struct MovingMassParams {
  std::optional<double> mass_kg;             ///< [kg]; default body.mass, else 1 kg
  std::optional<double> yaw_inertia_kgm2;    ///< [kg·m²]; default mass·ρ², ρ² = mean |pivot − CoM|²/3
  double damping_Ns_per_m = 0.0;             ///< viscous drag on the CoM velocity [N·s/m]
  double yaw_damping_Nms_per_rad = 0.0;      ///< viscous drag on the yaw rate [N·m·s/rad]
};

/// @brief The impedance controller that drives the moving mass along a commanded reference
/// (paper Fig. 1; `controller` in the robot config). Gains per unit of mass and inertia, so
/// the motion is the same whatever the mass: K = m·ω², D = 2ζ·m·ω (yaw: I·ω², 2ζ·I·ω).
struct ImpedanceParams {
  double natural_frequency_rad_s = 4.0;    ///< ω [rad/s]
  double damping_ratio = 1.0;              ///< ζ (1: critically damped)
  double max_acceleration_mps2 = 1.0;      ///< the force limit, |F| ≤ m·a_max [m/s²]
  double max_yaw_acceleration_rad_s2 = 2.0;  ///< the torque limit, |τ| ≤ I·α_max [rad/s²]
  double period_s = 0.01;                  ///< the force is held for one period [s]
};

}  // namespace crawlsim
