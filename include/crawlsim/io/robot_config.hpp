// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief A validated robot config (docs/configs.md, configs/schema/robot.schema.json) and
/// the document it came from (echoed into results).
struct RobotConfig {
  RobotModel model;
  nlohmann::json source;
  std::string file;
};

/// Parses and validates a robot document; every problem is a ConfigError naming `file` and
/// the JSON pointer of the bad value.
RobotConfig parse_robot(const nlohmann::json& doc, const std::string& file);
RobotConfig load_robot_file(const std::string& path);
/// The embedded default robot (configs/robots/dresscher2014.json, compiled in).
RobotConfig default_robot();
/// The embedded default robot's JSON text.
const char* embedded_default_robot_json();

}  // namespace crawlsim
