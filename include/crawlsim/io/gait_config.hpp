// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Gait files (docs/configs.md) read into GaitParams and written back as JSON.

#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/gait/gait_params.hpp"

namespace crawlsim {

/// Parses a gait document (docs/configs.md); ConfigError on bad input.
GaitParams parse_gait(const nlohmann::json& doc, const std::string& file);
GaitParams load_gait_file(const std::string& path);
/// The gait as JSON. `resolved`: for a single run of g.mode, also the settings left to the mode's
/// default (next_lift_fraction), so the document says what was used; unresolved (a sweep's
/// settings, shared by every gait) leaves them out.
nlohmann::json gait_to_json(const GaitParams& g, bool resolved = false);

}  // namespace crawlsim
