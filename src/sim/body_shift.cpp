// SPDX-License-Identifier: MIT
#include "crawlsim/sim/body_shift.hpp"

#include <cmath>
#include <utility>

#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

namespace {

using Region = BasicConvexRegion<exact::FT>;

/// The CoM positions that keep foot p_W in the leg's area: p_W + R·(com_B − a), a in the area
/// (a point reflection of the area: its vertex order stays counter-clockwise).
Region reach_of(const LegModel& leg, const Vec2& foot_W, const Vec2& com_B, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<exact::Point> v;
  for (const Vec2& a : leg.area.vertices_B()) {
    const Vec2 d = com_B - a;
    v.emplace_back(foot_W.x() + c * d.x() - s * d.y(), foot_W.y() + s * d.x() + c * d.y());
  }
  return Region::from_ccw_points(v);
}

}  // namespace

std::optional<Vec2> body_shift_target(const RobotModel& robot, const SimState& s, double yaw, LegId leg,
                                      double reach_margin_m, double support_margin_m) {
  std::vector<exact::Point> triangle;
  std::optional<Region> feasible;
  for (LegId j : kAllLegs) {
    if (!s.in_contact(j)) return std::nullopt;
    const Region r = reach_of(robot.leg(j), s.foot_W(j), robot.com_B, yaw).eroded(reach_margin_m);
    feasible = feasible ? feasible->intersected(r) : r;
    if (j != leg) triangle.emplace_back(s.foot_W(j).x(), s.foot_W(j).y());
  }
  const exact::FT twice_area = (triangle[1].x() - triangle[0].x()) * (triangle[2].y() - triangle[0].y()) -
                               (triangle[1].y() - triangle[0].y()) * (triangle[2].x() - triangle[0].x());
  if (twice_area < 0) std::swap(triangle[1], triangle[2]);
  const Region support = Region::from_ccw_points(triangle).eroded(support_margin_m);
  if (support.empty()) return std::nullopt;
  const Region target = feasible->intersected(support);
  if (target.empty()) return std::nullopt;
  const exact::Point c = target.vertex_mean();
  return Vec2(CGAL::to_double(c.x()), CGAL::to_double(c.y()));
}

}  // namespace crawlsim
