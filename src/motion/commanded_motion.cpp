// SPDX-License-Identifier: MIT
#include "crawlsim/motion/commanded_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crawlsim/core/direction.hpp"
#include "crawlsim/core/tolerances.hpp"

namespace crawlsim {

namespace {

Vec2 planar(const Eigen::Vector3d& v) { return Vec2(v.x(), v.y()); }

/// The first direction the reference moves in (W), probed every 10 ms for its first 100 s.
std::optional<ReferenceSample> first_motion(const MotionReference& ref) {
  constexpr int kProbes = 10000;
  constexpr double kProbeStep = 0.01;
  for (int i = 0; i <= kProbes; ++i) {
    const ReferenceSample r = ref.at(i * kProbeStep);
    if (r.v_W.norm() > kRestSpeed) return r;
    if (i * kProbeStep > ref.end_time()) break;
  }
  return std::nullopt;
}

/// The body state the gait predicts from: creeping at rest, curvature and yaw per metre cut.
BodyState prediction_input(BodyState b, const Vec2& heading_W) {
  Vec2 v = planar(b.v_com_W);
  double speed = v.norm();
  const bool slow = speed < kPredictionRestSpeed;
  if (slow) {
    speed = std::max({speed, kCreepSpeed, std::abs(b.yaw_rate) / kMaxPredictedCurvature});
    v = speed * heading_W;
  }
  const Vec2 u = v / speed, n(-u.y(), u.x());
  double kappa = slow ? 0.0 : n.dot(planar(b.a_com_W)) / (speed * speed);
  if (std::abs(kappa) < kStraightCurvature) kappa = 0.0;
  kappa = std::clamp(kappa, -kMaxPredictedCurvature, kMaxPredictedCurvature);
  double yaw_per_m = b.yaw_rate / speed;
  if (std::abs(yaw_per_m) < kStraightCurvature) yaw_per_m = 0.0;
  yaw_per_m = std::clamp(yaw_per_m, -kMaxPredictedCurvature, kMaxPredictedCurvature);
  const Vec2 a = kappa == 0.0 ? Vec2(0.0, 0.0) : Vec2(kappa * speed * speed * n);
  b.v_com_W = Eigen::Vector3d(v.x(), v.y(), 0.0);
  b.a_com_W = Eigen::Vector3d(a.x(), a.y(), 0.0);
  b.yaw_rate = yaw_per_m * speed;
  return b;
}

}  // namespace

CommandedMotion::CommandedMotion(const RobotModel& robot, const MotionReference& reference)
    : reference_(reference),
      body_(robot.moving_mass_kg(), robot.moving_mass_yaw_inertia(), robot.moving_mass.damping_Ns_per_m,
            robot.moving_mass.yaw_damping_Nms_per_rad),
      controller_(robot.controller, body_),
      com_B_(robot.com_B),
      com_height_m_(robot.body.com_height_m) {
  if (const auto r = first_motion(reference_)) {
    start_heading_W_ = r->v_W.normalized();
    start_crab_B_ = canonical_angle(std::atan2(start_heading_W_.y(), start_heading_W_.x()) - r->yaw);
  }
  reset();
}

void CommandedMotion::reset() {
  k_ = 0;
  offset_from_W_ = offset_to_W_ = Vec2(0.0, 0.0);
  shift_start_ = shift_end_ = 0.0;
  tau_ = 0.0;
  rate_ = rate_target_ = 1.0;
  period_state_ = BodyState{};
  period_state_.com_W = Eigen::Vector3d(com_B_.x(), com_B_.y(), com_height_m_);
  period_distance_ = 0.0;
  limited_periods_ = 0;
  now_ = 0.0;
  heading_W_ = start_heading_W_;
  begin_period();
  predict();
  revision_ = 0;
  revision_arc_ = *ahead_;
  revision_speed_ = 0.0;
  revision_yaw_rate_ = 0.0;
}

ReferenceSample CommandedMotion::commanded_at(double t) const { return reference_.at(reference_clock(t)); }

ReferenceSample CommandedMotion::reference_at(double t) const {
  const ReferenceSample c = commanded_at(t);
  ReferenceSample r = c;
  r.v_W = rate_ * c.v_W;
  r.yaw_rate = rate_ * c.yaw_rate;
  r.a_W = rate_ * rate_ * c.a_W + rate_dot_ * c.v_W;
  r.yaw_acc = rate_ * rate_ * c.yaw_acc + rate_dot_ * c.yaw_rate;
  const Vec2 d = offset_to_W_ - offset_from_W_;
  if (t >= shift_end_) {
    r.com_W += offset_to_W_;
  } else if (t > shift_start_) {
    const double T = shift_end_ - shift_start_, u = (t - shift_start_) / T;
    r.com_W += offset_from_W_ + (u * u * (3.0 - 2.0 * u)) * d;
    r.v_W += (6.0 * u * (1.0 - u) / T) * d;
    r.a_W += (6.0 * (1.0 - 2.0 * u) / (T * T)) * d;
  } else {
    r.com_W += offset_from_W_;
  }
  return r;
}

void CommandedMotion::shift_by(const Vec2& offset_W, double duration_s) {
  offset_from_W_ = offset_to_W_;
  offset_to_W_ += offset_W;
  shift_start_ = horizon();
  shift_end_ = shift_start_ + duration_s;
}

void CommandedMotion::set_progress_target(double rate) { rate_target_ = std::clamp(rate, 0.0, 1.0); }

void CommandedMotion::begin_period() {
  rate_dot_ = 0.0;
  if (rate_ != rate_target_) {
    const double period = controller_.params().period_s;
    const double now = rate_ * reference_.at(tau_).v_W.norm();
    const double ahead = std::max(reference_.at(tau_ + rate_ * period).v_W.norm(), kCreepSpeed);
    const double dv = braking_deceleration() * period;
    const double next = rate_target_ > rate_ ? std::min(rate_target_, rate_ + dv / ahead)
                                             : std::clamp((now - dv) / ahead, rate_target_, rate_);
    rate_dot_ = (next - rate_) / period;
    rate_ = next;

  }
  held_ = controller_.command(reference_at(period_start(k_)), period_state_);
  if (held_.force_limited || held_.torque_limited) ++limited_periods_;
  Vec2 a;
  double alpha = 0.0;
  body_.accelerations(period_state_, held_.wrench, a, alpha);
  period_state_.a_com_W = Eigen::Vector3d(a.x(), a.y(), 0.0);
}

BodyState CommandedMotion::advance_to(double t) {
  if (t < now_ || t > horizon() + kHorizonSlack)
    throw std::logic_error("CommandedMotion: advanced outside [now, horizon]");
  if (t >= horizon() - kHorizonSlack) {
    const double end = horizon();
    period_distance_ = distance_at(end);
    period_state_ = state_at(end);
    tau_ += rate_ * controller_.params().period_s;
    ++k_;
    begin_period();
  }
  now_ = t;
  const BodyState b = state_at(t);
  if (planar(b.v_com_W).norm() >= kPredictionRestSpeed) heading_W_ = planar(b.v_com_W).normalized();
  predict();
  revise(b, t);
  return b;
}

void CommandedMotion::revise(const BodyState& b, double t) {
  const ArcPrediction& r = *revision_arc_;
  const Vec2 v_predicted = revision_speed_ * r.tangent_W(r.path_length(t));
  if ((planar(b.v_com_W) - v_predicted).norm() > kTwistChange || std::abs(b.yaw_rate - revision_yaw_rate_) > kYawRateChange) {
    ++revision_;
    revision_arc_ = *ahead_;
    revision_speed_ = planar(b.v_com_W).norm();
    revision_yaw_rate_ = b.yaw_rate;
  }
}

BodyState CommandedMotion::state_at(double t) const {
  return body_.after(period_state_, held_.wrench, std::max(0.0, t - period_start(k_)));
}

Pose2 CommandedMotion::pose_at(double t) const {
  const BodyState b = state_at(t);
  const Vec2 d = yaw_direction(b.yaw);
  const Vec2 com_offset_W(d.x() * com_B_.x() - d.y() * com_B_.y(), d.y() * com_B_.x() + d.x() * com_B_.y());
  return Pose2{planar(b.com_W) - com_offset_W, b.yaw};
}

Vec2 CommandedMotion::com_at(double t) const { return planar(state_at(t).com_W); }

bool CommandedMotion::at_end(double t) const {
  const BodyState b = state_at(t);
  return reference_clock(t) >= reference_.end_time() && planar(b.v_com_W).norm() < kStoppedSpeed &&
         (reference_at(t).com_W - planar(b.com_W)).norm() < kRestLead;
}

Vec2 CommandedMotion::heading_at(double t) const {
  const Vec2 v = planar(state_at(t).v_com_W);
  return v.norm() >= kRestSpeed ? Vec2(v.normalized()) : heading_W_;
}

double CommandedMotion::distance_at(double t) const {
  // Five-point Gauss–Legendre over the part of the period up to t (|v| is smooth in it).
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                       0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                         0.4786286704993665, 0.2369268850561891};
  const double t0 = period_start(k_), h = std::max(0.0, t - t0);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const BodyState b = body_.after(period_state_, held_.wrench, 0.5 * h * (kNodes[i] + 1.0));
    sum += kWeights[i] * planar(b.v_com_W).norm();
  }
  return period_distance_ + 0.5 * h * sum;
}

void CommandedMotion::predict() {
  const ArcPrediction next(prediction_input(state_at(now_), heading_W_), now_, distance_at(now_), com_B_);
  if (ahead_) *ahead_ = next;
  else ahead_.emplace(next);
}

namespace {

/// The longest transfer [s] and the farthest area vertex from the CoM [m].
std::pair<double, double> longest_transfer(const RobotModel& robot) {
  double diameter = 0.0, reach = 0.0;
  for (const LegModel& leg : robot.legs)
    for (const Vec2& p : leg.area.vertices_B()) {
      reach = std::max(reach, (p - robot.com_B).norm());
      for (const Vec2& q : leg.area.vertices_B()) diameter = std::max(diameter, (p - q).norm());
    }
  return {(diameter + 2.0 * robot.transfer.clearance) / robot.transfer.foot_speed, reach};
}

double linear_acceleration_bound(const RobotModel& robot) {
  constexpr double kMaxSpeed = 2.0;
  return robot.controller.max_acceleration_mps2 + robot.moving_mass.damping_Ns_per_m * kMaxSpeed / robot.moving_mass_kg();
}

}  // namespace

double transfer_deviation_bound(const RobotModel& robot) {
  const auto [t, reach] = longest_transfer(robot);
  const double a = linear_acceleration_bound(robot) + robot.controller.max_yaw_acceleration_rad_s2 * reach;
  return 0.5 * a * t * t;
}

double com_deviation_bound(const RobotModel& robot) {
  const double t = longest_transfer(robot).first;
  return 0.5 * linear_acceleration_bound(robot) * t * t;
}

}  // namespace crawlsim
