// SPDX-License-Identifier: MIT
#include "crawlsim/robot/eroded_reach.hpp"

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

RobotModel with_eroded_reach(const RobotModel& robot, double margin_m) {
  if (margin_m <= 0.0) return robot;
  RobotModel out = robot;
  for (LegModel& leg : out.legs) {
    std::vector<exact::Point> v;
    for (const Vec2& p : leg.area.vertices_B()) v.emplace_back(p.x(), p.y());
    const BasicConvexRegion<exact::FT> inner = BasicConvexRegion<exact::FT>::from_ccw_points(v).eroded(margin_m);
    std::vector<Vec2> kept;
    for (const exact::Point& p : inner.vertices()) {
      const Vec2 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      if (kept.empty() || q != kept.back()) kept.push_back(q);
    }
    if (kept.size() < 3 || !(ReachableArea(kept).area() > 0.0))
      throw UsageError("the prediction margin " + format_double(margin_m, "%.3g") + " m leaves leg " +
                       std::string(leg_name(leg.id)) + " no reachable area to plan with (lower controller.max_acceleration)");
    leg.area = ReachableArea(std::move(kept));
  }
  return out;
}

}  // namespace crawlsim
