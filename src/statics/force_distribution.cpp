// SPDX-License-Identifier: MIT
#include "crawlsim/statics/force_distribution.hpp"

#include <cmath>

#include <Eigen/QR>

namespace crawlsim {

Eigen::MatrixXd ForceDistribution::grasp_matrix(const std::vector<Eigen::Vector3d>& feet_rel_W) {
  const Eigen::Index k = static_cast<Eigen::Index>(feet_rel_W.size());
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(6, 3 * k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Vector3d& r = feet_rel_W[static_cast<std::size_t>(i)];
    g.block<3, 3>(0, 3 * i).setIdentity();
    g.block<3, 3>(3, 3 * i) << 0.0, -r.z(), r.y(),
                                r.z(), 0.0, -r.x(),
                                -r.y(), r.x(), 0.0;
  }
  return g;
}

std::vector<Eigen::Vector3d> ForceDistribution::distribute(const std::vector<Eigen::Vector3d>& feet_rel_W, const Wrench& w) {
  std::vector<Eigen::Vector3d> out;
  if (feet_rel_W.empty()) return out;
  const Eigen::MatrixXd g = grasp_matrix(feet_rel_W);
  Eigen::VectorXd f = g.completeOrthogonalDecomposition().solve(w);
  const double resolution = kForceResolution * w.head<3>().norm();
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (std::abs(f[i]) < resolution) f[i] = 0.0;
  for (std::size_t i = 0; i < feet_rel_W.size(); ++i) out.emplace_back(f.segment<3>(3 * static_cast<Eigen::Index>(i)));
  return out;
}

}  // namespace crawlsim
