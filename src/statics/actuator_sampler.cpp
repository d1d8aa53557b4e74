// SPDX-License-Identifier: MIT
#include "crawlsim/statics/actuator_sampler.hpp"

#include "crawlsim/core/format.hpp"
#include "crawlsim/statics/force_distribution.hpp"

namespace crawlsim {

namespace {
std::string num(double v) {
  std::string s;
  append_g17(s, v);
  return s;
}
}  // namespace

ActuatorSampler::ActuatorSampler(const RobotModel& robot, const MotionProfile& motion) : robot_(robot), motion_(motion) {
  for (LegId leg : kAllLegs) {
    const LegModel& m = robot.leg(leg);
    if (m.three_dof) joints_[static_cast<std::size_t>(index(leg))].emplace(*m.three_dof, m.pivot_B);
  }
}

ActuatorSample ActuatorSampler::sample(double t, const std::array<FootInput, kLegCount>& feet) const {
  ActuatorSample out;
  out.t = t;
  out.body = body_state(motion_, t, robot_.body.com_height_m);
  if (has_forces()) {
    std::vector<Eigen::Vector3d> rel;
    for (const FootInput& f : feet)
      if (f.contact) rel.push_back(f.p_W - out.body.com_W);
    const auto forces = ForceDistribution::distribute(rel, required_wrench(*robot_.body.mass_kg, out.body));
    std::size_t k = 0;
    for (std::size_t i = 0; i < kLegCount; ++i)
      if (feet[i].contact) out.legs[i].force_W = forces[k++];
  }
  const Vec2 origin_W = motion_.body_pose(motion_.path_length(t)).origin_W;
  for (std::size_t i = 0; i < kLegCount; ++i) {
    LegSample& l = out.legs[i];
    l.contact = feet[i].contact;
    l.foot_W = feet[i].p_W;
    if (!joints_[i]) continue;
    const LegJoints& j = *joints_[i];
    const Eigen::Vector3d v_rel_W = feet[i].v_W - out.body.body_point_velocity_W(feet[i].p_W);
    l.joints = j.solve(j.to_leg_frame(feet[i].p_W, origin_W, out.body.yaw), j.rotate_to_leg(v_rel_W, out.body.yaw),
                       j.rotate_to_leg(l.force_W, out.body.yaw));
  }
  return out;
}

std::string ActuatorSampler::csv_header() const {
  std::string h;
  if (has_forces())
    for (LegId leg : kAllLegs) {
      const std::string n(leg_name(leg));
      h += "," + n + "_fx," + n + "_fy," + n + "_fz";
    }
  for (LegId leg : kAllLegs) {
    if (!joints_[static_cast<std::size_t>(index(leg))]) continue;
    const std::string n(leg_name(leg));
    h += "," + n + "_z," + n + "_q1," + n + "_q2," + n + "_q3," + n + "_qd1," + n + "_qd2," + n + "_qd3";
    if (has_forces()) h += "," + n + "_tau1," + n + "_tau2," + n + "_tau3";
  }
  return h;
}

std::string ActuatorSampler::csv_fields(const ActuatorSample& s) const {
  std::string row;
  if (has_forces())
    for (const LegSample& l : s.legs) row += "," + num(l.force_W.x()) + "," + num(l.force_W.y()) + "," + num(l.force_W.z());
  for (const LegSample& l : s.legs) {
    if (!l.joints) continue;
    const JointState& j = *l.joints;
    row += "," + num(l.foot_W.z());
    for (int k = 0; k < 3; ++k) row += "," + (j.reachable ? num(j.q[k]) : std::string());
    for (int k = 0; k < 3; ++k) row += "," + (j.reachable && j.speed_valid ? num(j.qd[k]) : std::string());
    if (has_forces())
      for (int k = 0; k < 3; ++k) row += "," + (j.reachable ? num(j.tau[k]) : std::string());
  }
  return row;
}

}  // namespace crawlsim
