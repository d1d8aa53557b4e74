// SPDX-License-Identifier: MIT
#include "crawlsim/robot/reachable_area.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crawlsim/geometry/convex_region.hpp"
#include "crawlsim/geometry/polygon_measure.hpp"

namespace crawlsim {

namespace {
/// A point farther than this [m] inside or outside the boundary is decided in doubles (their
/// inner distance rounds far below it); nearer ones in exact arithmetic.
constexpr double kCertainInnerDistance = 1e-12;

double signed_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}
}  // namespace

ReachableArea::ReachableArea(std::vector<Vec2> vertices_B) : vertices_B_(std::move(vertices_B)) {
  if (signed_area(vertices_B_) < 0.0) std::reverse(vertices_B_.begin(), vertices_B_.end());
}

Vec2 ReachableArea::centroid_B() const {
  Vec2 origin(0.0, 0.0);
  for (const Vec2& v : vertices_B_) origin += v / static_cast<double>(vertices_B_.size());
  double twice_area = 0.0;
  Vec2 c(0.0, 0.0);
  for (std::size_t i = 0; i < vertices_B_.size(); ++i) {
    const Vec2 p = vertices_B_[i] - origin;
    const Vec2 q = vertices_B_[(i + 1) % vertices_B_.size()] - origin;
    const double cross = p.x() * q.y() - q.x() * p.y();
    twice_area += cross;
    c += (p + q) * cross;
  }
  return origin + c / (3.0 * twice_area);
}

double ReachableArea::area() const { return signed_area(vertices_B_); }

double ReachableArea::max_along(const Vec2& d) const {
  double m = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : vertices_B_) m = std::max(m, v.dot(d));
  return m;
}

double ReachableArea::min_along(const Vec2& d) const {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec2& v : vertices_B_) m = std::min(m, v.dot(d));
  return m;
}

double ReachableArea::extent_along(const Vec2& d) const { return max_along(d) - min_along(d); }

bool ReachableArea::contains_B(const Vec2& p_B) const {
  const double d = inner_distance_B(p_B);
  if (d > kCertainInnerDistance) return true;
  if (d < -kCertainInnerDistance) return false;
  std::vector<exact::Point> pts;
  for (const Vec2& v : vertices_B_) pts.push_back(exact::to_exact(v));
  return ConvexRegion::from_ccw_points(pts).contains(exact::to_exact(p_B));
}

double ReachableArea::inner_distance_B(const Vec2& p) const { return convex_inner_distance(vertices_B_, p); }

}  // namespace crawlsim
