// SPDX-License-Identifier: MIT
#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

std::string_view leg_name(LegId leg) {
  static constexpr std::array<std::string_view, kLegCount> names{"LF", "RF", "RR", "LR"};
  return names[static_cast<std::size_t>(index(leg))];
}

std::optional<LegId> parse_leg(std::string_view name) {
  for (LegId leg : kAllLegs)
    if (leg_name(leg) == name) return leg;
  return std::nullopt;
}

}  // namespace crawlsim
