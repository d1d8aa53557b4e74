// SPDX-License-Identifier: MIT
#include "crawlsim/statics/actuator_peaks.hpp"

#include <algorithm>
#include <cmath>

namespace crawlsim {

namespace {
/// A normal force within this fraction of the body weight of 0 is neither negative nor a
/// friction denominator (the force split rounds at ~1e-15 of the weight).
constexpr double kZeroForceFraction = 1e-9;
double tie_band(double peak) { return kPeakTieTolerance * std::abs(peak); }
}  // namespace

void Peak::offer(double v, double at, std::optional<LegId> where) {
  if (seen && !(v > value + tie_band(value))) return;
  value = v;
  t = at;
  leg = where;
  seen = true;
}

void Peak::merge(const Peak& other) {
  if (!other.seen) return;
  const bool larger = other.value > value + tie_band(value);
  const bool tie_earlier = !(other.value < value - tie_band(value)) && other.t < t;
  if (seen && !larger && !tie_earlier) return;
  *this = other;
}

nlohmann::json Peak::to_json() const {
  if (!seen) return nullptr;
  nlohmann::json j{{"value", value}, {"t", t}};
  if (leg) j["leg"] = std::string(leg_name(*leg));
  return j;
}

nlohmann::json JointLimitExcursion::to_json() const {
  nlohmann::json j{{"t", t}, {"event", "joint_limit"}, {"leg", std::string(leg_name(leg))},
                   {"joint", joint}, {"phase", swing ? "swing" : "stance"}};
  if (q) j["q"] = *q;
  return j;
}

ActuatorPeaks::ActuatorPeaks(bool forces, bool joints, double mass_kg, double com_height_m, double sample_period)
    : forces_(forces), joints_(joints), mass_kg_(mass_kg), com_height_m_(com_height_m), sample_period_(sample_period) {}

void ActuatorPeaks::meet_joints(LegJointPeaks& leg, const LegKinematics& model) {
  leg.seen = true;
  leg.names = model.joint_names();
  leg.joints.assign(leg.names.size(), JointPeaks{});
  leg.outside.assign(leg.names.size() + 1, false);
  for (const std::string& n : leg.names)
    if (std::find(joint_names_.begin(), joint_names_.end(), n) == joint_names_.end()) {
      joint_names_.push_back(n);
      worst_excess_.emplace_back();
    }
}

std::size_t ActuatorPeaks::joint_slot(const std::string& name) const {
  return static_cast<std::size_t>(std::find(joint_names_.begin(), joint_names_.end(), name) - joint_names_.begin());
}

std::vector<nlohmann::json> ActuatorPeaks::add(const ActuatorSample& s) {
  std::vector<nlohmann::json> events;
  std::vector<JointLimitExcursion> started;
  ++samples_;
  const double eps = kZeroForceFraction * mass_kg_ * kGravity;
  bool any_outside = false;
  for (LegId leg : kAllLegs) {
    const LegSample& l = s.legs[leg];
    if (forces_ && l.contact) {
      const double fn = l.force_W.z();
      normal_force_.offer(fn, s.t, leg);
      leg_normal_force_[leg].offer(fn, s.t, leg);
      const bool negative = fn < -eps;
      if (negative) {
        const nlohmann::json where{{"t", s.t}, {"leg", std::string(leg_name(leg))}, {"fz", fn}};
        if (negative_samples_++ == 0) first_negative_ = where;
        if (!negative_[leg]) {
          nlohmann::json e = where;
          e["event"] = "negative_normal_force";
          events.push_back(e);
        }
      } else if (fn > eps) {
        const double mu = l.force_W.head<2>().norm() / fn;
        friction_.offer(mu, s.t, leg);
        leg_friction_[leg].offer(mu, s.t, leg);
      }
      negative_[leg] = negative;
    }
    if (!l.joints || !l.kinematics) continue;
    LegJointPeaks& p = legs_[leg];
    if (!p.seen) meet_joints(p, *l.kinematics);
    const JointState& j = *l.joints;
    const std::size_t n = p.names.size();
    std::vector<bool> out(n + 1, false);
    if (j.reachable)
      for (std::size_t k = 0; k < n; ++k) out[k] = j.outside_limits[k];
    out[n] = !j.reachable;
    for (std::size_t k = 0; k <= n; ++k) {
      if (out[k] && !p.outside[k]) {
        const auto e = static_cast<Eigen::Index>(k);
        started.push_back({s.t, leg, k < n ? p.names[k] : std::string(kReachExcursion),
                           k < n ? std::optional<double>(j.q[e]) : std::nullopt, !l.contact});
      }
      p.outside[k] = out[k];
      any_outside = any_outside || out[k];
    }
    if (!j.reachable) continue;
    for (std::size_t k = 0; k < n; ++k) {
      const double excess = j.excess[static_cast<Eigen::Index>(k)];
      if (excess > 0.0) worst_excess_[joint_slot(p.names[k])].offer(excess, s.t, leg);
    }
    if (!j.speed_valid) ++singular_samples_;
    for (std::size_t k = 0; k < n; ++k) {
      const auto e = static_cast<Eigen::Index>(k);
      JointPeaks& jp = p.joints[k];
      if (j.speed_valid) jp.speed.offer(std::abs(j.qd[e]), s.t, leg);
      if (forces_) {
        jp.torque.offer(std::abs(j.tau[e]), s.t, leg);
        if (j.speed_valid) jp.power.offer(std::abs(j.tau[e] * j.qd[e]), s.t, leg);
      }
    }
  }
  samples_outside_ += any_outside;
  excursions_.insert(excursions_.end(), started.begin(), started.end());
  for (const JointLimitExcursion& e : started) events.push_back(e.to_json());
  return events;
}

std::vector<std::string> envelope_joint_names(const RobotModel& robot) {
  std::vector<std::string> names = robot.joint_names();
  if (names.empty()) names = ThreeDofLeg(ThreeDofLegParams{}).joint_names();
  return names;
}

ActuatorEnvelope ActuatorPeaks::envelope(const std::vector<std::string>& joint_names) const {
  ActuatorEnvelope e;
  e.peak_torque_Nm.assign(joint_names.size(), 0.0);
  e.forces = forces_;
  e.joints = joints_;
  e.peak_normal_force_N = normal_force_.value;
  e.max_friction_coefficient = friction_.value;
  for (const LegJointPeaks& leg : legs_)
    for (std::size_t k = 0; k < leg.names.size(); ++k) {
      const JointPeaks& p = leg.joints[k];
      const auto at = std::find(joint_names.begin(), joint_names.end(), leg.names[k]);
      if (at != joint_names.end()) {
        double& torque = e.peak_torque_Nm[static_cast<std::size_t>(at - joint_names.begin())];
        torque = std::max(torque, p.torque.value);
      }
      e.peak_joint_speed_rad_s = std::max(e.peak_joint_speed_rad_s, p.speed.value);
      e.peak_power_W = std::max(e.peak_power_W, p.power.value);
    }
  e.limit_excursions = limit_excursions();
  return e;
}

nlohmann::json ActuatorPeaks::to_json() const {
  nlohmann::json j;
  j["samples"] = samples_;
  j["sample_period_s"] = sample_period_;
  if (forces_) {
    j["mass_kg"] = mass_kg_;
    j["com_height_m"] = com_height_m_;
    j["gravity_mps2"] = kGravity;
    j["peak_normal_force_N"] = normal_force_.to_json();
    j["max_friction_coefficient"] = friction_.to_json();
    j["negative_normal_force"] = {{"samples", negative_samples_},
                                  {"first", first_negative_ ? *first_negative_ : nlohmann::json(nullptr)}};
    nlohmann::json feet = nlohmann::json::object();
    for (LegId leg : kAllLegs)
      feet[std::string(leg_name(leg))] = {{"peak_normal_force_N", leg_normal_force_[leg].to_json()},
                                          {"max_friction_coefficient", leg_friction_[leg].to_json()}};
    j["feet"] = feet;
  }
  if (!joints_) return j;
  nlohmann::json legs = nlohmann::json::object(), envelope = nlohmann::json::object();
  for (const std::string& name : joint_names_) {
    JointPeaks all;
    for (LegId leg : kAllLegs) {
      const LegJointPeaks& lp = legs_[leg];
      const auto at = std::find(lp.names.begin(), lp.names.end(), name);
      if (at == lp.names.end()) continue;
      const JointPeaks& p = lp.joints[static_cast<std::size_t>(at - lp.names.begin())];
      nlohmann::json pj{{"peak_abs_speed_rad_s", p.speed.to_json()}};
      if (forces_) {
        pj["peak_abs_torque_Nm"] = p.torque.to_json();
        pj["peak_abs_power_W"] = p.power.to_json();
      }
      legs[std::string(leg_name(leg))][name] = pj;
      all.speed.merge(p.speed);
      all.torque.merge(p.torque);
      all.power.merge(p.power);
    }
    nlohmann::json aj{{"peak_abs_speed_rad_s", all.speed.to_json()}};
    if (forces_) {
      aj["peak_abs_torque_Nm"] = all.torque.to_json();
      aj["peak_abs_power_W"] = all.power.to_json();
    }
    envelope[name] = aj;
  }
  j["joints"] = envelope;
  j["legs"] = legs;
  j["singular_samples"] = singular_samples_;
  nlohmann::json worst = nlohmann::json::object();
  for (std::size_t k = 0; k < joint_names_.size(); ++k) worst[joint_names_[k]] = worst_excess_[k].to_json();
  j["joint_limits"] = {{"inside", excursions_.empty()},
                       {"excursions", excursions_.size()},
                       {"samples_outside", samples_outside_},
                       {"first", excursions_.empty() ? nlohmann::json(nullptr) : excursions_.front().to_json()},
                       {"largest_excess_rad", worst}};
  return j;
}

}  // namespace crawlsim
