// SPDX-License-Identifier: MIT
#include "crawlsim/sim/sim_state.hpp"

#include <algorithm>

namespace crawlsim {

std::vector<Vec2> SimState::stance_feet_W() const {
  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs)
    if (in_contact(leg)) stance.push_back(foot_W(leg));
  return stance;
}

PerLeg<Vec2> SimState::feet_at(double t_s, double clearance, double foot_speed) const {
  PerLeg<Vec2> f = feet_W;
  if (transfer) {
    const double up = clearance / foot_speed;
    const double move = (transfer->to_W - transfer->from_W).norm() / foot_speed;
    double lambda = move > 0.0 ? (t_s - transfer->t_lift - up) / move : 1.0;
    lambda = std::clamp(lambda, 0.0, 1.0);
    f[transfer->leg] = transfer->from_W + lambda * (transfer->to_W - transfer->from_W);
  }
  return f;
}

}  // namespace crawlsim
