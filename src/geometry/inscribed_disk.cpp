// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/inscribed_disk.hpp"

#include <cmath>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

ConvexRegion inscribed_disk(const exact::Point& centre, const exact::FT& radius_squared, int n) {
  if (!(radius_squared > 0) || n < 3) return ConvexRegion();
  const double r = std::sqrt(exact::to_double(radius_squared));
  std::vector<exact::Point> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * kPi * k / n;
    double scale = 1.0;
    for (;;) {
      const exact::Vector d(r * scale * std::cos(phi), r * scale * std::sin(phi));
      if (d.squared_length() <= radius_squared) {
        pts.push_back(centre + d);
        break;
      }
      scale *= 1.0 - 1e-12;
      if (scale < 0.999) scale *= 0.5;
    }
  }
  return ConvexRegion::from_convex_ccw_unchecked(pts);
}

ConvexRegion clip_to_disk(const ConvexRegion& region, const exact::Point& centre, const exact::FT& radius_squared,
                          int n) {
  if (region.empty() || !(radius_squared > 0)) return ConvexRegion();
  bool inside = true;
  for (const exact::Point& v : region.vertices()) {
    if ((v - centre).squared_length() > radius_squared) {
      inside = false;
      break;
    }
  }
  if (inside) return region;
  return region.intersected(inscribed_disk(centre, radius_squared, n));
}

double inscribed_polygon_area_ratio(int n) { return n * std::sin(2.0 * kPi / n) / (2.0 * kPi); }

}  // namespace crawlsim
