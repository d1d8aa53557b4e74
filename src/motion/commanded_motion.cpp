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
  if (speed < kRestSpeed) {
    v = kCreepSpeed * heading_W;
    speed = kCreepSpeed;
  }
  const Vec2 u = v / speed, n(-u.y(), u.x());
  double kappa = n.dot(planar(b.a_com_W)) / (speed * speed);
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
  period_state_ = BodyState{};
  period_state_.com_W = Eigen::Vector3d(com_B_.x(), com_B_.y(), com_height_m_);
  period_distance_ = 0.0;
  limited_periods_ = 0;
  now_ = 0.0;
  heading_W_ = start_heading_W_;
  begin_period();
  predict();
}

void CommandedMotion::begin_period() {
  held_ = controller_.command(reference_.at(period_start(k_)), period_state_);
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
    ++k_;
    begin_period();
  }
  now_ = t;
  const BodyState b = state_at(t);
  if (planar(b.v_com_W).norm() >= kRestSpeed) heading_W_ = planar(b.v_com_W).normalized();
  predict();
  return b;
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
  ahead_ = std::make_unique<ArcPrediction>(prediction_input(state_at(now_), heading_W_), now_, distance_at(now_), com_B_);
}

}  // namespace crawlsim
