// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "crawlsim/io/chain_config.hpp"
#include "crawlsim/robot/joint_chain.hpp"

namespace crawlsim {

/// @brief One leg found in a URDF: the chain of its three revolute joints from the base to the
/// foot link (fixed joints folded in; each joint's `link` holds every link it moves up to the
/// next joint, off-chain links such as rotors included, at their zero angles).
struct UrdfLeg {
  std::string foot_link;
  ChainConfig chain;  ///< base_height left at its default: the import sets it
};

/// @brief The structure of a URDF as a crawlsim robot sees it (the base is the base link with
/// every link fixed to it; B is its frame): the legs, in the order of their feet (`--feet`, else
/// the base's links and joints by name), and the body's own mass properties in B (links on no
/// leg's chain folded in).
struct UrdfStructure {
  std::string robot_name;
  std::string base_link;
  std::vector<UrdfLeg> legs;
  LinkInertial body;
  std::vector<std::string> ignored_links;  ///< links off the legs' chains (rotors, sensors)
};

/// Parses a URDF with urdfdom and finds the four legs: chains from the base through exactly three
/// revolute joints to a foot link, the feet named by `feet` (link names) or else the deepest link
/// of each chain from the base. ConfigError naming `file` and the joint or link at fault.
UrdfStructure read_urdf_structure(const std::string& xml, const std::string& file,
                                  const std::optional<std::vector<std::string>>& feet);

/// The largest URDF file read [bytes].
inline constexpr std::size_t kMaxUrdfBytes = 16u << 20;

}  // namespace crawlsim
