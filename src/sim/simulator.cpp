// SPDX-License-Identifier: MIT
#include "crawlsim/sim/simulator.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/gait/periodic_gait.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/io/config_error.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/statics/step_profile.hpp"

namespace crawlsim {

namespace {
constexpr const char* kPeriodicOnForbidden = "periodic gait: scheduled foothold in a forbidden zone";

std::string num(double v) { return format_double(v, "%.17g"); }

nlohmann::json point_json(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }
}  // namespace

Simulator::Simulator(const RobotModel& robot, const MotionSpec& motion, const GaitParams& gait, SimOptions options)
    : robot_(robot), spec_(motion), gait_(gait), options_(options), motion_(make_motion(motion, robot.com_B)),
      areas_(std::make_shared<KernelAreas>(robot)) {
  const auto feet_B = robot.initial_feet_B(motion_->crab_angle_B(0.0));
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    feet_W_[i] = feet_B[i];
    contact_[i] = true;
  }
  const bool forces = robot.body.mass_kg.has_value();
  if (options_.actuators && (forces || (options_.record && robot.has_three_dof_legs())))
    actuators_ = std::make_unique<ActuatorSampler>(robot, *motion_);
}

std::array<FootInput, kLegCount> Simulator::foot_inputs(double t) const {
  std::array<FootInput, kLegCount> in;
  for (std::size_t i = 0; i < kLegCount; ++i) {
    in[i].contact = contact_[i];
    in[i].p_W = Eigen::Vector3d(feet_W_[i].x(), feet_W_[i].y(), 0.0);
  }
  if (transfer_) {
    const StepProfile step(transfer_->from_W, transfer_->to_W, transfer_->t_lift, robot_.transfer.clearance,
                           robot_.transfer.foot_speed);
    FootInput& f = in[static_cast<std::size_t>(index(transfer_->leg))];
    f.p_W = step.position_W(t);
    f.v_W = step.velocity_W(t);
  }
  return in;
}

std::array<Vec2, kLegCount> Simulator::feet_at(double t) const {
  std::array<Vec2, kLegCount> f = feet_W_;
  if (transfer_) {
    const double up = robot_.transfer.clearance / robot_.transfer.foot_speed;
    const double move = (transfer_->to_W - transfer_->from_W).norm() / robot_.transfer.foot_speed;
    double lambda = move > 0.0 ? (t - transfer_->t_lift - up) / move : 1.0;
    lambda = std::clamp(lambda, 0.0, 1.0);
    f[static_cast<std::size_t>(index(transfer_->leg))] = transfer_->from_W + lambda * (transfer_->to_W - transfer_->from_W);
  }
  return f;
}

std::optional<Simulator::Violation> Simulator::violation(double t) const {
  const double s = motion_->path_length(t);
  const Pose2 pose = motion_->body_pose(s);
  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    if (!contact_[i]) continue;
    stance.push_back(feet_W_[i]);
    if (!robot_.leg(leg).area.contains_B(pose.to_body(feet_W_[i])))
      return Violation{"stance foot left its reachable area", leg};
  }
  if (!supports(stance, motion_->com_W(s), robot_.safety_margin))
    return Violation{"CoM left the support pattern", std::nullopt};
  return std::nullopt;
}

std::vector<Vec2> Simulator::stance_feet() const {
  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs)
    if (contact_[static_cast<std::size_t>(index(leg))]) stance.push_back(feet_W_[static_cast<std::size_t>(index(leg))]);
  return stance;
}

double Simulator::longitudinal_margin(double t) const {
  const double s = motion_->path_length(t);
  return longitudinal_stability_margin(stance_feet(), motion_->com_W(s), motion_->tangent_W(s));
}

double Simulator::margin(double t) const {
  return support_margin(stance_feet(), motion_->com_W(motion_->path_length(t))) - robot_.safety_margin;
}

std::vector<nlohmann::json> RunResult::events() const {
  std::vector<nlohmann::json> out;
  for (const std::string& line : event_lines) out.push_back(nlohmann::json::parse(line));
  return out;
}

void Simulator::record(RunResult& out, const nlohmann::json& event) const {
  out.event_lines.push_back(event.dump());
  out.event_bytes += out.event_lines.back().size() + 1;
  check_readable(out.event_bytes, "events.jsonl", "shorten the run or lengthen the control period");
}

void Simulator::check_readable(std::size_t bytes, const char* file, const char* remedy) {
  if (bytes > kMaxInputBytes)
    throw UsageError(std::string("the run's ") + file + " would exceed the " + std::to_string(kMaxInputBytes >> 20) +
                     " MiB crawlsim reads back (draw, explain): " + remedy);
}

void Simulator::sample(double t, RunResult& out) const {
  std::string extra;
  if (actuators_) {
    const ActuatorSample a = actuators_->sample(t, foot_inputs(t));
    for (nlohmann::json& e : out.actuators->add(a))
      if (options_.record) record(out, e);
    if (options_.record) extra = actuators_->csv_fields(a);
  }
  if (!options_.record) return;
  const double s = motion_->path_length(t);
  const Vec2 com = motion_->com_W(s);
  const auto feet = feet_at(t);
  std::string row = num(t) + "," + (transfer_ ? "S2" : "S0") + "," +
                    (transfer_ ? std::string(leg_name(transfer_->leg)) : std::string()) + "," + num(com.x()) + "," +
                    num(com.y()) + "," + num(motion_->yaw(s));
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    row += "," + num(feet[i].x()) + "," + num(feet[i].y()) + "," + (contact_[i] ? "1" : "0");
  }
  row += "," + num(margin(t));
  const BasicPathFrame<filtered::FT> frame(robot_, *motion_, s, gait_.arc_sample_step, &areas_->filtered_areas);
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    row += "," + (contact_[i] ? num(frame.km_double(leg, feet_W_[i])) : std::string());
  }
  out.timeline_csv += row + extra + "\n";
  check_readable(out.timeline_csv.size(), "timeline.csv", "sample less often (--sample-period) or shorten the run");
}

RunResult Simulator::run() {
  RunResult out;
  GaitGenerator gen(robot_, *motion_, gait_, options_.kernel, options_.terrain.get());
  const auto on_forbidden = [&](const Vec2& p_W) { return options_.terrain && options_.terrain->forbidden(p_W); };
  if (options_.record) {
    out.timeline_csv = "t,state,transfer_leg,com_x,com_y,yaw";
    for (LegId leg : kAllLegs) {
      const std::string n(leg_name(leg));
      out.timeline_csv += "," + n + "_x," + n + "_y," + n + "_contact";
    }
    out.timeline_csv += ",stability_margin,KM_LF,KM_RF,KM_RR,KM_LR";
    if (actuators_) out.timeline_csv += actuators_->csv_header();
    out.timeline_csv += "\n";
  }
  if (actuators_)
    out.actuators.emplace(actuators_->has_forces(), actuators_->has_joints(), robot_.body.mass_kg.value_or(0.0),
                          robot_.body.com_height_m, options_.sample_period);
  const double dt = gait_.control_period;
  const double duration = spec_.duration;
  out.min_margin = std::numeric_limits<double>::infinity();
  long tick = 0;
  long sample_index = 0;
  double t = 0.0;
  auto next_sample = [&]() { return static_cast<double>(sample_index) * options_.sample_period; };
  auto record_until = [&](double t_end) {
    if (!options_.record && !actuators_) return;
    while (next_sample() <= t_end + 1e-12 && next_sample() <= duration + 1e-12) {
      sample(next_sample(), out);
      ++sample_index;
    }
  };
  bool terrain_blocked = false;  // the last S1 attempts failed only because of forbidden ground
  auto finish_failure = [&](double tf, const Violation& v) {
    record_until(tf);
    out.kernel = gen.stats();
    out.success = false;
    out.end_time = tf;
    out.failure_reason = v.reason + (terrain_blocked ? " (S1 found no foothold on allowed ground)" : "");
    out.failure_leg = v.leg;
    if (options_.record)
      record(out, {{"t", tf}, {"event", "failure"}, {"reason", out.failure_reason},
                            {"leg", v.leg ? nlohmann::json(std::string(leg_name(*v.leg))) : nlohmann::json(nullptr)}});
  };
  std::optional<PeriodicGait> plan;
  if (gait_.mode == GaitMode::Periodic) {
    plan.emplace(robot_, *motion_, gait_);
    out.periodic = nlohmann::json{{"duty_factor", plan->duty_factor()}, {"period", plan->period()},
                                  {"stride", plan->stride()}, {"stroke", plan->stroke()}, {"chord", plan->chord()}};
    if (!plan->feasible()) {
      finish_failure(0.0, Violation{plan->why_infeasible(), std::nullopt});
      return out;
    }
    feet_W_ = plan->initial_feet();
    for (LegId leg : kAllLegs)
      if (on_forbidden(feet_W_[static_cast<std::size_t>(index(leg))])) {
        finish_failure(0.0, Violation{kPeriodicOnForbidden, leg});
        return out;
      }
  }
  out.min_longitudinal_margin = std::numeric_limits<double>::infinity();
  if (auto v = violation(0.0)) {
    finish_failure(0.0, *v);
    return out;
  }
  auto lift = [&](LegId leg, const Vec2& to) {
    const auto i = static_cast<std::size_t>(index(leg));
    const double travel = (to - feet_W_[i]).norm();
    transfer_ = Transfer{leg, feet_W_[i], to, t, t + robot_.transfer.duration(travel)};
    contact_[i] = false;
    out.transfers += 1;
    out.sequence.push_back(leg);
    if (options_.record)
      record(out, {{"t", t}, {"event", "lift"}, {"leg", std::string(leg_name(leg))},
                            {"from", point_json(feet_W_[i])}, {"to", point_json(to)},
                            {"touchdown_t", transfer_->t_touchdown}});
  };
  bool run_tick = true;
  for (;;) {
    if (run_tick && !transfer_ && !plan) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<FootholdDecision> decisions = gen.tick(t, feet_W_);
      const auto t1 = std::chrono::steady_clock::now();
      if (options_.time_decisions && !decisions.empty()) {
        const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / decisions.size();
        for (std::size_t i = 0; i < decisions.size(); ++i) out.decision_us.push_back(us);
      }
      out.decisions += static_cast<int>(decisions.size());
      for (const FootholdDecision& d : decisions) {
        if (options_.record) {
          nlohmann::json e{{"t", d.t}, {"event", "decision"}, {"LT", std::string(leg_name(d.lt))}, {"found", d.found},
                           {"km_min", d.km_min}, {"td_min", d.td_min}, {"td_d", d.td_d}, {"exit_sp", d.exit_sp},
                           {"area_o", d.o_relaxed ? "relaxed" : "strict"},
                           {"vertices", {{"O", d.o_vertices}, {"D", d.d_vertices}, {"OD", d.od_vertices}}}};
          nlohmann::json tried = nlohmann::json::array();
          for (const NltAttempt& a : d.attempts)
            tried.push_back({{"NLT", std::string(leg_name(a.nlt))}, {"lift_samples", a.lift_samples},
                             {"pieces", a.pieces}, {"vertices", a.vertices}, {"rejected", a.rejected}});
          e["NLT_tried"] = tried;
          if (d.found) {
            e["P"] = point_json(d.foothold_W);
            e["NLT"] = std::string(leg_name(*d.nlt));
            e["km_lt"] = d.km_lt;
          } else {
            e["reason"] = d.reason;
          }
          record(out, e);
        }
        if (d.found) lift(d.lt, d.foothold_W);
        terrain_blocked = !d.found && d.reason.rfind("no foothold on allowed ground", 0) == 0;
      }
    }
    out.min_longitudinal_margin = std::min(out.min_longitudinal_margin, longitudinal_margin(t));
    if (auto v = violation(t)) {
      finish_failure(t, *v);
      out.distance = motion_->path_length(t);
      return out;
    }
    out.min_margin = std::min(out.min_margin, margin(t));
    const double t_tick = plan ? std::numeric_limits<double>::infinity() : static_cast<double>(tick + 1) * dt;
    double t_end = std::min(t_tick, duration);
    std::optional<LegId> lift_leg;
    if (plan) {
      for (LegId leg : kAllLegs) {
        if (!contact_[static_cast<std::size_t>(index(leg))]) continue;
        const double tl = plan->next_lift(leg, t);
        if (tl < t_end) {
          t_end = tl;
          lift_leg = leg;
        }
      }
    }
    const bool touchdown = transfer_ && transfer_->t_touchdown <= t_end + (plan ? 1e-9 : 0.0);
    if (touchdown) {
      if (lift_leg && transfer_->t_touchdown < t_end) lift_leg.reset();
      t_end = std::max(t, transfer_->t_touchdown);
    }
    if (violation(t_end)) {
      double lo = t, hi = t_end;
      for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (violation(mid) ? hi : lo) = mid;
      }
      finish_failure(hi, *violation(hi));
      out.distance = motion_->path_length(hi);
      return out;
    }
    record_until(t_end - 1e-12);
    out.min_longitudinal_margin = std::min(out.min_longitudinal_margin, longitudinal_margin(t_end));
    t = t_end;
    run_tick = false;
    if (touchdown) {
      const Transfer tr = *transfer_;
      const auto i = static_cast<std::size_t>(index(tr.leg));
      const Pose2 pose = motion_->body_pose(motion_->path_length(t));
      transfer_.reset();
      feet_W_[i] = tr.to_W;
      if (!robot_.leg(tr.leg).area.contains_B(pose.to_body(tr.to_W))) {
        finish_failure(t, Violation{"foot landed outside its reachable area", tr.leg});
        out.distance = motion_->path_length(t);
        return out;
      }
      if (on_forbidden(tr.to_W)) {
        finish_failure(t, Violation{plan ? kPeriodicOnForbidden
                                         : "foot landed in a forbidden zone",
                                    tr.leg});
        out.distance = motion_->path_length(t);
        return out;
      }
      contact_[i] = true;
      if (options_.record)
        record(out, {{"t", t}, {"event", "touchdown"}, {"leg", std::string(leg_name(tr.leg))},
                              {"at", point_json(tr.to_W)}});
    }
    if (lift_leg && t < duration) {
      if (transfer_) {
        finish_failure(t, Violation{"periodic gait: two legs would be in the air at once", lift_leg});
        out.distance = motion_->path_length(t);
        return out;
      }
      lift(*lift_leg, plan->foothold_at(*lift_leg, t + (1.0 - plan->duty_factor()) * plan->period()));
    }
    if (t >= duration) break;
    if (t >= t_tick) {
      ++tick;
      run_tick = true;
    }
  }
  record_until(duration);
  out.kernel = gen.stats();
  out.success = true;
  out.end_time = duration;
  out.distance = motion_->path_length(duration);
  if (options_.record) record(out, {{"t", duration}, {"event", "success"}});
  return out;
}

}  // namespace crawlsim
