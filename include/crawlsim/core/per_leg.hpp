// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief One value per leg, indexed by LegId (no integer casts at the call site) and iterated
/// in the order of kAllLegs. Converts to and from the std::array the gait and sim layers use.
template <typename T>
class PerLeg {
 public:
  PerLeg() = default;
  PerLeg(const std::array<T, kLegCount>& values) : values_(values) {}  // NOLINT: implicit on purpose

  T& operator[](LegId leg) { return values_[static_cast<std::size_t>(index(leg))]; }
  const T& operator[](LegId leg) const { return values_[static_cast<std::size_t>(index(leg))]; }

  static constexpr std::size_t size() { return kLegCount; }
  auto begin() { return values_.begin(); }
  auto end() { return values_.end(); }
  auto begin() const { return values_.begin(); }
  auto end() const { return values_.end(); }

  const std::array<T, kLegCount>& array() const { return values_; }

 private:
  std::array<T, kLegCount> values_{};
};

}  // namespace crawlsim
