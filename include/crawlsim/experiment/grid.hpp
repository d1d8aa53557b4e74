// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

/// @brief An inclusive grid FROM:TO:STEP; values are FROM + i·STEP (no accumulation), TO
/// included when it falls on the grid (within 1e-9·STEP).
struct Grid {
  double from = 0.0, to = 0.0, step = 1.0;  ///< in the grid's unit
  bool degrees = false;  ///< every part carried "deg" (or is 0)
  /// Decimal places the grid's values are rounded to: those of FROM's or STEP's spelling,
  /// whichever has more (-1: not rounded, a grid mixing deg and rad).
  int decimals = -1;
  /// A value in the grid's unit as a number [rad for angles]: deg·π/180 as parse_angle() does.
  double in_unit(double v) const { return degrees ? v * kPi / 180.0 : v; }
  /// FROM, then from + i·step rounded to `decimals` places (so 0.05:1.1:0.05 gives 0.15, not
  /// 0.15000000000000002: a grid value is the number its decimal spelling parses to, as in
  /// `simulate --speed 0.15` or `--crab-angle 15deg`), in_unit(). An angle grid drops a value
  /// whose direction repeats an earlier one modulo 360° (within 1e-9 rad).
  std::vector<double> values() const;
  /// Parses "FROM:TO:STEP" (each part may carry a "deg" suffix when `angles`) or a single value.
  /// At most limits::kMaxGridValues values; every angle must be within ±360° and STEP at most 360°.
  static Grid parse(const std::string& text, bool angles, const std::string& option);
  bool angles = false;
};

}  // namespace crawlsim
