// SPDX-License-Identifier: MIT
#include "crawlsim/theory/directional_vmax.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/robot/crawl_sequence.hpp"
#include "crawlsim/geometry/polygon_measure.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

double longest_chord(const std::vector<Vec2>& ccw, const Vec2& u) {
  double best = 0.0;
  for (const Vec2& v : ccw) {
    const auto [lo, hi] = convex_line_interval(ccw, v, u);
    best = std::max(best, hi - lo);
  }
  return best;
}

namespace {

DirectionalVmax for_sector(const RobotModel& robot, double alpha, int k) {
  static constexpr std::array<LegId, kLegCount> ccw{LegId::LF, LegId::LR, LegId::RR, LegId::RF};
  const Vec2 u = unit_direction(alpha);
  DirectionalVmax r;
  r.crab_angle = alpha;
  r.sector = k;
  r.l_step = std::numeric_limits<double>::infinity();
  for (const LegModel& leg : robot.legs) r.l_step = std::min(r.l_step, longest_chord(leg.area.vertices_B(), u));
  const auto at = [&](int i) { return robot.leg(ccw[static_cast<std::size_t>((k + i) % 4)]).area; };
  r.d = std::min(at(0).min_along(u) - at(1).max_along(u), at(3).min_along(u) - at(2).max_along(u));
  const double forward = robot.stroke_x();
  r.t_step = robot.transfer.theory_t_step
                 ? *robot.transfer.theory_t_step * robot.transfer.duration(r.l_step) / robot.transfer.duration(forward)
                 : robot.transfer.duration(r.l_step);
  double v = 0.0;
  if (r.d <= 0.0) {
    v = r.l_step / (3.0 * r.t_step);
    r.equation = "(3)";
  } else {
    v = (r.l_step + r.d) / (7.0 * r.t_step);
    r.equation = "(2)+(4)";
  }
  r.l = r.l_step + r.t_step * v;
  r.a = r.d <= 0.0 ? 0.5 * r.l : 0.5 * (r.l - r.d);
  if (r.a < 0.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "d = %.4f m exceeds the step l = %.4f m, so a = (l - d)/2 = %.4f m < 0", r.d, r.l, r.a);
    r.violation = buf;
  } else {
    r.vmax = v;
  }
  return r;
}

}  // namespace

DirectionalVmax directional_vmax(const RobotModel& robot, double crab_angle) {
  const double quarter = sequence_angle(robot, crab_angle) / (0.5 * kPi) + 0.5;
  const int k = crawl_sector(robot, crab_angle);
  DirectionalVmax best = for_sector(robot, crab_angle, k);
  if (std::abs(quarter - std::round(quarter)) <= kSectorBorder) {
    DirectionalVmax other = for_sector(robot, crab_angle, (k + 3) % 4);
    if (other.vmax && (!best.vmax || *other.vmax > *best.vmax)) best = other;
  }
  return best;
}

nlohmann::json directional_vmax_to_json(const DirectionalVmax& v) {
  nlohmann::json j{{"crab_angle", v.crab_angle},  {"l_step", tidy_decimal(v.l_step)}, {"d", tidy_decimal(v.d)},
                   {"t_step", tidy_decimal(v.t_step)}, {"a", tidy_decimal(v.a)},   {"l", tidy_decimal(v.l)},
                   {"sector", v.sector}};
  if (v.vmax) {
    j["V"] = tidy_decimal(*v.vmax);
    j["equation"] = v.equation;
  } else {
    j["V"] = nullptr;
    j["violation"] = v.violation;
  }
  return j;
}

std::string format_directional_vmax_text(const DirectionalVmax& v, const std::string& robot_file) {
  char buf[512];
  std::string out = "crawlsim vmax — theoretical maximum crawl velocity along a crab angle (Sec. 4, eqs. 2+4 along α)\n";
  std::snprintf(buf, sizeof buf,
                "inputs (robot %s, crab angle %.4f rad = %.2f deg):\n  l_step = %.4f m   (longest chord along α, "
                "shortest over legs)\n  d      = %.4f m   (rear foremost to front rearmost along α)\n  t_step = %.4f s\n",
                robot_file.c_str(), v.crab_angle, v.crab_angle * 180.0 / kPi, v.l_step, v.d, v.t_step);
  out += buf;
  if (v.vmax) {
    std::snprintf(buf, sizeof buf, "  a      = %.4f m   (solved)\n\nV_max(α) = %.4f m/s by eq. %s (l = %.4f m)\n", v.a,
                  *v.vmax, v.equation.c_str(), v.l);
  } else {
    std::snprintf(buf, sizeof buf, "\nthe theory does not apply: %s\n", v.violation.c_str());
  }
  return out + buf;
}

}  // namespace crawlsim
