// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/motion/motion_reference.hpp"
#include "crawlsim/motion/moving_mass.hpp"

namespace crawlsim {

/// @brief What the controller commands at one instant, and whether a limit cut it.
struct ControlOutput {
  PlanarWrench wrench;
  bool force_limited = false;
  bool torque_limited = false;
};

/// @brief The impedance controller of paper Fig. 1: a spring and damper between the moving
/// mass and its reference, with the reference's own acceleration and the body's drag fed
/// forward: F = m·a_ref + c·v_ref + D·(v_ref − v) + K·(x_ref − x), K = m·ω², D = 2ζ·m·ω (yaw
/// alike, with I, c_ψ and the yaw error wrapped to (−π, π]). |F| is cut to m·a_max (its
/// direction kept) and |τ| to I·α_max, so without drag |a| ≤ a_max and |ψ''| ≤ α_max.
class ImpedanceController {
 public:
  ImpedanceController(const ImpedanceParams& params, const MovingMass& body);
  ControlOutput command(const ReferenceSample& ref, const BodyState& b) const;
  const ImpedanceParams& params() const { return params_; }

 private:
  ImpedanceParams params_;
  MovingMass body_;  ///< a copy: a controller copied with its body stays whole
};

}  // namespace crawlsim
