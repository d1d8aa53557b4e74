// SPDX-License-Identifier: MIT
#include "crawlsim/sim/motion_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crawlsim/core/format.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/motion/arc_prediction.hpp"
#include "crawlsim/sim/body_shift.hpp"

namespace crawlsim {

namespace {

Vec2 planar(const Eigen::Vector3d& v) { return Vec2(v.x(), v.y()); }

std::vector<Vec2> ccw_triangle(std::vector<Vec2> p) {
  const Vec2 a = p[1] - p[0], b = p[2] - p[0];
  if (a.x() * b.y() - a.y() * b.x() < 0.0) std::swap(p[1], p[2]);
  return p;
}

}  // namespace

MotionGuard::MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain,
                         double reach_margin_m, double support_margin_m)
    : robot_(robot), source_(source), monitor_(robot, source, terrain), arc_step_(gait.arc_sample_step),
      areas_(std::make_shared<KernelAreas>(robot)), reach_margin_m_(reach_margin_m), support_margin_m_(support_margin_m) {}

MotionGuard::~MotionGuard() = default;

void MotionGuard::reset() {
  stopped_ = false;
  blocked_ticks_ = shifts_ = 0;
  landings_at_stop_ = lifts_seen_ = 0;
  last_lift_t_ = -1.0;
}

TravelBound MotionGuard::travel(double t) const {
  const BodyState b = source_.state_at(t);
  TravelBound tb;
  tb.speed = std::max(planar(b.v_com_W).norm(), source_.reference_at(t).v_W.norm());
  tb.cap = std::max(tb.speed, source_.commanded_at(t).v_W.norm());
  tb.accel = robot_.controller.max_acceleration_mps2;
  tb.braking = source_.braking_deceleration();
  tb.period = robot_.controller.period_s;
  tb.lead = (source_.reference_at(t).com_W - source_.com_at(t)).norm();
  return tb;
}

StanceOutlook MotionGuard::outlook(const SimState& s) const {
  const BodyState b = source_.state_at(s.t);
  const ReferenceSample c = source_.commanded_at(s.t);
  const bool moving = planar(b.v_com_W).norm() >= kStoppedSpeed || c.v_W.norm() < kRestSpeed;
  std::optional<ArcPrediction> commanded;
  if (!moving) {
    BodyState p = b;
    const double speed = c.v_W.norm();
    const Vec2 v = std::max(kCreepSpeed, speed) * c.v_W / speed;
    p.v_com_W = Eigen::Vector3d(v.x(), v.y(), 0.0);
    p.a_com_W = Eigen::Vector3d::Zero();
    p.yaw_rate = std::clamp(c.yaw_rate / speed, -kMaxPredictedCurvature, kMaxPredictedCurvature) * v.norm();
    commanded.emplace(p, s.t, source_.distance_at(s.t), robot_.com_B);
  }
  const MotionProfile& path = commanded ? static_cast<const MotionProfile&>(*commanded) : source_.path_ahead();
  const Vec2 heading = commanded ? Vec2(c.v_W.normalized()) : source_.heading_at(s.t);
  const BasicPathFrame<filtered::FT> frame(robot_, path, path.path_length(s.t), arc_step_, &areas_->filtered_areas);
  StanceOutlook o;
  for (LegId leg : kAllLegs)
    if (s.in_contact(leg)) o.km.emplace_back(frame.km_double(leg, s.foot_W(leg)), leg);
  std::stable_sort(o.km.begin(), o.km.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  const Vec2 com = source_.com_at(s.t);
  if (s.transfer) {
    o.free_in = std::max(0.0, s.transfer->t_touchdown - s.t);
    std::vector<Vec2> feet;
    for (const auto& [km, leg] : o.km) feet.push_back(s.foot_W(leg));
    const auto r = ray_inside(ccw_triangle(feet), com, heading, robot_.safety_margin);
    o.support_exit = r && r->first == 0.0 ? r->second : 0.0;
  }
  return o;
}

std::optional<PlannerIntervention> MotionGuard::plan(const SimState& s, const GaitAction& /*gait*/) {
  const bool in_air = s.transfer.has_value();
  if (in_air && s.transfer->t_lift != last_lift_t_) {
    ++lifts_seen_;
    last_lift_t_ = s.transfer->t_lift;
  }
  const int landings = lifts_seen_ - (in_air ? 1 : 0);
  const StanceOutlook o = outlook(s);
  const TravelBound tb = travel(s.t);
  const auto braking = [&](double dt) { return tb.braking_after(tb.period, dt); };
  const double stop = tb.braking_after(tb.period, std::numeric_limits<double>::infinity());
  if (!stopped_) {
    const auto going = first_shortfall(o, braking, stop);
    if (!going) return std::nullopt;
    stopped_ = true;
    blocked_ticks_ = shifts_ = 0;
    landings_at_stop_ = landings;
    source_.set_progress_target(0.0);
    return PlannerIntervention{"stop", going->what() + " one controller period from now"};
  }
  const auto blocked = first_shortfall(o, [&](double dt) { return braking(dt) + kGuardMargin; }, stop + kGuardMargin);
  if (!blocked && !in_air && landings > landings_at_stop_ && !source_.shifting(s.t)) {
    stopped_ = false;
    source_.set_progress_target(1.0);
    return PlannerIntervention{"resume", "a leg has landed since the stop, and every margin outlasts braking by " +
                                             format_double(kGuardMargin, "%.3f") + " m"};
  }
  if (blocked && !in_air && s.tick_due) return shift(s, *blocked, o);
  return std::nullopt;
}

std::optional<PlannerIntervention> MotionGuard::shift(const SimState& s, const Shortfall& blocked, const StanceOutlook& o) {
  const BodyState b = source_.state_at(s.t);
  if (source_.shifting(s.t) || planar(b.v_com_W).norm() >= kStoppedSpeed || shifts_ >= kMaxShiftsPerStop) return std::nullopt;
  if (++blocked_ticks_ < kShiftIdleTicks) return std::nullopt;
  blocked_ticks_ = 0;
  ++shifts_;
  const LegId leg = blocked.leg.value_or(o.km.front().second);
  const auto target = body_shift_target(robot_, s, b.yaw, leg, reach_margin_m_,
                                        robot_.safety_margin + support_margin_m_ + kGuardMargin);
  if (!target) return std::nullopt;
  const Vec2 offset = *target - source_.com_at(s.t);
  const double duration = std::max(kMinShiftDuration, std::sqrt(6.0 * offset.norm() / source_.braking_deceleration()));
  source_.shift_by(offset, duration);
  return PlannerIntervention{"shift", blocked.what() + " at rest: the body moves " + format_double(offset.norm(), "%.3f") +
                                          " m in " + format_double(duration, "%.2f") + " s, every foot down, so that " +
                                          std::string(leg_name(leg)) + " can lift"};
}

}  // namespace crawlsim
