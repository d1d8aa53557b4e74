// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

namespace crawlsim {

inline constexpr double kPi = 3.14159265358979323846;

/// Whether the text ends in the degree suffix "deg" after at least one character.
bool has_degree_suffix(std::string_view text);

/// @brief Parses an angle written in radians ("0.785") or degrees with a suffix ("45deg").
/// @return the angle [rad], or nothing when the text is not an angle.
std::optional<double> parse_angle(std::string_view text);

/// Parses a plain finite decimal number ("0.3", "-2e-3"), rounded to the nearest double — a
/// subnormal one ("1e-310") too, and one below them to ±0 ("1e-400"); nothing when the text is
/// not one (hexadecimal, inf, nan and spaces included) or it overflows ("1e309").
std::optional<double> parse_number(std::string_view text);

}  // namespace crawlsim
