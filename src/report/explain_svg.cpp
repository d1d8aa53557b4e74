// SPDX-License-Identifier: MIT
#include <algorithm>
#include <array>
#include <cmath>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/report/explain.hpp"
#include "crawlsim/report/label_placer.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/report/terrain_drawing.hpp"

namespace crawlsim {

namespace {

struct View {
  Vec2 centre;
  double scale = 260.0, half = 390.0, top = 60.0;
  std::pair<double, double> operator()(const Vec2& p) const {
    return {half + scale * (p.x() - centre.x()), top + half - scale * (p.y() - centre.y())};
  }
};

constexpr double kScaleBarBand = 30.0, kFootRadius = 7.0, kFootStroke = 2.0, kCrossHalf = 9.0, kCrossStroke = 3.0;
constexpr double kKmSize = 10.0, kFootLabelSize = 12.0, kChosenSize = 12.0;

std::string f3(double v) { return format_double(v, "%.3f"); }

ConvexRegion view_box(const View& view) {
  const double h = view.half / view.scale;
  const Vec2 c = view.centre;
  return ConvexRegion::from_ccw_points({exact::to_exact(c + Vec2(-h, -h)), exact::to_exact(c + Vec2(h, -h)),
                                        exact::to_exact(c + Vec2(h, h)), exact::to_exact(c + Vec2(-h, h))});
}

void draw_region(SvgWriter& svg, const View& view, const ConvexRegion& region, const std::string& stroke,
                 const std::string& fill, double opacity, const std::string& dash = "") {
  const ConvexRegion r = region.intersected(view_box(view));
  if (r.empty()) return;
  std::vector<std::pair<double, double>> pts;
  for (const auto& v : r.vertices()) pts.push_back(view(exact::to_double(v)));
  svg.polyline(pts, stroke, 1.5, true, fill, dash, opacity);
}

struct AreaStyle {
  const char* id;
  const char* label;
  const char* colour;
};
constexpr AreaStyle kO{"area-O", "O: in reach until KM_min + TD", "#27ae60"};
constexpr AreaStyle kD{"area-D", "D: reachable while SP(S) holds", "#e67e22"};
constexpr AreaStyle kA{"area-A", "A: CoM travels TD_min in T(P)", "#8e44ad"};
constexpr AreaStyle kB{"area-B", "B: NLT liftable at s_L", "#16a085"};
constexpr AreaStyle kC{"area-C", "C: LT in reach k TD_min after s_L", "#7f5b2a"};
constexpr AreaStyle kCombined{"combined", "combined A∩B∩C∩O∩D", "#1f3a93"};

struct Scene {
  const ExplainInput& in;
  const FootholdDecision& d;
  const DecisionTrace& tr;
  std::unique_ptr<MotionProfile> motion;
  double s = 0.0;
  Pose2 pose;
  View view;
  PerLeg<Vec2> feet_W;
  PerLeg<Vec2> km_end;
  PerLeg<double> km;
  PerLeg<LabelSpot> km_label, foot_label;
  LabelSpot chosen_label;
  Vec2 foot(LegId leg) const { return feet_W[leg]; }
};

std::string foot_text(const Scene& sc, LegId leg) {
  return std::string(leg_name(leg)) + (leg == sc.d.lt ? " (LT)" : sc.d.nlt && leg == *sc.d.nlt ? " (NLT)" : "");
}

std::string km_text(const Scene& sc, LegId leg) { return "KM " + f3(sc.km[leg]); }
std::string chosen_text(const Scene& sc) { return "P, KM = " + f3(sc.d.km_lt) + " m"; }

LabelBox square(double x, double y, double half) { return {x - half, y - half, x + half, y + half}; }

void place_labels(Scene& sc) {
  const View& v = sc.view;
  LabelPlacer placer({0.0, v.top, 2 * v.half, v.top + 2 * v.half - kScaleBarBand});
  for (LegId leg : kAllLegs) {
    const auto [x, y] = v(sc.foot(leg));
    placer.block(square(x, y, kFootRadius + kFootStroke / 2));
  }
  const auto [px, py] = v(sc.d.foothold_W);
  if (sc.d.found) placer.block(square(px, py, kCrossHalf + kCrossStroke / 2));
  for (LegId leg : kAllLegs) {
    const auto [x, y] = v(sc.foot(leg));
    sc.foot_label[leg] = placer.place(
        {{x + 10, y - 8, "start"}, {x + 10, y + 20, "start"}, {x - 10, y - 8, "end"}, {x - 10, y + 20, "end"}},
        foot_text(sc, leg), kFootLabelSize, true);
  }
  if (sc.d.found)
    sc.chosen_label = placer.place({{px + 12, py + 16, "start"}, {px + 12, py - 8, "start"}, {px - 12, py + 16, "end"},
                                    {px - 12, py - 8, "end"}},
                                   chosen_text(sc), kChosenSize, true);
  for (LegId leg : kAllLegs) {
    const auto [x1, y1] = v(sc.foot(leg));
    const auto [x2, y2] = v(sc.km_end[leg]);
    const double below = y2 + 14, above = y2 - 6;
    sc.km_label[leg] = placer.place({{x2, y2 > y1 ? below : above, "middle"}, {x2, y2 > y1 ? above : below, "middle"},
                                     {x2 - 6, y2 + 4, "end"}, {x2 + 6, y2 + 4, "start"}},
                                    km_text(sc, leg), kKmSize, false);
  }
}

Scene make_scene(const ExplainInput& in, const ExplainOutput& out) {
  Scene sc{in, out.decision, *out.trace, make_motion(in.motion, in.robot.model.com_B), 0.0, {}, {}, {}, {}, {}, {}, {}, {}};
  sc.feet_W = in.feet_W;
  sc.s = sc.motion->path_length(in.t);
  sc.pose = sc.motion->body_pose(sc.s);
  sc.view.centre = sc.motion->com_W(sc.s);
  const PathFrame frame(in.robot.model, *sc.motion, sc.s);
  const Vec2 back = -sc.motion->tangent_W(sc.s);
  for (LegId leg : kAllLegs) {
    sc.km[leg] = std::max(0.0, frame.km_double(leg, sc.foot(leg)));
    sc.km_end[leg] = sc.foot(leg) + sc.km[leg] * back;
  }
  place_labels(sc);
  return sc;
}

void draw_reach(SvgWriter& svg, const Scene& sc) {
  svg.begin_group("reach");
  for (LegId leg : kAllLegs) {
    svg.begin_group("reach-" + std::string(leg_name(leg)));
    std::vector<std::pair<double, double>> pts;
    for (const Vec2& v : sc.in.robot.model.leg(leg).area.vertices_B()) pts.push_back(sc.view(sc.pose.to_world(v)));
    svg.polyline(pts, "#999", 1.0, true, "#f4f4f4", "4,3", 1.0);
    svg.end_group();
  }
  svg.end_group();
}

void draw_areas(SvgWriter& svg, const Scene& sc) {
  const View& view = sc.view;
  const DecisionTrace& tr = sc.tr;
  svg.begin_group(kD.id);
  draw_region(svg, view, tr.D, kD.colour, kD.colour, 0.10);
  svg.end_group();
  svg.begin_group(kO.id);
  if (!tr.O_rings.empty()) draw_region(svg, view, tr.O_rings.back(), kO.colour, kO.colour, 0.15);
  svg.end_group();
  const PieceTrace* shown = nullptr;
  for (const PieceTrace& p : tr.pieces)
    if (sc.d.nlt ? (p.nlt == *sc.d.nlt && !p.piece.empty()) : true) {
      shown = &p;
      if (!sc.d.nlt) break;
    }
  svg.begin_group(kB.id);
  if (shown) draw_region(svg, view, shown->area_b, kB.colour, kB.colour, 0.08, "3,2");
  svg.end_group();
  svg.begin_group(kA.id);
  if (shown) draw_region(svg, view, shown->area_a, kA.colour, "none", 1.0, "6,3");
  svg.end_group();
  svg.begin_group(kC.id);
  if (shown) draw_region(svg, view, shown->area_c, kC.colour, "none", 1.0, "2,2");
  if (shown && !shown->next_lift.empty()) draw_region(svg, view, shown->next_lift, kC.colour, "none", 1.0, "8,2,2,2");
  svg.end_group();
  svg.begin_group("cut-away");
  for (const ConvexRegion& r : tr.uncut) draw_region(svg, view, r, "#b71c1c", "none", 1.0, "3,2");
  svg.end_group();
  svg.begin_group(kCombined.id);
  for (const ConvexRegion& r : tr.combined) draw_region(svg, view, r, kCombined.colour, kCombined.colour, 0.35);
  svg.end_group();
}

void draw_support_and_body(SvgWriter& svg, const Scene& sc) {
  const RobotModel& robot = sc.in.robot.model;
  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs)
    if (leg != sc.d.lt) stance.push_back(sc.foot(leg));
  svg.begin_group("support");
  draw_region(svg, sc.view, support_pattern<exact::FT>(stance, robot.safety_margin), "#333", "#333", 0.06);
  svg.end_group();
  svg.begin_group("body");
  std::vector<std::pair<double, double>> body;
  for (LegId leg : {LegId::LF, LegId::LR, LegId::RR, LegId::RF}) body.push_back(sc.view(sc.pose.to_world(robot.leg(leg).pivot_B)));
  svg.polyline(body, "#444", 2.0, true, "#bbb", "", 0.35);
  for (LegId leg : kAllLegs) {
    const auto [x, y] = sc.view(sc.pose.to_world(robot.leg(leg).pivot_B));
    svg.circle(x, y, 3, "#444", "#444");
  }
  svg.end_group();
  svg.begin_group("com-path");
  std::vector<std::pair<double, double>> path;
  for (int k = 0; k <= 40; ++k) path.push_back(sc.view(sc.motion->com_W(sc.s + 0.02 * k)));
  svg.polyline(path, "#c0392b", 2.0, false, "none", "5,3");
  const auto [cx, cy] = sc.view(sc.view.centre);
  svg.circle(cx, cy, 6, "#c0392b", "white", 2.0);
  svg.circle(cx, cy, 2, "#c0392b", "#c0392b");
  svg.end_group();
}

void draw_feet(SvgWriter& svg, const Scene& sc) {
  svg.begin_group("km");
  for (LegId leg : kAllLegs) {
    const auto [x1, y1] = sc.view(sc.foot(leg));
    const auto [x2, y2] = sc.view(sc.km_end[leg]);
    const LabelSpot& at = sc.km_label[leg];
    svg.begin_group("km-" + std::string(leg_name(leg)));
    svg.line(x1, y1, x2, y2, "#555", 2.0);
    svg.text(at.x, at.y, km_text(sc, leg), kKmSize, at.anchor, "#555");
    svg.end_group();
  }
  svg.end_group();
  svg.begin_group("feet");
  for (LegId leg : kAllLegs) {
    const auto [x, y] = sc.view(sc.foot(leg));
    const LabelSpot& at = sc.foot_label[leg];
    svg.begin_group("foot-" + std::string(leg_name(leg)));
    svg.circle(x, y, kFootRadius, "#111", leg == sc.d.lt ? "white" : "#111", kFootStroke);
    svg.text(at.x, at.y, foot_text(sc, leg), kFootLabelSize, at.anchor, "#111", true);
    svg.end_group();
  }
  svg.end_group();
  svg.begin_group("chosen");
  if (sc.d.found) {
    const auto [x, y] = sc.view(sc.d.foothold_W);
    svg.polyline({{x - kCrossHalf, y - kCrossHalf}, {x + kCrossHalf, y + kCrossHalf}}, "#e74c3c", kCrossStroke);
    svg.polyline({{x - kCrossHalf, y + kCrossHalf}, {x + kCrossHalf, y - kCrossHalf}}, "#e74c3c", kCrossStroke);
    svg.text(sc.chosen_label.x, sc.chosen_label.y, chosen_text(sc), kChosenSize, sc.chosen_label.anchor, "#e74c3c", true);
  }
  svg.end_group();
}

void draw_scale_bar(SvgWriter& svg, const View& view) {
  svg.begin_group("scale-bar");
  const double y0 = view.top + 2 * view.half - 14;
  svg.line(20, y0, 20 + view.scale * 0.5, y0, "#111", 3.0);
  svg.text(20 + view.scale * 0.25, y0 - 6, "0.5 m", 11, "middle");
  svg.text(20 + view.scale * 0.5 + 12, y0 + 4, "world frame W, x right, y up", 10, "start", "#666");
  svg.end_group();
}

double draw_legend(SvgWriter& svg, double px, bool terrain) {
  svg.begin_group("legend");
  double ly = 80;
  for (const AreaStyle& a : {kO, kD, kA, kB, kC, kCombined}) {
    svg.rect(px, ly - 10, 14, 12, a.colour, a.colour);
    svg.text(px + 20, ly, a.label, 11);
    ly += 18;
  }
  svg.text(px, ly + 4, "● stance foot   ○ LT   ✕ chosen foothold", 11);
  svg.text(px, ly + 20, "grey: reach areas; grey triangle: SP(S)", 11);
  svg.text(px, ly + 36, "lines from feet: KM against the motion", 11);
  if (terrain) {
    svg.text(px, ly + 52, "brown: forbidden ground; red dashed: the", 11, "start", "#b71c1c");
    svg.text(px, ly + 66, "combined area before it was cut away", 11, "start", "#b71c1c");
    ly += 30;
  }
  svg.end_group();
  return ly;
}

void draw_decision(SvgWriter& svg, double px, double ly, const FootholdDecision& d) {
  svg.begin_group("decision");
  ly += 70;
  svg.text(px, ly, "KM_min = " + f3(d.km_min) + " m, TD_min = " + f3(d.td_min) + " m", 11);
  svg.text(px, ly + 16, "TD_D = " + f3(d.td_d) + " m, exit of SP(S) = " + f3(d.exit_sp) + " m", 11);
  if (d.o_relaxed) svg.text(px, ly + 48, "area O relaxed: no foothold beat KM_min + TD", 11, "start", "#a05a00");
  svg.text(px, ly + 32, "vertices: O " + std::to_string(d.o_vertices) + ", D " + std::to_string(d.d_vertices) +
                            ", O∩D " + std::to_string(d.od_vertices), 11);
  ly += d.o_relaxed ? 74 : 58;
  svg.text(px, ly, "NLT tried:", 12, "start", "#222", true);
  for (const NltAttempt& a : d.attempts) {
    ly += 17;
    svg.text(px, ly, std::string(leg_name(a.nlt)) + ": " + std::to_string(a.pieces) + " pieces, " +
                         std::to_string(a.lift_samples) + " lift instants", 11);
    ly += 15;
    svg.text(px + 10, ly, a.rejected.empty() ? "accepted" : a.rejected.substr(0, 46), 10, "start",
             a.rejected.empty() ? "#1f7a3a" : "#a00");
  }
  if (!d.found) {
    ly += 24;
    svg.text(px, ly, "why: " + d.reason.substr(0, 44), 11, "start", "#a00", true);
    if (d.reason.size() > 44) svg.text(px, ly + 15, d.reason.substr(44, 52), 11, "start", "#a00", true);
  }
  svg.end_group();
}

}  // namespace

std::string explain_svg(const ExplainInput& in, const ExplainOutput& out) {
  const Scene sc = make_scene(in, out);
  const View& view = sc.view;
  const double W = 2 * view.half + 340, H = 2 * view.half + 90;
  SvgWriter svg(W, H, "crawlsim explain: one foothold decision");
  const FootholdDecision& d = sc.d;
  svg.text(view.half, 26, "S1 decision for LT = " + std::string(leg_name(d.lt)) + " at t = " + f3(in.t) + " s — " +
                              (d.found ? "foothold found" : "no foothold (T10)"), 16, "middle", "#222", true);
  svg.text(view.half, 46, motion_type_name(in.motion.type) + " at " + f3(in.motion.speed) + " m/s, " +
                              gait_mode_name(in.gait.mode) + " gait; " + in.source, 11, "middle", "#555");
  draw_reach(svg, sc);
  if (in.terrain) {
    const double h = view.half / view.scale;
    draw_terrain(svg, *in.terrain, view.centre - Vec2(h, h), view.centre + Vec2(h, h), view);
  }
  draw_areas(svg, sc);
  draw_support_and_body(svg, sc);
  draw_feet(svg, sc);
  draw_scale_bar(svg, view);
  const double px = 2 * view.half + 10;
  draw_decision(svg, px, draw_legend(svg, px, in.terrain != nullptr), d);
  return svg.str();
}

}  // namespace crawlsim
