// SPDX-License-Identifier: MIT
#include "crawlsim/sim/motion_guard.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "crawlsim/core/format.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/sim/body_shift.hpp"

namespace crawlsim {

MotionGuard::MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain,
                         double reach_margin_m, double support_margin_m)
    : robot_(robot), source_(source), monitor_(robot, source, terrain), arc_step_(gait.arc_sample_step),
      areas_(std::make_shared<KernelAreas>(robot)), reach_margin_m_(reach_margin_m), support_margin_m_(support_margin_m) {}

MotionGuard::~MotionGuard() = default;

void MotionGuard::reset() {
  stopped_ = shifted_ = false;
  idle_ticks_ = 0;
  landings_at_stop_ = lifts_seen_ = 0;
  last_lift_t_ = -1.0;
}

std::pair<double, std::optional<LegId>> MotionGuard::room(const SimState& s) const {
  const MotionProfile& path = source_.path_ahead();
  const BasicPathFrame<filtered::FT> frame(robot_, path, path.path_length(s.t), arc_step_, &areas_->filtered_areas);
  std::pair<double, std::optional<LegId>> best{std::max(0.0, monitor_.margin(s, s.t)), std::nullopt};
  for (LegId leg : kAllLegs) {
    if (!s.in_contact(leg)) continue;
    const double km = frame.km_double(leg, s.foot_W(leg));
    if (km < best.first) best = {km, leg};
  }
  return best;
}

double MotionGuard::stopping_distance(double t, double ref_speed) const {
  const double period = robot_.controller.period_s;
  const BodyState b = source_.state_at(t);
  const double speed = Vec2(b.v_com_W.x(), b.v_com_W.y()).norm();
  const double lead = (source_.reference_at(t).com_W - source_.com_at(t)).norm();
  const double v = std::max(speed, ref_speed);
  const double settle = 2.0 / robot_.controller.natural_frequency_rad_s;
  return lead + v * v / (2.0 * source_.braking_deceleration()) + v * (settle + 2.0 * period) + kGuardMargin;
}

std::optional<PlannerIntervention> MotionGuard::plan(const SimState& s, const GaitAction& gait) {
  const bool in_air = s.transfer.has_value();
  if (in_air && s.transfer->t_lift != last_lift_t_) {
    ++lifts_seen_;
    last_lift_t_ = s.transfer->t_lift;
  }
  const int landings = lifts_seen_ - (in_air ? 1 : 0);
  const auto [room_m, leg] = room(s);
  const auto where = [&, leg = leg, room_m = room_m](double stop) {
    return (leg ? "the KM of " + std::string(leg_name(*leg)) : std::string("the support margin")) + " (" +
           format_double(room_m, "%.3f") + " m) is within the stopping distance (" + format_double(stop, "%.3f") + " m)";
  };
  if (!stopped_) {
    const bool no_lift = s.tick_due && !in_air && !gait.lift;
    const double stop = stopping_distance(s.t, source_.reference_at(s.t).v_W.norm());
    if (room_m > stop || !(in_air || no_lift)) return std::nullopt;
    stopped_ = true;
    shifted_ = false;
    idle_ticks_ = 0;
    landings_at_stop_ = landings;
    source_.set_progress_target(0.0);
    return PlannerIntervention{"stop", where(stop) + (in_air ? " before the leg in the air lands" : " and no leg could be lifted")};
  }
  if (!in_air && s.tick_due && !gait.lift) {
    if (auto i = shift(s)) return i;
  } else {
    idle_ticks_ = 0;
  }
  if (in_air || landings == landings_at_stop_ || room_m <= stopping_distance(s.t, 0.0) + kGuardMargin) return std::nullopt;
  stopped_ = false;
  source_.set_progress_target(1.0);
  return PlannerIntervention{"resume", "a leg has landed and the room ahead (" + format_double(room_m, "%.3f") + " m) exceeds the stopping distance"};
}

std::optional<PlannerIntervention> MotionGuard::shift(const SimState& s) {
  const BodyState b = source_.state_at(s.t);
  if (shifted_ || source_.shifting(s.t) || Vec2(b.v_com_W.x(), b.v_com_W.y()).norm() >= kStoppedSpeed) return std::nullopt;
  if (++idle_ticks_ < kShiftIdleTicks) return std::nullopt;
  const MotionProfile& path = source_.path_ahead();
  const BasicPathFrame<filtered::FT> frame(robot_, path, path.path_length(s.t), arc_step_, &areas_->filtered_areas);
  std::optional<LegId> leg;
  double km_min = 0.0;
  for (LegId j : kAllLegs) {
    const double km = frame.km_double(j, s.foot_W(j));
    if (!leg || km < km_min) std::tie(leg, km_min) = std::make_pair(j, km);
  }
  shifted_ = true;
  const auto target = body_shift_target(robot_, s, b.yaw, *leg, reach_margin_m_,
                                        robot_.safety_margin + support_margin_m_ + kGuardMargin);
  if (!target) return std::nullopt;
  const Vec2 offset = *target - source_.com_at(s.t);
  const double duration = std::max(kMinShiftDuration, std::sqrt(6.0 * offset.norm() / source_.braking_deceleration()));
  source_.shift_by(offset, duration);
  return PlannerIntervention{"shift", "no leg lifted for " + std::to_string(kShiftIdleTicks) + " ticks: the body moves " +
                                          format_double(offset.norm(), "%.3f") + " m in " + format_double(duration, "%.2f") +
                                          " s so that " + std::string(leg_name(*leg)) + " (KM " + format_double(km_min, "%.3f") +
                                          " m) can lift"};
}

}  // namespace crawlsim
