// SPDX-License-Identifier: MIT
#include "crawlsim/statics/body_wrench.hpp"

namespace crawlsim {

Wrench required_wrench(double mass_kg, const BodyState& body) {
  Wrench w = Wrench::Zero();
  w.head<3>() = mass_kg * (body.a_com_W + Eigen::Vector3d(0.0, 0.0, kGravity));
  return w;
}

}  // namespace crawlsim
