// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace crawlsim {

enum class TableFormat { Text, Markdown };

/// @brief The actuator requirements table of one run (the outputs of the paper's Fig. 4
/// components 1 and 5): per leg and joint the peak |τ| [N·m], |q̇| [rad/s] and |τ·q̇| [W],
/// the envelope over legs, then the forces (peak normal force, friction coefficient needed,
/// negative normal forces) and whether the feet stayed inside the joint limits.
/// `actuators` is the `actuators` object of summary.json; `title` heads the table;
/// `joint_names` orders the joints (RobotModel::joint_names: the legs' LegKinematics), a leg
/// showing those it has.
std::string actuator_table(const nlohmann::json& actuators, const std::string& title, TableFormat format,
                           const std::vector<std::string>& joint_names);

}  // namespace crawlsim
