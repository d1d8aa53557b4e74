// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The report's own sections: robot, provenance, actuator requirements, files.

#include <string>
#include <vector>

#include "crawlsim/report/report_data.hpp"
#include "crawlsim/report/report_results.hpp"

namespace crawlsim {

/// robot.svg (added to `files`) from the first sweep's robot and starts, and the Markdown that
/// shows it and says how the starts were drawn; "" when no sweep has a spec file.
std::string robot_section(const std::string& dir, ReportFiles& files);
/// "## Provenance": version, command line, wall time and kernel of the executions that wrote DIR.
std::string provenance_section(const std::string& dir);
/// "## Actuator requirements — MOTION": per gait, the largest actuator peaks over the fastest
/// successful run of every curve; "" when the sweep carries none.
std::string actuator_section(const std::string& motion, const std::vector<MaxVelocityRow>& rows);
/// "## Files": links to the figures about to be written (`files`) and the result files in DIR.
std::string files_section(const std::string& dir, const ReportFiles& files);

}  // namespace crawlsim
