// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/robot/chain_reach.hpp"

namespace crawlsim {

/// @brief Options of `crawlsim robot --from-urdf` (docs/configs.md, "Robots from URDF").
struct UrdfImportOptions {
  double height_m = 0.0;                           ///< --height: the base link's origin above flat ground [m]
  std::optional<std::vector<std::string>> feet;    ///< --feet: the four foot links
  std::optional<Eigen::Vector2d> height_range_m;   ///< --height-range: areas hold at every base height in it [m]
  std::optional<Vec2> com_offset_m;                ///< --com-offset: initial_stance.com_offset [m]
  double foot_speed = 5.0;                         ///< transfer.foot_speed [m/s]
  double clearance = 0.1;                          ///< transfer.clearance [m]
  ChainAreaParams area;                            ///< the area derivation's settings
};

/// @brief A URDF imported as a crawlsim robot config: the document (it loads with parse_robot)
/// and, per leg, its area's evidence.
struct UrdfImport {
  nlohmann::json robot;
  PerLeg<ChainArea> areas;
  PerLeg<std::string> foot_links;
  std::vector<std::string> ignored_links;
};

/// A hip closer than this fraction of the hips' spread to their mean x (or y) is on a centre line:
/// refused, so that a nudge cannot turn a front leg into a rear one.
inline constexpr double kHipSideTolerance = 1e-6;

/// Reads `path` and imports it; ConfigError naming the file and the joint, link or option at
/// fault (the legs: three revolute joints each, four of them, one per hip quadrant; the height:
/// every leg reaches the ground inside its limits).
UrdfImport import_urdf_file(const std::string& path, const UrdfImportOptions& options);
UrdfImport import_urdf_text(const std::string& xml, const std::string& file, const UrdfImportOptions& options);

/// The shared name of the legs' k-th joints: the longest common suffix of their URDF names after
/// a separator (`_`, `-`, `.`, `/`), else "joint1" … "joint3".
std::array<std::string, 3> role_names(const std::vector<std::array<std::string, 3>>& urdf_names);

}  // namespace crawlsim
