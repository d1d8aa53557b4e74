// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/support_pattern.hpp"

#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <limits>

namespace crawlsim {

ConvexRegion support_pattern(const std::vector<Vec2>& feet_W, double safety_margin) {
  std::vector<exact::Point> pts;
  pts.reserve(feet_W.size());
  for (const Vec2& f : feet_W) pts.push_back(exact::to_exact(f));
  std::vector<exact::Point> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull), exact::Kernel());
  return ConvexRegion::from_ccw_points(hull).eroded(safety_margin);
}

std::optional<std::pair<exact::Line, exact::Line>> lift_wedge(const exact::Point& c, const exact::Point& a,
                                                              const exact::Point& b) {
  const exact::Vector u = c - a;
  const exact::Vector w = c - b;
  const auto turn = CGAL::orientation(u, w);
  if (turn == CGAL::COLLINEAR) return std::nullopt;
  if (turn == CGAL::LEFT_TURN) return std::make_pair(exact::Line(c, u), exact::Line(c, -w));
  return std::make_pair(exact::Line(c, w), exact::Line(c, -u));
}

double signed_inner_distance(const ConvexRegion& region, const Vec2& p) {
  if (region.empty()) return -std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const exact::Line& l : region.edge_lines()) {
    const double a = exact::to_double(l.a()), b = exact::to_double(l.b()), c = exact::to_double(l.c());
    best = std::min(best, (a * p.x() + b * p.y() + c) / std::hypot(a, b));
  }
  return best;
}

}  // namespace crawlsim
