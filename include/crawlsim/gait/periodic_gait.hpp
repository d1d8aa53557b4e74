// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief The classical periodic wave(-crab) gait (McGhee & Frank 1968) as a baseline mode:
/// fixed phases, no foothold search.
///
/// Legs follow the crab-sector crawl sequence FL–RR–FR–RL of the free gait's wave mode; touchdown
/// phases FL 0, FR ½, RL β, RR β − ½ (forward: LF 0, RF ½, LR β, RR β − ½). A transfer moves the
/// foot one stride λ over the ground, so (1 − β)·T = (λ + 2h)/v_f with λ = v·T, which gives
/// T = 2h / (v_f(1 − β) − v). The stroke R = βλ must fit the reachable area's chord c along the
/// motion through the nominal foothold; unless β is given, the largest β with R = c:
/// β = c(v_f − v) / (2hv + c·v_f). Feet land at the front of their chord. The mode's top speed
/// is reached at β = 3/4: v = c·v_f / (4c + 6h).
class PeriodicGait {
 public:
  PeriodicGait(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params);

  double duty_factor() const { return beta_; }
  double period() const { return period_; }    ///< T [s]; infinite when the speed is too high
  double stride() const { return stride_; }    ///< λ [m]
  double stroke() const { return beta_ * stride_; }  ///< R [m]
  double chord() const { return chord_; }      ///< c [m], the smallest over the legs
  bool feasible() const { return feasible_; }  ///< a positive period exists (v < v_f(1 − β))
  std::string why_infeasible() const { return why_; }

  /// Touchdown phase of a leg in [0, 1).
  double touchdown_phase(LegId leg) const { return phase_[leg]; }
  /// First lift time ≥ t of a leg [s].
  double next_lift(LegId leg, double t) const;
  /// Foothold in W for a touchdown at time t: the front of the leg's chord at that pose.
  Vec2 foothold_at(LegId leg, double t_touchdown) const;
  /// The steady-state feet at t = 0 (phase 0: FL touching down, all feet on the ground).
  PerLeg<Vec2> initial_feet() const;

  /// Top speed of the mode for a chord c: β = 3/4 in the relation above.
  static double top_speed(double chord, double foot_speed, double clearance);

 private:
  const MotionProfile& motion_;
  double beta_ = 0.75, period_ = 0.0, stride_ = 0.0, chord_ = 0.0;
  bool feasible_ = true;
  std::string why_;
  PerLeg<double> phase_;
  PerLeg<Vec2> front_B_;
};

/// Length of the chord of a convex polygon along the unit direction `u` through point `p`, and
/// its front end (largest projection on u).
double chord_through(const std::vector<Vec2>& polygon, const Vec2& p, const Vec2& u, Vec2* front = nullptr);

}  // namespace crawlsim
