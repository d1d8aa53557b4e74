// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/motion/body_state.hpp"
#include "crawlsim/robot/moving_mass_params.hpp"

namespace crawlsim {

/// @brief A planar force and yaw torque on the moving mass, in W [N], [N·m].
struct PlanarWrench {
  Vec2 force_W{0.0, 0.0};
  double torque = 0.0;
};

/// @brief The omni-directional moving mass of paper Fig. 1: a planar rigid body of mass m and
/// yaw inertia I with viscous damping c (c_ψ on the yaw rate), m·v' = F − c·v, I·ω' = τ − c_ψ·ω.
/// Under a wrench held over an interval the motion is in closed form (exponential approach to
/// F/c, or uniform acceleration when c = 0), so no integration error enters a run.
class MovingMass {
 public:
  MovingMass(double mass_kg, double yaw_inertia_kgm2, double damping_Ns_per_m, double yaw_damping_Nms_per_rad);

  /// The state `dt` [s] after `b` with `w` held; z and the CoM height stay as in `b`.
  BodyState after(const BodyState& b, const PlanarWrench& w, double dt) const;
  /// The acceleration [m/s²] and yaw acceleration [rad/s²] under `w` at the velocity of `b`.
  void accelerations(const BodyState& b, const PlanarWrench& w, Vec2& a_W, double& yaw_acc) const;

  double mass() const { return m_; }
  double yaw_inertia() const { return inertia_; }
  double damping() const { return c_; }
  double yaw_damping() const { return c_yaw_; }

 private:
  double m_, inertia_, c_, c_yaw_;
};

/// One axis of m·v' = f − c·v from (x0, v0) after time t: position, velocity.
void damped_axis(double m, double c, double f, double x0, double v0, double t, double& x, double& v);

}  // namespace crawlsim
