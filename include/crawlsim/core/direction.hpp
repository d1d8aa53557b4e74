// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Directions from angles: exact axis vectors, degree spellings recognised, yaw rotations.

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// Angles within this of a quarter turn are that quarter turn exactly [rad] (docs/model.md).
inline constexpr double kAxisSnap = 1e-12;
/// Angles typed in degrees are recognised up to this many degrees (docs/model.md).
inline constexpr double kDegreeRecoveryLimit = 1e6;
/// (cos a, sin a), exactly an axis vector for angles within kAxisSnap of a multiple of π/2, so
/// that a motion along an axis is parallel to the areas' axis-aligned edges exactly.
/// An angle that is the double of a degree value D with at most six decimals (D·π/180, as
/// "Ddeg" parses) is computed from D reduced exactly to the first octant: the same direction
/// spelled differently (350deg, −10deg) gives the same vector to the last bit, and mirror
/// images about the axes and diagonals (α, −α, 180° − α, 90° − α) give mirrored vectors exactly.
Vec2 unit_direction(double a);
/// The angle of the same direction in (−π, π] [rad]: for an angle typed in degrees (as
/// unit_direction recognises it) the degree value reduced exactly, so `-270deg` and `90deg`
/// give the same double; otherwise std::remainder(a, 2π).
double canonical_angle(double a);

/// A yaw rotation (cos a, sin a), exactly an axis vector within kAxisSnap of a quarter turn
/// (yaws are path lengths over radii, never typed in degrees).
inline Vec2 yaw_direction(double a) {
  const double quarter = std::nearbyint(a / (0.5 * kPi));
  if (std::abs(a - quarter * 0.5 * kPi) < kAxisSnap) {
    switch (((static_cast<long>(quarter) % 4) + 4) % 4) {
      case 0: return Vec2(1.0, 0.0);
      case 1: return Vec2(0.0, 1.0);
      case 2: return Vec2(-1.0, 0.0);
      default: return Vec2(0.0, -1.0);
    }
  }
  return Vec2(std::cos(a), std::sin(a));
}

}  // namespace crawlsim
