// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>

#include "crawlsim/statics/body_wrench.hpp"

namespace crawlsim {

/// The smallest foot force component [relative to the body force |F|] the split resolves: the
/// pseudo-inverse leaves ~1e-15·|F| of rounding in components whose true value is 0 (the
/// horizontal forces of a straight walk, ~1e-14 N of a 50 N load), which would read as a friction
/// demand of 1e-15..1e-14 and as hip-yaw torques; a component below 1e-12·|F| is zero, three
/// orders above that rounding and far below any force the wrench asks for.
inline constexpr double kForceResolution = 1e-12;

/// @brief Fig. 4, component 1 ("generalised inverse Jacobian relations"): the body wrench
/// translated to leg forces. With stance feet at r_i = p_i − c (W, [m]) the grasp matrix
/// G = [I … I; [r_1]× … [r_k]×] (6 × 3k) maps the ground reaction forces f_i [N] (acting on
/// the feet, W) to the wrench about the CoM; f = G⁺ w with G⁺ the Moore–Penrose inverse:
/// with three feet the unique statically determinate forces, with four the minimum-norm
/// split (docs/model.md). Feet on one line leave G rank-deficient; G⁺ then gives the
/// least-squares wrench.
class ForceDistribution {
 public:
  static Eigen::MatrixXd grasp_matrix(const std::vector<Eigen::Vector3d>& feet_rel_W);
  /// Ground reaction force on each foot [N], W, in the order of `feet_rel_W`; components below
  /// kForceResolution·|F| are 0.
  static std::vector<Eigen::Vector3d> distribute(const std::vector<Eigen::Vector3d>& feet_rel_W, const Wrench& w);
};

}  // namespace crawlsim
