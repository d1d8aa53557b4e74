// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_params.hpp"

namespace crawlsim {

/// Parses a gait document (docs/configs.md); ConfigError on bad input.
GaitParams parse_gait(const nlohmann::json& doc, const std::string& file);
GaitParams load_gait_file(const std::string& path);
nlohmann::json gait_to_json(const GaitParams& g);

}  // namespace crawlsim
