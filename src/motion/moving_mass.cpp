// SPDX-License-Identifier: MIT
#include "crawlsim/motion/moving_mass.hpp"

#include <cmath>

namespace crawlsim {

void damped_axis(double m, double c, double f, double x0, double v0, double t, double& x, double& v) {
  if (c == 0.0) {
    v = v0 + f / m * t;
    x = x0 + v0 * t + 0.5 * f / m * t * t;
    return;
  }
  const double k = c / m, v_inf = f / c;
  const double decay = -std::expm1(-k * t);
  v = v_inf + (v0 - v_inf) * (1.0 - decay);
  x = x0 + v_inf * t + (v0 - v_inf) * decay / k;
}

MovingMass::MovingMass(double mass_kg, double yaw_inertia_kgm2, double damping_Ns_per_m, double yaw_damping_Nms_per_rad)
    : m_(mass_kg), inertia_(yaw_inertia_kgm2), c_(damping_Ns_per_m), c_yaw_(yaw_damping_Nms_per_rad) {}

BodyState MovingMass::after(const BodyState& b, const PlanarWrench& w, double dt) const {
  BodyState out = b;
  for (int i = 0; i < 2; ++i) damped_axis(m_, c_, w.force_W[i], b.com_W[i], b.v_com_W[i], dt, out.com_W[i], out.v_com_W[i]);
  damped_axis(inertia_, c_yaw_, w.torque, b.yaw, b.yaw_rate, dt, out.yaw, out.yaw_rate);
  Vec2 a;
  double alpha = 0.0;
  accelerations(out, w, a, alpha);
  out.a_com_W = Eigen::Vector3d(a.x(), a.y(), 0.0);
  out.v_com_W.z() = 0.0;
  return out;
}

void MovingMass::accelerations(const BodyState& b, const PlanarWrench& w, Vec2& a_W, double& yaw_acc) const {
  a_W = (w.force_W - c_ * Vec2(b.v_com_W.x(), b.v_com_W.y())) / m_;
  yaw_acc = (w.torque - c_yaw_ * b.yaw_rate) / inertia_;
}

}  // namespace crawlsim
