// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Motion files (docs/configs.md) read into a MotionSpec and written back as JSON.

#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// Parses a motion document (docs/configs.md); ConfigError on bad input.
MotionSpec parse_motion(const nlohmann::json& doc, const std::string& file);
MotionSpec load_motion_file(const std::string& path);
nlohmann::json motion_to_json(const MotionSpec& m);

}  // namespace crawlsim
