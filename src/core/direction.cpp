// SPDX-License-Identifier: MIT
#include "crawlsim/core/direction.hpp"

#include <cmath>
#include <optional>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {
constexpr double kMicro = 1e6;
constexpr double kTurnMicro = 360.0 * kMicro;

std::optional<double> micro_degrees(double a) {
  const double deg = a * 180.0 / kPi;
  if (!(std::abs(deg) < kDegreeRecoveryLimit)) return std::nullopt;
  const double micro = std::nearbyint(deg * kMicro);
  if ((micro / kMicro) * kPi / 180.0 != a) return std::nullopt;
  return micro;
}

Vec2 octant_direction(double micro) {
  const double r = std::remainder(micro, kTurnMicro);
  const double m = std::abs(r);
  const bool back = m > kTurnMicro / 4.0;
  const double q = back ? 0.5 * kTurnMicro - m : m;
  const bool steep = q > kTurnMicro / 8.0;
  const double o = steep ? kTurnMicro / 4.0 - q : q;
  const double rad = (o / kMicro) * kPi / 180.0;
  const double c0 = o == 0.0 ? 1.0 : std::cos(rad);
  const double s0 = o == 0.0 ? 0.0 : o == kTurnMicro / 8.0 ? c0 : std::sin(rad);
  const double c = steep ? s0 : c0, s = steep ? c0 : s0;
  return Vec2(back ? -c : c, (r < 0.0 ? -s : s) + 0.0);
}
}  // namespace

double canonical_angle(double a) {
  if (const auto micro = micro_degrees(a)) {
    const double r = std::remainder(*micro, kTurnMicro);
    return ((r == -0.5 * kTurnMicro ? 0.5 * kTurnMicro : r) / kMicro) * kPi / 180.0;
  }
  const double r = std::remainder(a, 2.0 * kPi);
  return r <= -kPi ? r + 2.0 * kPi : r;
}

Vec2 unit_direction(double a) {
  if (const auto micro = micro_degrees(a)) return octant_direction(*micro);
  return yaw_direction(a);
}

}  // namespace crawlsim
