// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief What the run-time guard of a commanded motion reads ahead (docs/model.md,
/// "Body-motion planner"): how far the body can travel in a given time, and whether the stance
/// feet last until the transfers that would free them can land.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief How far the body can travel [m] from now, going on or braking: a bound on the
/// moving mass under its controller's force limit.
struct TravelBound {
  double speed = 0.0;       ///< the larger of the body's and the reference's speeds now [m/s]
  double cap = 0.0;         ///< the speed it may reach going on: max(speed, the command's) [m/s]
  double accel = 0.0;       ///< the controller's acceleration bound a_max [m/s²]
  double braking = 0.0;     ///< the reference's braking rate a_b [m/s²]
  double period = 0.0;      ///< the controller period T [s]
  double lead = 0.0;        ///< the reference's lead over the CoM [m]

  /// Going on for dt [s]: accelerating at a_max up to `cap`, plus the lead.
  double going_on(double dt) const;
  /// Going on for `first` [s], then braking: at most v₁²/(2·a_b) + 2·v₁·T after it (v₁ the
  /// speed then), and never more than v₁·(dt − first); plus the lead and kGuardMargin.
  double braking_after(double first, double dt) const;
  /// braking_after(0, ∞): the stopping distance from now [m].
  double stopping_distance() const;
};

/// @brief The stance as the guard sees it at one instant: the stance legs' kinematic margins
/// along the path ahead, in the order the gait will lift them, when the next of them can be
/// lifted, and the CoM's room in the support triangle while a leg is in the air.
struct StanceOutlook {
  std::vector<std::pair<double, LegId>> km;  ///< the stance legs' KMs [m], rising (ties in leg order)
  double free_in = 0.0;  ///< until the leg in the air lands [s] (0 with none)
  /// The KM [m] of the foot in the air where it will land (from now along the path), if any.
  std::optional<double> landing_km;
  /// With a leg in the air: how far the CoM may go along its heading inside the support
  /// triangle (eroded by the safety margin) [m].
  std::optional<double> support_exit;
};

/// @brief Why the outlook does not hold under a travel bound: the margin that runs out, its
/// room and what the travel needs [m].
struct Shortfall {
  enum class Kind { Support, Reach, Landing };
  Kind kind = Kind::Reach;
  std::optional<LegId> leg;  ///< none: the support
  double room = 0.0, need = 0.0;
  /// "the KM of RR (0.101 m) is within the stopping distance (0.102 m)", ...
  std::string what() const;
};

/// The first shortfall of `o` when the body travels `travel(dt)` in dt [s] from now and stops
/// after `stop` [m]: the CoM stays in the support triangle until the leg in the air lands, and
/// every stance leg, and the foot in the air where it lands, outlasts the stop (the guard does not count on the gait lifting it first:
/// the gait's next lift may fail, S1 finding no foothold).
template <class Travel>
std::optional<Shortfall> first_shortfall(const StanceOutlook& o, const Travel& travel, double stop) {
  if (o.support_exit) {
    const double need = travel(o.free_in);
    if (need >= *o.support_exit) return Shortfall{Shortfall::Kind::Support, std::nullopt, *o.support_exit, need};
  }
  for (const auto& [km, leg] : o.km)
    if (stop >= km) return Shortfall{Shortfall::Kind::Reach, leg, km, stop};
  if (o.landing_km && stop >= *o.landing_km) return Shortfall{Shortfall::Kind::Landing, std::nullopt, *o.landing_km, stop};
  return std::nullopt;
}

/// Where the ray p + s·u (s ≥ 0, |u| = 1) runs inside the convex polygon `ccw` eroded by
/// `margin` [m]: [s_in, s_out], or none.
std::optional<std::pair<double, double>> ray_inside(const std::vector<Vec2>& ccw, const Vec2& p, const Vec2& u,
                                                    double margin);

}  // namespace crawlsim
