// SPDX-License-Identifier: MIT
#include "crawlsim/sim/command_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/format.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

const CommandRecorder::AtSample& CommandRecorder::at_sample(double t) const {
  if (!at_ || at_->t != t) at_ = AtSample{t, source_.reference_at(t), source_.state_at(t)};
  return *at_;
}

void CommandRecorder::on_start() {
  at_.reset();
  started_ = false;
  last_t_ = last_ref_speed_ = last_speed_ = 0.0;
  ref_distance_ = max_error_ = stopped_ = 0.0;
  shifts_ = 0;
}

void CommandRecorder::on_event(const RunEvent& event) {
  if (const auto* e = std::get_if<PlannerEvent>(&event))
    if (e->action == PlannerAction::Shift) ++shifts_;
}

void CommandRecorder::on_sample(const RunSample& sample) {
  const AtSample& at = at_sample(sample.t);
  const BodyState& b = at.body;
  const double ref_speed = source_.on_schedule_at(sample.t).v_W.norm(), speed = Vec2(b.v_com_W.x(), b.v_com_W.y()).norm();
  max_error_ = std::max(max_error_, (Vec2(b.com_W.x(), b.com_W.y()) - at.ref.com_W).norm());
  if (started_) {
    const double dt = sample.t - last_t_;
    ref_distance_ += 0.5 * dt * (ref_speed + last_ref_speed_);
    if (speed < kStoppedSpeed && last_speed_ < kStoppedSpeed) stopped_ += dt;
  }
  started_ = true;
  last_t_ = sample.t;
  last_ref_speed_ = ref_speed;
  last_speed_ = speed;
  at_.reset();
}

std::string CommandRecorder::csv_header() const {
  return ",ref_x,ref_y,ref_yaw,ref_vx,ref_vy,ref_omega,vx,vy,omega,fx,fy,tau";
}

void CommandRecorder::append_fields(std::string& out, const RunSample& sample) const {
  const AtSample& at = at_sample(sample.t);
  const ReferenceSample& ref = at.ref;
  const BodyState& b = at.body;
  const PlanarWrench& w = source_.control().wrench;
  for (double v : {ref.com_W.x(), ref.com_W.y(), ref.yaw, ref.v_W.x(), ref.v_W.y(), ref.yaw_rate, b.v_com_W.x(),
                   b.v_com_W.y(), b.yaw_rate, w.force_W.x(), w.force_W.y(), w.torque}) {
    out += ',';
    append_g17(out, v);
  }
}

nlohmann::json CommandRecorder::summary(const RunResult& r) const {
  const double t = r.end_time;
  const double clock = source_.reference_clock(t), end = source_.reference_end();
  return nlohmann::json{{"reference_clock_s", clock},
                        {"reached_end", std::isfinite(end) && clock >= end},
                        {"distance_m", r.distance},
                        {"mean_speed_mps", t > 0.0 ? r.distance / t : 0.0},
                        {"commanded_distance_m", ref_distance_},
                        {"commanded_mean_speed_mps", t > 0.0 ? ref_distance_ / t : 0.0},
                        {"max_tracking_error_m", max_error_},
                        {"time_stopped_s", stopped_},
                        {"controller_limited_periods", source_.limited_periods()},
                        {"body_shifts", shifts_},
                        {"clamps", clamps_}};
}

}  // namespace crawlsim
