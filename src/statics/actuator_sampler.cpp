// SPDX-License-Identifier: MIT
#include "crawlsim/statics/actuator_sampler.hpp"

#include "crawlsim/core/format.hpp"
#include "crawlsim/statics/force_distribution.hpp"

#include <utility>

namespace crawlsim {

namespace {
std::string num(double v) {
  std::string s;
  append_g17(s, v);
  return s;
}
}  // namespace

ActuatorSampler::ActuatorSampler(const RobotModel& robot, const MotionSource& motion) : robot_(robot), motion_(motion) {
  for (LegId leg : kAllLegs) {
    const LegModel& m = robot.leg(leg);
    if (auto model = m.joint_model()) joints_[leg].emplace(std::move(model), m.pivot_B);
  }
}

ActuatorSample ActuatorSampler::sample(double t, const PerLeg<FootInput>& feet) const {
  ActuatorSample out;
  out.t = t;
  out.body = motion_.state_at(t);
  if (has_forces()) {
    std::vector<Eigen::Vector3d> rel;
    for (const FootInput& f : feet)
      if (f.contact) rel.push_back(f.p_W - out.body.com_W);
    const auto forces = ForceDistribution::distribute(rel, required_wrench(*robot_.body.mass_kg, out.body));
    std::size_t k = 0;
    for (LegId leg : kAllLegs)
      if (feet[leg].contact) out.legs[leg].force_W = forces[k++];
  }
  const Vec2 origin_W = motion_.pose_at(t).origin_W;
  for (LegId leg : kAllLegs) {
    const FootInput& f = feet[leg];
    LegSample& l = out.legs[leg];
    l.contact = f.contact;
    l.foot_W = f.p_W;
    if (!joints_[leg]) continue;
    const LegJoints& j = *joints_[leg];
    const Eigen::Vector3d v_rel_W = f.v_W - out.body.body_point_velocity_W(f.p_W);
    l.joints = j.solve(j.to_leg_frame(f.p_W, origin_W, out.body.yaw), j.rotate_to_leg(v_rel_W, out.body.yaw),
                       j.rotate_to_leg(l.force_W, out.body.yaw));
    l.kinematics = &j.leg();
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
    if (!joints_[leg]) continue;
    const std::string n(leg_name(leg));
    const int joints = joints_[leg]->leg().joint_count();
    const auto per_joint = [&](const char* column) {
      for (int k = 1; k <= joints; ++k) h += "," + n + column + std::to_string(k);
    };
    h += "," + n + "_z";
    per_joint("_q");
    per_joint("_qd");
    if (has_forces()) per_joint("_tau");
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
    const Eigen::Index n = j.q.size();
    for (Eigen::Index k = 0; k < n; ++k) row += "," + (j.reachable ? num(j.q[k]) : std::string());
    for (Eigen::Index k = 0; k < n; ++k) row += "," + (j.reachable && j.speed_valid ? num(j.qd[k]) : std::string());
    if (has_forces())
      for (Eigen::Index k = 0; k < n; ++k) row += "," + (j.reachable ? num(j.tau[k]) : std::string());
  }
  return row;
}

}  // namespace crawlsim
