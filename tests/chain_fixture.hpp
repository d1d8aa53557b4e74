// SPDX-License-Identifier: MIT
// Three-revolute-joint legs of three layouts for the chain tests.
#pragma once

#include <cmath>

#include "crawlsim/robot/joint_chain.hpp"

namespace crawlsim::test {

/// The Fig. 2b leg of three-dof-leg.json's LF as a chain: hip yaw about z at (0.5, 0.25) pointing
/// +y, coxa 0.05, femur 0.30, tibia 0.35, hip pitch and knee about the leg's horizontal normal.
inline JointChainParams fig2b_chain(double mount_yaw = 0.5 * M_PI) {
  JointChainParams c;
  c.base_height = 0.30;
  c.joints[0] = {"hip_yaw", {0.5, 0.25, 0.0}, {0.0, 0.0, mount_yaw}, {0.0, 0.0, 1.0}, {-0.6, 0.6}, {}};
  c.joints[1] = {"hip_pitch", {0.05, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-0.5, 1.2}, {}};
  c.joints[2] = {"knee", {0.30, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 2.4}, {}};
  c.foot = {0.35, 0.0, 0.0};
  return c;
}

/// A mammal-style leg: hip abduction about x at (0.3, 0.1), thigh and knee about y, legs hanging
/// down at zero angle (thigh 0.25, calf 0.25), base 0.40 above the ground.
inline JointChainParams mammal_chain() {
  JointChainParams c;
  c.base_height = 0.40;
  c.joints[0] = {"abduct", {0.3, 0.1, 0.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {-0.6, 0.6}, {}};
  c.joints[1] = {"thigh", {0.0, 0.08, 0.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-1.5, 1.5}, {}};
  c.joints[2] = {"knee", {0.0, 0.0, -0.25}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-2.6, -0.4}, {}};
  c.foot = {0.0, 0.0, -0.25};
  return c;
}

/// A skewed leg: tilted axes and rotated joint frames, nothing parallel.
inline JointChainParams skewed_chain() {
  JointChainParams c;
  c.base_height = 0.35;
  c.joints[0] = {"a", {-0.2, -0.15, 0.02}, {0.1, -0.2, -2.0}, Eigen::Vector3d(0.2, 0.1, 1.0).normalized(), {-0.8, 0.7}, {}};
  c.joints[1] = {"b", {0.06, 0.01, -0.02}, {0.3, 0.0, 0.2}, Eigen::Vector3d(0.1, 1.0, 0.2).normalized(), {-1.2, 1.4}, {}};
  c.joints[2] = {"c", {0.28, 0.0, 0.03}, {0.0, 0.15, 0.0}, Eigen::Vector3d(0.0, 1.0, -0.1).normalized(), {0.1, 2.3}, {}};
  c.foot = {0.33, 0.02, 0.0};
  return c;
}

}  // namespace crawlsim::test
