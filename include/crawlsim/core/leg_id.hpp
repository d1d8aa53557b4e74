// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace crawlsim {

/// A 2-D vector in the x–y plane of some frame; the frame is in the variable name (`foot_W`).
using Vec2 = Eigen::Vector2d;

/// @brief The four legs, in the order the configs list them (paper Fig. 2a numbering).
enum class LegId : int { LF = 0, RF = 1, RR = 2, LR = 3 };

inline constexpr int kLegCount = 4;
inline constexpr std::array<LegId, kLegCount> kAllLegs{LegId::LF, LegId::RF, LegId::RR, LegId::LR};

inline constexpr int index(LegId leg) { return static_cast<int>(leg); }
std::string_view leg_name(LegId leg);
std::optional<LegId> parse_leg(std::string_view name);

}  // namespace crawlsim
