// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/polygon_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crawlsim {

double convex_inner_distance(const std::vector<Vec2>& ccw, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2 e = ccw[(i + 1) % ccw.size()] - a;
    best = std::min(best, (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / e.norm());
  }
  return best;
}

std::pair<double, double> convex_line_interval(const std::vector<Vec2>& ccw, const Vec2& p, const Vec2& u) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf;
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Vec2& a = ccw[i];
    const Vec2 e = ccw[(i + 1) % ccw.size()] - a;
    const Vec2 inward(-e.y(), e.x());
    const double k = inward.dot(u), g = inward.dot(p - a);
    if (std::abs(k) < 1e-300) {
      if (g < 0) return {inf, -inf};
      continue;
    }
    const double t = -g / k;
    if (k > 0) lo = std::max(lo, t);
    else hi = std::min(hi, t);
  }
  return {lo, hi};
}

}  // namespace crawlsim
