// SPDX-License-Identifier: MIT
#include "crawlsim/robot/area_check.hpp"

#include <cmath>

#include "crawlsim/robot/chain_reach.hpp"
#include "crawlsim/robot/joint_chain.hpp"

namespace crawlsim {

namespace {

std::vector<Vec2> grid_points(const ReachableArea& area, double step) {
  const std::vector<Vec2>& v = area.vertices_B();
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  double x0 = v[0].x(), x1 = x0, y0 = v[0].y(), y1 = y0;
  for (const Vec2& p : v) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  for (double x = x0 + 0.5 * step; x < x1; x += step)
    for (double y = y0 + 0.5 * step; y < y1; y += step)
      if (area.inner_distance_B(Vec2(x, y)) >= 0.0) pts.emplace_back(x, y);
  return pts;
}

}  // namespace

RobotCheck check_robot_areas(const RobotModel& robot, double step_m) {
  RobotCheck out;
  for (const LegModel& leg : robot.legs) {
    const auto model = leg.joint_model();
    if (!model) continue;
    out.has_kinematics[leg.id] = true;
    if (const auto* chain = dynamic_cast<const JointChainLeg*>(model.get())) {
      const AreaCheck c = check_chain_area(*chain, leg.area.vertices_B(), {chain->params().base_height}, step_m, leg.area.centroid_B());
      out.checked[leg.id] = c.checked;
      out.unreachable_B[leg.id] = c.unreachable_B;
    } else {
      const double m = model->mount_yaw(), cm = std::cos(m), sm = std::sin(m);
      for (const Vec2& p : grid_points(leg.area, step_m)) {
        ++out.checked[leg.id];
        const Vec2 rel = p - leg.pivot_B;
        if (!reaches(*model, Eigen::Vector3d(cm * rel.x() + sm * rel.y(), -sm * rel.x() + cm * rel.y(), -model->pivot_height()))) {
          out.unreachable_B[leg.id] = p;
          break;
        }
      }
    }
    if (out.unreachable_B[leg.id]) out.all_reachable = false;
  }
  return out;
}

}  // namespace crawlsim
