// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json.hpp>

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/robot/joint_chain.hpp"

namespace crawlsim {

/// @brief A leg's `kinematics` of type "chain" in the robot config (docs/configs.md): reader and
/// writer side by side. Each joint: `name` (the leg's role for the joint, shared by the legs:
/// actuator columns), optional `source` (the URDF joint), `origin` [m], `rpy` [rad], `axis`,
/// `limits` [rad], optional `link` {`mass` [kg], `com` [m], `inertia` [ixx, ixy, ixz, iyy,
/// iyz, izz] kg·m²}; then `foot` [m] in joint 3's frame and `base_height` [m].
struct ChainConfig {
  JointChainParams chain;
  std::array<std::string, 3> sources;  ///< the URDF joints' names, when recorded
};

/// Reads and validates `kinematics` (ConfigError naming the JSON pointer).
ChainConfig read_chain_config(const JsonNode& node);
nlohmann::json chain_config_json(const ChainConfig& config);

/// A leg's `pivot` must lie within this [m] of its chain's joint-1 origin (x, y).
inline constexpr double kPivotMatchTolerance = 1e-9;

}  // namespace crawlsim
