// SPDX-License-Identifier: MIT
#include "crawlsim/statics/actuator_peaks.hpp"

#include <cmath>

namespace crawlsim {

namespace {
constexpr const char* kExcursionNames[4] = {"hip_yaw", "hip_pitch", "knee", "reach"};
}  // namespace

void Peak::offer(double v, double at, std::optional<LegId> where) {
  if (seen && !(v > value)) return;
  value = v;
  t = at;
  leg = where;
  seen = true;
}

nlohmann::json Peak::to_json() const {
  if (!seen) return nullptr;
  nlohmann::json j{{"value", value}, {"t", t}};
  if (leg) j["leg"] = std::string(leg_name(*leg));
  return j;
}

nlohmann::json JointLimitExcursion::to_json() const {
  nlohmann::json j{{"t", t}, {"event", "joint_limit"}, {"leg", std::string(leg_name(leg))},
                   {"joint", kExcursionNames[joint]}, {"phase", swing ? "swing" : "stance"}};
  if (joint < 3) j["q"] = q;
  return j;
}

ActuatorPeaks::ActuatorPeaks(bool forces, bool joints, double mass_kg, double com_height_m, double sample_period)
    : forces_(forces), joints_(joints), mass_kg_(mass_kg), com_height_m_(com_height_m), sample_period_(sample_period) {}

std::vector<nlohmann::json> ActuatorPeaks::add(const ActuatorSample& s) {
  std::vector<nlohmann::json> events;
  std::vector<JointLimitExcursion> started;
  ++samples_;
  const double eps = 1e-9 * mass_kg_ * kGravity;
  bool any_outside = false;
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const LegSample& l = s.legs[i];
    if (forces_ && l.contact) {
      const double fn = l.force_W.z();
      normal_force_.offer(fn, s.t, leg);
      leg_normal_force_[i].offer(fn, s.t, leg);
      const bool negative = fn < -eps;
      if (negative) {
        const nlohmann::json where{{"t", s.t}, {"leg", std::string(leg_name(leg))}, {"fz", fn}};
        if (negative_samples_++ == 0) first_negative_ = where;
        if (!negative_[i]) {
          nlohmann::json e = where;
          e["event"] = "negative_normal_force";
          events.push_back(e);
        }
      } else if (fn > eps) {
        const double mu = l.force_W.head<2>().norm() / fn;
        friction_.offer(mu, s.t, leg);
        leg_friction_[i].offer(mu, s.t, leg);
      }
      negative_[i] = negative;
    }
    if (!l.joints) continue;
    has_leg_[i] = true;
    const JointState& j = *l.joints;
    std::array<bool, 4> out{j.outside_limits[0], j.outside_limits[1], j.outside_limits[2], !j.reachable};
    if (!j.reachable) out = {false, false, false, true};
    for (int k = 0; k < 4; ++k) {
      if (out[static_cast<std::size_t>(k)] && !outside_[i][static_cast<std::size_t>(k)])
        started.push_back({s.t, leg, k, k < 3 ? j.q[k] : 0.0, !l.contact});
      outside_[i][static_cast<std::size_t>(k)] = out[static_cast<std::size_t>(k)];
      any_outside = any_outside || out[static_cast<std::size_t>(k)];
    }
    if (!j.reachable) continue;
    for (std::size_t k = 0; k < 3; ++k)
      if (j.excess[static_cast<Eigen::Index>(k)] > 0.0) worst_excess_[k].offer(j.excess[static_cast<Eigen::Index>(k)], s.t, leg);
    if (!j.speed_valid) ++singular_samples_;
    for (int k = 0; k < 3; ++k) {
      JointPeaks& p = legs_[i][static_cast<std::size_t>(k)];
      if (j.speed_valid) p.speed.offer(std::abs(j.qd[k]), s.t, leg);
      if (forces_) {
        p.torque.offer(std::abs(j.tau[k]), s.t, leg);
        if (j.speed_valid) p.power.offer(std::abs(j.tau[k] * j.qd[k]), s.t, leg);
      }
    }
  }
  samples_outside_ += any_outside;
  excursions_.insert(excursions_.end(), started.begin(), started.end());
  for (const JointLimitExcursion& e : started) events.push_back(e.to_json());
  return events;
}

ActuatorEnvelope ActuatorPeaks::envelope() const {
  ActuatorEnvelope e;
  e.forces = forces_;
  e.joints = joints_;
  e.peak_normal_force_N = normal_force_.value;
  e.max_friction_coefficient = friction_.value;
  for (std::size_t i = 0; i < kLegCount; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      e.peak_torque_Nm[k] = std::max(e.peak_torque_Nm[k], legs_[i][k].torque.value);
      e.peak_joint_speed_rad_s = std::max(e.peak_joint_speed_rad_s, legs_[i][k].speed.value);
      e.peak_power_W = std::max(e.peak_power_W, legs_[i][k].power.value);
    }
  e.limit_excursions = static_cast<int>(excursions_.size());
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
    for (LegId leg : kAllLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      feet[std::string(leg_name(leg))] = {{"peak_normal_force_N", leg_normal_force_[i].to_json()},
                                          {"max_friction_coefficient", leg_friction_[i].to_json()}};
    }
    j["feet"] = feet;
  }
  if (!joints_) return j;
  nlohmann::json legs = nlohmann::json::object(), envelope = nlohmann::json::object();
  for (std::size_t k = 0; k < 3; ++k) {
    JointPeaks all;
    for (LegId leg : kAllLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      if (!has_leg_[i]) continue;
      const JointPeaks& p = legs_[i][k];
      nlohmann::json pj{{"peak_abs_speed_rad_s", p.speed.to_json()}};
      if (forces_) {
        pj["peak_abs_torque_Nm"] = p.torque.to_json();
        pj["peak_abs_power_W"] = p.power.to_json();
      }
      legs[std::string(leg_name(leg))][kJointNames[k]] = pj;
      if (p.speed.seen) all.speed.offer(p.speed.value, p.speed.t, p.speed.leg);
      if (p.torque.seen) all.torque.offer(p.torque.value, p.torque.t, p.torque.leg);
      if (p.power.seen) all.power.offer(p.power.value, p.power.t, p.power.leg);
    }
    nlohmann::json aj{{"peak_abs_speed_rad_s", all.speed.to_json()}};
    if (forces_) {
      aj["peak_abs_torque_Nm"] = all.torque.to_json();
      aj["peak_abs_power_W"] = all.power.to_json();
    }
    envelope[kJointNames[k]] = aj;
  }
  j["joints"] = envelope;
  j["legs"] = legs;
  j["singular_samples"] = singular_samples_;
  nlohmann::json worst = nlohmann::json::object();
  for (std::size_t k = 0; k < 3; ++k) worst[kJointNames[k]] = worst_excess_[k].to_json();
  j["joint_limits"] = {{"inside", excursions_.empty()},
                       {"excursions", excursions_.size()},
                       {"samples_outside", samples_outside_},
                       {"first", excursions_.empty() ? nlohmann::json(nullptr) : excursions_.front().to_json()},
                       {"largest_excess_rad", worst}};
  return j;
}

}  // namespace crawlsim
