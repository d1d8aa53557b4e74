// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/motion/body_state.hpp"

namespace crawlsim {

/// @brief One foot transfer (paper S2, Fig. 3): from lift-off to touchdown on a straight line
/// in W, raised by the clearance ([m], [s]).
struct Transfer {
  LegId leg = LegId::LF;
  Vec2 from_W{0.0, 0.0}, to_W{0.0, 0.0};
  double t_lift = 0.0, t_touchdown = 0.0;
};

/// The instant of the control tick after `completed` ticks of `control_period` [s] (the
/// control clock of the free gaits' state machine).
inline double tick_instant(long completed, double control_period) {
  return static_cast<double>(completed + 1) * control_period;
}

/// @brief Everything that changes during a run (the model — robot, motion, gait settings —
/// stays in the Simulator), as MuJoCo keeps mjData apart from mjModel: the clock, the feet and
/// their contacts, the transfer under way, and the gait's pending actions.
struct SimState {
  double t = 0.0;                  ///< [s]
  BodyState body;                  ///< the moving mass at t (from the motion source)
  long tick = 0;                   ///< control ticks completed (free gaits: t_tick = (tick + 1)·T_c)
  bool tick_due = true;            ///< the gait's state machine runs at this instant
  PerLeg<Vec2> feet_W;             ///< feet in contact where they stand; a lifted foot where it left
  PerLeg<bool> contact;
  std::optional<Transfer> transfer;          ///< at most one leg in the air
  std::optional<LegId> scheduled_lift;       ///< periodic gait: the leg its schedule lifts now
  bool terrain_blocked = false;    ///< the last S1 attempts failed only because of forbidden ground
  bool finished = false;           ///< the run has ended (success or failure)

  bool in_contact(LegId leg) const { return contact[leg]; }
  const Vec2& foot_W(LegId leg) const { return feet_W[leg]; }
  /// The positions of the feet in contact, in leg order.
  std::vector<Vec2> stance_feet_W() const;
  /// Every foot at time t: the swing foot on its Fig. 3 profile (rise, straight move at the
  /// foot speed, descent), the others where they stand.
  PerLeg<Vec2> feet_at(double t, double clearance, double foot_speed) const;
};

}  // namespace crawlsim
