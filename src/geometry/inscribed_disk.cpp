// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/inscribed_disk.hpp"

#include <cmath>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {
/// A vertex that rounds to a point outside the disk is pulled in by this fraction of the radius
/// at a time.
constexpr double kPullInStep = 1e-12;
}  // namespace

template <class FT>
BasicConvexRegion<FT> inscribed_disk(const BasicPoint<FT>& centre, const FT& radius_squared, int n) {
  if (!(radius_squared > 0) || n < 3) return BasicConvexRegion<FT>();
  const double r = std::sqrt(settle(radius_squared, 20));
  std::vector<BasicPoint<FT>> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * kPi * k / n;
    double scale = 1.0 - 0x1p-18;
    for (;;) {
      const BasicVector<FT> d(FT(r * scale * std::cos(phi)), FT(r * scale * std::sin(phi)));
      if (d.squared_length() <= radius_squared) {
        pts.push_back(centre + d);
        break;
      }
      scale *= 1.0 - kPullInStep;
      if (scale < 0.999) scale *= 0.5;
    }
  }
  return BasicConvexRegion<FT>::from_convex_ccw_unchecked(pts);
}

template <class FT>
BasicConvexRegion<FT> clip_to_disk(const BasicConvexRegion<FT>& region, const BasicPoint<FT>& centre,
                                   const FT& radius_squared, int n) {
  if (region.empty() || !(radius_squared > 0)) return BasicConvexRegion<FT>();
  for (const BasicPoint<FT>& v : region.vertices())
    if ((v - centre).squared_length() > radius_squared) return region.intersected(inscribed_disk(centre, radius_squared, n));
  return region;
}

double inscribed_polygon_area_ratio(int n) { return n * std::sin(2.0 * kPi / n) / (2.0 * kPi); }

template BasicConvexRegion<exact::FT> inscribed_disk(const exact::Point&, const exact::FT&, int);
template BasicConvexRegion<filtered::FT> inscribed_disk(const filtered::Point&, const filtered::FT&, int);
template BasicConvexRegion<exact::FT> clip_to_disk(const BasicConvexRegion<exact::FT>&, const exact::Point&,
                                                   const exact::FT&, int);
template BasicConvexRegion<filtered::FT> clip_to_disk(const BasicConvexRegion<filtered::FT>&, const filtered::Point&,
                                                      const filtered::FT&, int);

}  // namespace crawlsim
