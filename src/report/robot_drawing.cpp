// SPDX-License-Identifier: MIT
#include "crawlsim/report/robot_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/format.hpp"
#include "crawlsim/report/svg_writer.hpp"

namespace crawlsim {

namespace {
/// The drawing's scale spans at least this [m], so a robot of one point still has one.
constexpr double kMinDrawingSpan = 1e-6;
}  // namespace

std::string robot_top_view(const RobotModel& robot, const std::string& title,
                           const std::vector<std::array<Vec2, kLegCount>>& other_stances) {
  double xmin = robot.com_B.x(), xmax = xmin, ymin = robot.com_B.y(), ymax = ymin;
  auto grow = [&](const Vec2& p) {
    xmin = std::min(xmin, p.x()); xmax = std::max(xmax, p.x()); ymin = std::min(ymin, p.y()); ymax = std::max(ymax, p.y());
  };
  for (const LegModel& leg : robot.legs) {
    grow(leg.pivot_B);
    for (const Vec2& v : leg.area.vertices_B()) grow(v);
  }
  const double W = 560, H = 520, pad = 50;
  const double span = std::max({xmax - xmin, ymax - ymin, kMinDrawingSpan});
  const double scale = std::min(W - 2 * pad, H - 2 * pad - 40) / span;
  const double ox = W / 2 - scale * (xmin + xmax) / 2, oy = (H + 30) / 2 + scale * (ymin + ymax) / 2;
  auto X = [&](const Vec2& p) { return ox + scale * p.x(); };
  auto Y = [&](const Vec2& p) { return oy - scale * p.y(); };
  auto pts = [&](const std::vector<Vec2>& ps) {
    std::vector<std::pair<double, double>> out;
    for (const Vec2& p : ps) out.emplace_back(X(p), Y(p));
    return out;
  };
  SvgWriter svg(W, H, title);
  svg.text(W / 2, 26, title, 15, "middle", "#222", true);
  svg.begin_group("areas");
  for (const LegModel& leg : robot.legs) svg.polyline(pts(leg.area.vertices_B()), "#7f8c8d", 1.2, true, "#ecf0f1");
  svg.end_group();
  svg.begin_group("body");
  const auto& L = robot.legs;
  svg.polyline(pts({L[index(LegId::LF)].pivot_B, L[index(LegId::LR)].pivot_B, L[index(LegId::RR)].pivot_B,
                    L[index(LegId::RF)].pivot_B}),
               "#34495e", 2.0, true, "#d6dbdf", "", 0.6);
  for (const LegModel& leg : robot.legs) {
    svg.circle(X(leg.pivot_B), Y(leg.pivot_B), 4, "#34495e", "#34495e");
    svg.text(X(leg.pivot_B), Y(leg.pivot_B) - 8, std::string(leg_name(leg.id)), 11, "middle");
  }
  svg.end_group();
  svg.begin_group("starts");
  for (const auto& stance : other_stances)
    for (const Vec2& f : stance) svg.circle(X(f), Y(f), 1.6, "none", SvgWriter::kRandom);
  svg.end_group();
  svg.begin_group("initial-stance");
  std::vector<Vec2> feet;
  for (LegId id : {LegId::LF, LegId::LR, LegId::RR, LegId::RF}) feet.push_back(robot.leg(id).initial_foot_B);
  svg.polyline(pts(feet), SvgWriter::kWave, 1.5, true, "none", "5,3");
  for (const LegModel& leg : robot.legs) {
    svg.line(X(leg.pivot_B), Y(leg.pivot_B), X(leg.initial_foot_B), Y(leg.initial_foot_B), SvgWriter::kWave, 1.5);
    svg.circle(X(leg.initial_foot_B), Y(leg.initial_foot_B), 4.5, SvgWriter::kWave, "white", 2.0);
  }
  svg.end_group();
  svg.begin_group("com");
  const double cx = X(robot.com_B), cy = Y(robot.com_B);
  svg.circle(cx, cy, 6, "#111", "#f1c40f", 1.5);
  svg.line(cx - 9, cy, cx + 9, cy, "#111");
  svg.line(cx, cy - 9, cx, cy + 9, "#111");
  svg.end_group();
  svg.begin_group("scale");
  const double bar = std::pow(10.0, std::floor(std::log10(span / 2)));
  svg.line(12, H - 12, 12 + scale * bar, H - 12, "#222", 2.0);
  svg.text(12 + scale * bar / 2, H - 18, format_double(bar, "%g") + " m", 10, "middle");
  svg.text(W - 12, H - 24, "grey: reachable areas; dark: body and pivots; yellow: CoM", 10, "end", "#555");
  svg.text(W - 12, H - 10,
           std::string(robot.start_com_offset_motion ? "blue: initial stance for forward motion (it turns with the direction)" : "blue: initial stance") +
               " and its support pattern" + std::string(other_stances.empty() ? "" : "; red dots: the starts' feet"),
           10, "end", "#555");
  svg.end_group();
  return svg.str();
}

}  // namespace crawlsim
