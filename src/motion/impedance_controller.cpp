// SPDX-License-Identifier: MIT
#include "crawlsim/motion/impedance_controller.hpp"

#include <cmath>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

ImpedanceController::ImpedanceController(const ImpedanceParams& params, const MovingMass& body)
    : params_(params), body_(body) {}

ControlOutput ImpedanceController::command(const ReferenceSample& ref, const BodyState& b) const {
  const double w = params_.natural_frequency_rad_s, zeta = params_.damping_ratio;
  const double m = body_.mass(), inertia = body_.yaw_inertia();
  const Vec2 x(b.com_W.x(), b.com_W.y()), v(b.v_com_W.x(), b.v_com_W.y());
  ControlOutput out;
  Vec2 f = m * ref.a_W + body_.damping() * ref.v_W + 2.0 * zeta * m * w * (ref.v_W - v) + m * w * w * (ref.com_W - x);
  const double f_max = m * params_.max_acceleration_mps2;
  if (f.norm() > f_max) {
    f *= f_max / f.norm();
    out.force_limited = true;
  }
  const double yaw_error = std::remainder(ref.yaw - b.yaw, 2.0 * kPi);
  double tau = inertia * ref.yaw_acc + body_.yaw_damping() * ref.yaw_rate +
               2.0 * zeta * inertia * w * (ref.yaw_rate - b.yaw_rate) + inertia * w * w * yaw_error;
  const double tau_max = inertia * params_.max_yaw_acceleration_rad_s2;
  if (std::abs(tau) > tau_max) {
    tau = std::copysign(tau_max, tau);
    out.torque_limited = true;
  }
  out.wrench = PlanarWrench{f, tau};
  return out;
}

}  // namespace crawlsim
