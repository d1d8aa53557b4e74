// SPDX-License-Identifier: MIT
#include "crawlsim/sim/guard_outlook.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/tolerances.hpp"

namespace crawlsim {

double TravelBound::going_on(double dt) const {
  dt = std::max(0.0, dt);
  if (speed >= cap || accel <= 0.0) return lead + speed * dt;
  const double ramp = (cap - speed) / accel;
  if (dt <= ramp) return lead + speed * dt + 0.5 * accel * dt * dt;
  return lead + speed * ramp + 0.5 * accel * ramp * ramp + cap * (dt - ramp);
}

double TravelBound::braking_after(double first, double dt) const {
  const double head = std::min(std::max(0.0, dt), first);
  const double v1 = std::min(std::max(speed, cap), speed + accel * head);
  const double after = std::max(0.0, dt - head);
  const double stop = v1 * v1 / (2.0 * braking) + 2.0 * v1 * period;
  return going_on(head) + std::min(stop, v1 * after) + kGuardMargin;
}

double TravelBound::stopping_distance() const {
  return braking_after(0.0, std::numeric_limits<double>::infinity());
}

std::string Shortfall::what() const {
  const std::string r = " (" + format_double(room, "%.3f") + " m)";
  const std::string n = " (" + format_double(need, "%.3f") + " m)";
  if (kind == Kind::Landing) return "the KM of the foot in the air where it lands" + r + " is within the stopping distance" + n;
  if (kind == Kind::Support) return "the CoM's room in the support triangle" + r + " is within its travel" + n + " before the leg in the air lands";
  return "the KM of " + std::string(leg_name(*leg)) + r + " is within the stopping distance" + n;
}

std::optional<std::pair<double, double>> ray_inside(const std::vector<Vec2>& ccw, const Vec2& p, const Vec2& u,
                                                    double margin) {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2 e = ccw[(i + 1) % ccw.size()] - a;
    const double len = e.norm();
    if (len == 0.0) return std::nullopt;
    const Vec2 n(-e.y() / len, e.x() / len);
    const double g = n.dot(p - a) - margin, k = n.dot(u);
    if (k == 0.0) {
      if (g < 0.0) return std::nullopt;
    } else if (k > 0.0) {
      lo = std::max(lo, -g / k);
    } else {
      hi = std::min(hi, -g / k);
    }
  }
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace crawlsim
