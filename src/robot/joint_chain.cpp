// SPDX-License-Identifier: MIT
#include "crawlsim/robot/joint_chain.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Joint positions, world axes and the foot, relative to the pivot, axes of B.
struct ChainPose {
  std::array<Eigen::Vector3d, 3> joint;
  std::array<Eigen::Vector3d, 3> axis;
  Eigen::Vector3d foot;
};

bool inside(const JointVector& q, const JointChainLeg& leg) {
  for (int k = 0; k < 3; ++k)
    if (!(q[k] >= leg.limits(k).x() && q[k] <= leg.limits(k).y())) return false;
  return true;
}

JointVector wrapped_towards_limits(JointVector q, const JointChainLeg& leg) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d lim = leg.limits(k);
    const double mid = 0.5 * (lim.x() + lim.y());
    q[k] = mid + std::remainder(q[k] - mid, 2.0 * kPi);
  }
  return q;
}

}  // namespace

namespace {
struct Fig2bReading {
  ThreeDofLegParams params;
  Eigen::Vector3d sign, offset;
};
std::optional<Fig2bReading> read_fig2b(const JointChainParams& chain, const JointChainLeg& leg);
}  // namespace

JointChainLeg::JointChainLeg(const JointChainParams& params) : p_(params) {
  for (std::size_t k = 0; k < 3; ++k) {
    names_.push_back(p_.joints[k].name);
    p_.joints[k].axis.normalize();
    origin_R_[k] = rpy_matrix(p_.joints[k].origin_rpy);
  }
  if (const auto r = read_fig2b(p_, *this)) fig2b_ = Fig2bMap{r->params, r->sign, r->offset};
}

std::optional<JointVector> JointChainLeg::fig2b_inverse(const Eigen::Vector3d& foot_L, bool inside_only) const {
  const ThreeDofLeg leg(fig2b_->params);
  const double m = fig2b_->params.mount_yaw, cm = std::cos(m), sm = std::sin(m);
  const Eigen::Vector3d in_leg(cm * foot_L.x() + sm * foot_L.y(), -sm * foot_L.x() + cm * foot_L.y(), foot_L.z());
  const auto q = inside_only ? leg.inverse(in_leg) : leg.inverse_ignoring_limits(in_leg);
  if (!q) return std::nullopt;
  JointVector out(3);
  for (int k = 0; k < 3; ++k) out[k] = ((*q)[k] - fig2b_->offset[k]) * fig2b_->sign[k];
  return out;
}

Eigen::Vector2d JointChainLeg::limits(int joint) const { return p_.joints[static_cast<std::size_t>(joint)].limits; }

namespace {
ChainPose pose(const JointChainParams& p, const std::array<Eigen::Matrix3d, 3>& origin_R, const JointVector& q) {
  ChainPose out;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < 3; ++k) {
    if (k > 0) t += R * p.joints[k].origin_xyz;
    R = R * origin_R[k];
    out.joint[k] = t;
    out.axis[k] = R * p.joints[k].axis;
    R = R * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(k)], p.joints[k].axis).toRotationMatrix();
  }
  out.foot = t + R * p.foot;
  return out;
}
}  // namespace

std::array<Eigen::Isometry3d, 3> JointChainLeg::joint_frames_B(const JointVector& q) const {
  std::array<Eigen::Isometry3d, 3> out;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < 3; ++k) {
    t.translate(p_.joints[k].origin_xyz);
    t.rotate(origin_R_[k]);
    t.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(k)], p_.joints[k].axis));
    out[k] = t;
  }
  return out;
}

Eigen::Vector3d JointChainLeg::forward(const JointVector& q) const { return pose(p_, origin_R_, q).foot; }

FootJacobian JointChainLeg::jacobian(const JointVector& q) const {
  const ChainPose c = pose(p_, origin_R_, q);
  FootJacobian j(3, 3);
  for (std::size_t k = 0; k < 3; ++k) j.col(static_cast<Eigen::Index>(k)) = c.axis[k].cross(c.foot - c.joint[k]);
  return j;
}

double JointChainLeg::reach_bound() const {
  return p_.joints[1].origin_xyz.norm() + p_.joints[2].origin_xyz.norm() + p_.foot.norm();
}

std::optional<JointVector> JointChainLeg::solve_from(const Eigen::Vector3d& foot_L, const JointVector& seed) const {
  JointVector q = seed;
  double lambda = 1e-9;
  ChainPose c = pose(p_, origin_R_, q);
  Eigen::Vector3d err = c.foot - foot_L;
  for (int it = 0; it < kChainIkIterations; ++it) {
    if (err.norm() <= kChainIkTolerance) return wrapped_towards_limits(q, *this);
    Eigen::Matrix3d J;
    for (std::size_t k = 0; k < 3; ++k) J.col(static_cast<Eigen::Index>(k)) = c.axis[k].cross(c.foot - c.joint[k]);
    const Eigen::Vector3d g = J.transpose() * err;
    if (!(g.norm() > 1e-15 * (1.0 + err.norm()))) break;
    const Eigen::Matrix3d A = J.transpose() * J + lambda * Eigen::Matrix3d::Identity();
    const JointVector next = q - A.ldlt().solve(g);
    const ChainPose nc = pose(p_, origin_R_, next);
    const Eigen::Vector3d next_err = nc.foot - foot_L;
    if (next_err.norm() < err.norm()) {
      const double gain = err.norm() - next_err.norm();
      q = next, c = nc, err = next_err;
      lambda = std::max(1e-12, lambda * 0.1);
      if (gain < 1e-9 * err.norm() && err.norm() > 1e-6) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e3) break;
    }
  }
  if (err.norm() <= kChainIkTolerance) return wrapped_towards_limits(q, *this);
  return std::nullopt;
}

std::optional<JointVector> JointChainLeg::inverse_from(const Eigen::Vector3d& foot_L, const JointVector& seed) const {
  auto q = solve_from(foot_L, seed);
  if (q && inside(*q, *this)) return q;
  return std::nullopt;
}

Eigen::Vector3d JointChainLeg::ground_foot_L(const Vec2& foot_B, double base_height_m) const {
  const Vec2 rel = foot_B - pivot_B();
  return Eigen::Vector3d(rel.x(), rel.y(), -(base_height_m + p_.joints[0].origin_xyz.z()));
}

std::vector<JointVector> JointChainLeg::solutions(const Eigen::Vector3d& foot_L, bool inside_only) const {
  std::vector<JointVector> found;
  const double fractions[3] = {1.0 / 6.0, 0.5, 5.0 / 6.0};
  for (double f0 : fractions)
    for (double f1 : fractions)
      for (double f2 : fractions) {
        JointVector seed(3);
        const double f[3] = {f0, f1, f2};
        for (int k = 0; k < 3; ++k) seed[k] = limits(k).x() + (limits(k).y() - limits(k).x()) * f[k];
        const auto q = solve_from(foot_L, seed);
        if (!q) continue;
        const JointVector& w = *q;
        if (inside_only && !inside(w, *this)) continue;
        const bool seen = std::any_of(found.begin(), found.end(), [&](const JointVector& o) {
          return (o - w).cwiseAbs().maxCoeff() < kChainBranchSeparation;
        });
        if (!seen) found.push_back(w);
      }
  std::sort(found.begin(), found.end(), [](const JointVector& a, const JointVector& b) {
    return std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(), b.data() + b.size());
  });
  return found;
}

std::optional<JointVector> JointChainLeg::inverse_quick(const Eigen::Vector3d& foot_L) const {
  for (int corner = 0; corner < 8; ++corner) {
    JointVector seed(3);
    for (int k = 0; k < 3; ++k) seed[k] = limits(k).x() + (limits(k).y() - limits(k).x()) * ((corner >> k) & 1 ? 0.75 : 0.25);
    if (auto q = inverse_from(foot_L, seed)) return q;
  }
  return std::nullopt;
}

std::vector<JointVector> JointChainLeg::inverse_all(const Eigen::Vector3d& foot_L) const { return solutions(foot_L, true); }

std::optional<JointVector> JointChainLeg::inverse(const Eigen::Vector3d& foot_L) const {
  if (fig2b_)
    if (auto q = fig2b_inverse(foot_L, true)) return q;
  JointVector mid(3);
  for (int k = 0; k < 3; ++k) mid[k] = 0.5 * (limits(k).x() + limits(k).y());
  if (auto q = inverse_from(foot_L, mid)) return q;
  const std::vector<JointVector> all = inverse_all(foot_L);
  if (all.empty()) return std::nullopt;
  const auto distance = [&](const JointVector& q) {
    double d = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d lim = limits(k);
      d += std::pow((q[k] - 0.5 * (lim.x() + lim.y())) / (lim.y() - lim.x()), 2);
    }
    return d;
  };
  return *std::min_element(all.begin(), all.end(),
                           [&](const JointVector& a, const JointVector& b) { return distance(a) < distance(b); });
}

std::optional<JointVector> JointChainLeg::inverse_ignoring_limits(const Eigen::Vector3d& foot_L) const {
  if (auto q = inverse(foot_L)) return q;
  if (fig2b_)
    if (auto q = fig2b_inverse(foot_L, false)) return q;
  const std::vector<JointVector> all = solutions(foot_L, false);
  if (all.empty()) return std::nullopt;
  return *std::min_element(all.begin(), all.end(), [&](const JointVector& a, const JointVector& b) {
    return limit_excess(a).squaredNorm() < limit_excess(b).squaredNorm();
  });
}

std::optional<ThreeDofLegParams> as_three_dof(const JointChainParams& chain) {
  const JointChainLeg leg(chain);
  if (const auto r = read_fig2b(chain, leg)) return r->params;
  return std::nullopt;
}

namespace {
std::optional<Fig2bReading> read_fig2b(const JointChainParams& chain, const JointChainLeg& leg) {
  const double tol = kChainLayoutTolerance;
  const ChainPose c = pose(chain, {Eigen::Matrix3d(rpy_matrix(chain.joints[0].origin_rpy)),
                                   rpy_matrix(chain.joints[1].origin_rpy), rpy_matrix(chain.joints[2].origin_rpy)},
                           JointVector::Zero(3));
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (std::abs(std::abs(c.axis[0].z()) - 1.0) > tol) return std::nullopt;
  const double s1 = c.axis[0].z() > 0 ? 1.0 : -1.0;
  if (std::abs(c.axis[1].z()) > tol || c.axis[1].cross(c.axis[2]).norm() > tol) return std::nullopt;
  if (std::abs(c.joint[1].z()) > tol) return std::nullopt;
  Eigen::Vector3d coxa = c.joint[1];
  Eigen::Vector3d m = coxa.norm() > tol ? Eigen::Vector3d(coxa / coxa.norm()) : Eigen::Vector3d(c.axis[1].cross(z));
  m.z() = 0.0;
  m.normalize();
  const Eigen::Vector3d n = z.cross(m);
  if (std::abs(c.axis[1].dot(n)) < 1.0 - tol) return std::nullopt;
  for (const Eigen::Vector3d& pt : {c.joint[1], c.joint[2], c.foot})
    if (std::abs(pt.dot(n)) > tol) return std::nullopt;
  const double s2 = c.axis[1].dot(n) > 0 ? 1.0 : -1.0;
  const double s3 = c.axis[2].dot(n) > 0 ? 1.0 : -1.0;
  const Eigen::Vector3d femur = c.joint[2] - c.joint[1], tibia = c.foot - c.joint[2];
  const double o2 = std::atan2(-femur.dot(z), femur.dot(m));
  const double o3 = std::atan2(-tibia.dot(z), tibia.dot(m)) - o2;
  const auto mapped = [](const Eigen::Vector2d& lim, double s, double off) {
    const double a = s * lim.x() + off, b = s * lim.y() + off;
    return Eigen::Vector2d(std::min(a, b), std::max(a, b));
  };
  ThreeDofLegParams p;
  p.coxa = coxa.norm();
  p.femur = femur.norm();
  p.tibia = tibia.norm();
  p.height = leg.pivot_height();
  p.mount_yaw = std::atan2(m.y(), m.x());
  p.hip_yaw_limits = mapped(chain.joints[0].limits, s1, 0.0);
  p.hip_pitch_limits = mapped(chain.joints[1].limits, s2, o2);
  p.knee_limits = mapped(chain.joints[2].limits, s3, o3);
  if (!(p.femur > 0.0) || !(p.tibia > 0.0)) return std::nullopt;
  const ThreeDofLeg fig2b(p);
  const double cm = std::cos(p.mount_yaw), sm = std::sin(p.mount_yaw);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d q(0.3 * std::sin(1.7 * k + 0.2), 0.5 * std::cos(2.3 * k), 0.4 * std::sin(0.9 * k + 1.0));
    const Eigen::Vector3d a = leg.forward(q);
    const Eigen::Vector3d b_L = fig2b.forward(Eigen::Vector3d(s1 * q[0], s2 * q[1] + o2, s3 * q[2] + o3));
    const Eigen::Vector3d b(cm * b_L.x() - sm * b_L.y(), sm * b_L.x() + cm * b_L.y(), b_L.z());
    if ((a - b).norm() > 1e-9) return std::nullopt;
  }
  return Fig2bReading{p, Eigen::Vector3d(s1, s2, s3), Eigen::Vector3d(0.0, o2, o3)};
}
}  // namespace

}  // namespace crawlsim
