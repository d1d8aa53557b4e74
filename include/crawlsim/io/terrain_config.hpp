// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// @brief A validated terrain config (docs/configs.md "Terrain", configs/schema/terrain.schema.json)
/// and the document it came from.
struct TerrainConfig {
  Terrain terrain;
  nlohmann::json source;
  std::string file;
};

/// Parses and validates a terrain document; every problem is a ConfigError naming `file` and
/// the JSON pointer of the bad value.
TerrainConfig parse_terrain(const nlohmann::json& doc, const std::string& file);
TerrainConfig load_terrain_file(const std::string& path);
/// The document of a terrain made of random cells (what `crawlsim terrain` writes).
nlohmann::json cell_terrain_json(const CellField& cells, double clearance, const std::string& name);
/// The box the random cells keep free for a robot starting at the origin of W: the bounding box
/// of its reachable areas (frame B = W at t = 0), grown by one cell, its corners with their
/// rounding noise removed (tidy_decimal: the terrain file reads -0.8, not -0.7999999999999999).
std::array<Vec2, 2> start_clear_box(const RobotModel& robot, double cell);
/// Why cells of edge `cell` [m] cannot be used with this robot (more than
/// limits::kMaxTerrainCellsAcross across its reach), empty when they can.
std::string cell_size_problem(const RobotModel& robot, double cell);
/// ConfigError naming `file` when a foot of the robot's initial stance is on forbidden ground (for
/// a motion-frame initial condition also the stance turned to each of `start_directions` [rad]),
/// or when the terrain's cells are too small for the robot's reach (over limits::kMaxTerrainCellsAcross
/// cells across).
void check_terrain_for_robot(const Terrain& terrain, const RobotModel& robot, const std::string& file,
                             const std::vector<double>& start_directions = {});

}  // namespace crawlsim
