// SPDX-License-Identifier: MIT
#include "crawlsim/sim/stability_monitor.hpp"

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

StabilityMonitor::StabilityMonitor(const RobotModel& robot, const MotionSource& motion, const Terrain* terrain)
    : robot_(robot), motion_(motion), terrain_(terrain) {}

std::optional<Failure> StabilityMonitor::violation(const SimState& st, double t) const {
  const Pose2 pose = motion_.pose_at(t);
  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs) {
    if (!st.in_contact(leg)) continue;
    stance.push_back(st.foot_W(leg));
    if (!robot_.leg(leg).area.contains_B(pose.to_body(st.foot_W(leg))))
      return Failure{FailureKind::StanceOutOfReach, leg, {}, false};
  }
  if (!supports(stance, motion_.com_at(t), robot_.safety_margin))
    return Failure{FailureKind::ComOutsideSupport, std::nullopt, {}, false};
  return std::nullopt;
}

double StabilityMonitor::first_violation(const SimState& s, double t0, double t1) const {
  double lo = t0, hi = t1;
  for (int k = 0; k < kFailureBisectionSteps && hi - lo > kFailureTimeResolution; ++k) {
    const double mid = 0.5 * (lo + hi);
    (violation(s, mid) ? hi : lo) = mid;
  }
  return hi;
}

const std::vector<Vec2>& StabilityMonitor::hull(const SimState& s) const {
  std::vector<Vec2> stance = s.stance_feet_W();
  if (!hull_valid_ || stance != stance_W_) {
    hull_W_ = support_hull(stance);
    stance_W_ = std::move(stance);
    hull_valid_ = true;
  }
  return hull_W_;
}

double StabilityMonitor::margin(const SimState& s, double t) const {
  return hull_margin(hull(s), motion_.com_at(t)) - robot_.safety_margin;
}

double StabilityMonitor::longitudinal_margin(const SimState& s, double t) const {
  return hull_longitudinal_margin(hull(s), motion_.com_at(t), motion_.heading_at(t));
}

bool StabilityMonitor::forbidden(const Vec2& p_W) const { return terrain_ && terrain_->forbidden(p_W); }

std::optional<Failure> StabilityMonitor::landing(const Transfer& tr, double t, FailureKind forbidden_kind) const {
  const Pose2 pose = motion_.pose_at(t);
  if (!robot_.leg(tr.leg).area.contains_B(pose.to_body(tr.to_W)))
    return Failure{FailureKind::LandedOutOfReach, tr.leg, {}, false};
  if (forbidden(tr.to_W)) return Failure{forbidden_kind, tr.leg, {}, false};
  return std::nullopt;
}

}  // namespace crawlsim
