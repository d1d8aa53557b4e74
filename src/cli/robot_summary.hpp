// SPDX-License-Identifier: MIT
// `crawlsim robot`'s text: a robot's summary, an import's evidence, the areas' check.
#pragma once

#include <string>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_import.hpp"
#include "crawlsim/robot/area_check.hpp"

namespace crawlsim::cli {

/// Legs (pivot, area, kinematics), body, V_max of eq. (4); with `import`, its feet and evidence.
std::string robot_summary_text(const RobotConfig& robot, const UrdfImport* import);
std::string format_robot_check(const RobotCheck& check);

}  // namespace crawlsim::cli
