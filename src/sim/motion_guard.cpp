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

}  // namespace

MotionGuard::MotionGuard(const RobotModel& robot, CommandedMotion& source, const GaitParams& gait, const Terrain* terrain,
                         double reach_margin_m, double support_margin_m, double run_duration_s)
    : robot_(robot), source_(source), arc_step_(gait.arc_sample_step),
      areas_(std::make_shared<KernelAreas>(robot)), gait_(gait), terrain_(terrain), reach_margin_m_(reach_margin_m),
      support_margin_m_(support_margin_m), run_duration_s_(run_duration_s) {}

MotionGuard::~MotionGuard() = default;

void MotionGuard::reset() {
  rate_ = 1.0;
  next_check_ = verified_until_ = 0.0;
  blocked_ticks_ = shifts_ = 0;
  landings_at_stop_ = lifts_seen_ = 0;
  last_lift_t_ = -1.0;
}

std::vector<LegId> MotionGuard::legs_by_margin(const SimState& s) const {
  const BodyState b = source_.state_at(s.t);
  const ReferenceSample c = source_.commanded_at(s.t);
  std::optional<ArcPrediction> commanded;
  if (planar(b.v_com_W).norm() < kStoppedSpeed && c.v_W.norm() >= kRestSpeed) {
    BodyState p = b;
    const double speed = c.v_W.norm();
    const Vec2 v = std::max(kCreepSpeed, speed) * c.v_W / speed;
    p.v_com_W = Eigen::Vector3d(v.x(), v.y(), 0.0);
    p.a_com_W = Eigen::Vector3d::Zero();
    p.yaw_rate = std::clamp(c.yaw_rate / speed, -kMaxPredictedCurvature, kMaxPredictedCurvature) * v.norm();
    commanded.emplace(p, s.t, source_.distance_at(s.t), robot_.com_B);
  }
  const MotionProfile& path = commanded ? static_cast<const MotionProfile&>(*commanded) : source_.path_ahead();
  const BasicPathFrame<filtered::FT> frame(robot_, path, path.path_length(s.t), arc_step_, &areas_->filtered_areas);
  std::vector<std::pair<double, LegId>> km;
  for (LegId leg : kAllLegs)
    if (s.in_contact(leg)) km.emplace_back(frame.km_double(leg, s.foot_W(leg)), leg);
  std::stable_sort(km.begin(), km.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<LegId> out;
  for (const auto& [m, leg] : km) out.push_back(leg);
  return out;
}

RehearsalOutcome MotionGuard::rehearse_from(const SimState& s, const GaitPolicy& policy, double rate) const {
  const RehearsalPlan plan{rate, s.t + kRehearsalHorizon, run_duration_s_, std::nullopt, rate == 0.0};
  return rehearse(robot_, source_, policy, s, gait_, terrain_, plan);
}

std::optional<PlannerIntervention> MotionGuard::plan(const SimState& s, const GaitAction& /*gait*/,
                                                     const GaitPolicy& policy) {
  const bool in_air = s.transfer.has_value();
  if (in_air && s.transfer->t_lift != last_lift_t_) {
    ++lifts_seen_;
    last_lift_t_ = s.transfer->t_lift;
  }
  const int landings = lifts_seen_ - (in_air ? 1 : 0);
  const bool may_move = rate_ > 0.0 || (!in_air && landings > landings_at_stop_ && !source_.shifting(s.t));
  if (may_move && s.t + kEventTimeSlack >= next_check_) {
    next_check_ = s.t + kReplanPeriod;
    std::string failed, stop_fails;
    for (double rate : kGuardRates) {
      const RehearsalOutcome r = rehearse_from(s, policy, rate);
      if (r.held) {
        verified_until_ = s.t + kRehearsalHorizon;
        return change_rate(rate, landings, failed);
      }
      const std::string why = r.failure + " at " + format_double(r.t_end, "%.3f") + " s";
      if (failed.empty()) failed = "rate " + format_double(rate, "%.2f") + ": " + why;
      if (rate == 0.0) stop_fails = " (the stop fails too: " + why + ")";
    }
    if (s.t + kEventTimeSlack >= verified_until_)
      return change_rate(0.0, landings, failed + "; no rate holds, stopping" + stop_fails);
  }
  if (rate_ == 0.0 && !in_air && s.tick_due) return shift(s, policy);
  return std::nullopt;
}

std::optional<PlannerIntervention> MotionGuard::change_rate(double rate, int landings,
                                                            const std::string& why) {
  if (rate == rate_) return std::nullopt;
  const double was = rate_;
  rate_ = rate;
  source_.set_progress_target(rate);
  const std::string reason = "a rehearsal of the next " + format_double(kRehearsalHorizon, "%.2f") + " s at rate " +
                             format_double(rate, "%.2f") + " holds" + (why.empty() ? "" : " (" + why + ")");
  if (rate == 0.0) {
    blocked_ticks_ = shifts_ = 0;
    landings_at_stop_ = landings;
    return PlannerIntervention{PlannerAction::Stop, why};
  }
  if (was == 0.0) {
    blocked_ticks_ = 0;
    return PlannerIntervention{PlannerAction::Resume, "a leg has landed since the stop, and " + reason};
  }
  return PlannerIntervention{rate < was ? PlannerAction::Slow : PlannerAction::SpeedUp, reason};
}

std::optional<PlannerIntervention> MotionGuard::shift(const SimState& s, const GaitPolicy& policy) {
  const BodyState b = source_.state_at(s.t);
  if (source_.shifting(s.t) || planar(b.v_com_W).norm() >= kStoppedSpeed || shifts_ >= kMaxShiftsPerStop) return std::nullopt;
  if (++blocked_ticks_ < kShiftIdleTicks) return std::nullopt;
  blocked_ticks_ = 0;
  const std::vector<LegId> legs = legs_by_margin(s);
  for (double reach : {reach_margin_m_, 0.5 * reach_margin_m_})
    for (double support : {robot_.safety_margin + support_margin_m_ + kGuardMargin, robot_.safety_margin})
      for (LegId leg : legs)
        if (auto i = try_shift(s, policy, leg, reach, support)) return i;
  return std::nullopt;
}

std::optional<PlannerIntervention> MotionGuard::try_shift(const SimState& s, const GaitPolicy& policy, LegId leg,
                                                          double reach_m, double support_m) {
  const auto target = body_shift_target(robot_, s, source_.state_at(s.t).yaw, leg, reach_m, support_m);
  if (!target) return std::nullopt;
  const Vec2 offset = *target - source_.com_at(s.t);
  const double duration = std::max(kMinShiftDuration, std::sqrt(6.0 * offset.norm() / source_.braking_deceleration()));
  const RehearsalPlan plan{0.0, s.t + duration + kRehearsalHorizon, run_duration_s_, std::make_pair(offset, duration), false};
  if (!rehearse(robot_, source_, policy, s, gait_, terrain_, plan).held) return std::nullopt;
  ++shifts_;
  source_.shift_by(offset, duration);
  return PlannerIntervention{PlannerAction::Shift, "the body has stood at rest " + std::to_string(kShiftIdleTicks) +
                                                       " control ticks unable to resume: it moves " +
                                                       format_double(offset.norm(), "%.3f") + " m in " +
                                                       format_double(duration, "%.2f") + " s, every foot down, so that " +
                                                       std::string(leg_name(leg)) + " can lift (rehearsed)"};
}

}  // namespace crawlsim
