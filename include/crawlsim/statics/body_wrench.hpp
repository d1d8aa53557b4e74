// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "crawlsim/motion/body_state.hpp"

namespace crawlsim {

/// Standard gravity [m/s²].
inline constexpr double kGravity = 9.80665;

/// Force [N] and moment about the CoM [N·m] in W, stacked (force first).
using Wrench = Eigen::Matrix<double, 6, 1>;

/// @brief The input of Fig. 4's first component: the wrench the stance feet must supply,
/// F = m (a + g ẑ) [N], and zero moment about the CoM (constant yaw rate, leg mass neglected).
Wrench required_wrench(double mass_kg, const BodyState& body);

}  // namespace crawlsim
