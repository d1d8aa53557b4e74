// SPDX-License-Identifier: MIT
#include "crawlsim/core/angle.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace crawlsim {

std::optional<double> parse_number(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return std::nullopt;  // no hex, inf, nan, spaces
  const std::string s(text);
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool has_degree_suffix(std::string_view text) { return text.size() > 3 && text.substr(text.size() - 3) == "deg"; }

std::optional<double> parse_angle(std::string_view text) {
  if (has_degree_suffix(text)) {
    auto deg = parse_number(text.substr(0, text.size() - 3));
    if (!deg) return std::nullopt;
    const double rad = *deg * kPi / 180.0;
    if (!std::isfinite(rad)) return std::nullopt;
    return rad;
  }
  return parse_number(text);
}

}  // namespace crawlsim
