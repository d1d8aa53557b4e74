// SPDX-License-Identifier: MIT
#include "crawlsim/report/explain.hpp"

#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/report/terrain_drawing.hpp"
#include "crawlsim/io/terrain_config.hpp"

#include <stdexcept>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

struct View {
  Vec2 centre;
  double scale = 260.0, half = 390.0, top = 60.0;
  std::pair<double, double> operator()(const Vec2& p) const {
    return {half + scale * (p.x() - centre.x()), top + half - scale * (p.y() - centre.y())};
  }
};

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

nlohmann::json region_json(const ConvexRegion& r) {
  nlohmann::json verts = nlohmann::json::array();
  for (const auto& v : r.vertices())
    verts.push_back({{"exact", {exact::to_rational_string(v.x()), exact::to_rational_string(v.y())}},
                     {"double", {exact::to_double(v.x()), exact::to_double(v.y())}}});
  return {{"vertices", verts}, {"area_m2", r.empty() ? 0.0 : r.area()}};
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

}  // namespace

ExplainOutput explain_decision(const ExplainInput& in) {
  const auto motion = make_motion(in.motion, in.robot.model.com_B);
  const GaitGenerator gen(in.robot.model, *motion, in.gait, in.kernel, in.terrain.get());
  ExplainOutput out;
  out.trace = std::make_shared<DecisionTrace>();
  out.decision = gen.calculate(in.t, in.lt, in.feet_W, out.trace.get());
  if (in.kernel == KernelKind::Filtered) {
    const FootholdDecision fast = gen.calculate(in.t, in.lt, in.feet_W);
    const auto& d = out.decision;
    const bool same = fast.found == d.found && fast.reason == d.reason && fast.nlt == d.nlt &&
                      fast.foothold_W == d.foothold_W && fast.km_lt == d.km_lt && fast.km_min == d.km_min &&
                      fast.td_d == d.td_d && fast.attempts.size() == d.attempts.size();
    if (!same) throw std::logic_error("explain: the filtered kernel's decision differs from the exact kernel's");
  }
  return out;
}

std::string explain_svg(const ExplainInput& in, const ExplainOutput& out) {
  const RobotModel& robot = in.robot.model;
  const auto motion = make_motion(in.motion, robot.com_B);
  const double s = motion->path_length(in.t);
  const Pose2 pose = motion->body_pose(s);
  const Vec2 com = motion->com_W(s);
  View view;
  view.centre = com;
  const double W = 2 * view.half + 340, H = 2 * view.half + 90;
  SvgWriter svg(W, H, "crawlsim explain: one foothold decision");
  const FootholdDecision& d = out.decision;
  svg.text(view.half, 26, "S1 decision for LT = " + std::string(leg_name(d.lt)) + " at t = " + f3(in.t) + " s — " +
                              (d.found ? "foothold found" : "no foothold (T10)"), 16, "middle", "#222", true);
  svg.text(view.half, 46, motion_type_name(in.motion.type) + " at " + f3(in.motion.speed) + " m/s, " +
                              gait_mode_name(in.gait.mode) + " gait; " + in.source, 11, "middle", "#555");
  const PathFrame frame(robot, *motion, s);
  svg.begin_group("reach");
  for (LegId leg : kAllLegs) {
    svg.begin_group("reach-" + std::string(leg_name(leg)));
    std::vector<std::pair<double, double>> pts;
    for (const Vec2& v : robot.leg(leg).area.vertices_B()) pts.push_back(view(pose.to_world(v)));
    svg.polyline(pts, "#999", 1.0, true, "#f4f4f4", "4,3", 1.0);
    svg.end_group();
  }
  svg.end_group();
  const DecisionTrace& tr = *out.trace;
  if (in.terrain) {
    const double h = view.half / view.scale;
    draw_terrain(svg, *in.terrain, view.centre - Vec2(h, h), view.centre + Vec2(h, h), view);
  }
  svg.begin_group(kD.id);
  draw_region(svg, view, tr.D, kD.colour, kD.colour, 0.10);
  svg.end_group();
  svg.begin_group(kO.id);
  if (!tr.O_rings.empty()) draw_region(svg, view, tr.O_rings.back(), kO.colour, kO.colour, 0.15);
  svg.end_group();
  const PieceTrace* shown = nullptr;
  for (const PieceTrace& p : tr.pieces)
    if (d.nlt ? (p.nlt == *d.nlt && !p.piece.empty()) : true) {
      shown = &p;
      if (!d.nlt) break;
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

  std::vector<Vec2> stance;
  for (LegId leg : kAllLegs)
    if (leg != d.lt) stance.push_back(in.feet_W[static_cast<std::size_t>(index(leg))]);
  svg.begin_group("support");
  draw_region(svg, view, support_pattern<exact::FT>(stance, robot.safety_margin), "#333", "#333", 0.06);
  svg.end_group();
  svg.begin_group("body");
  std::vector<std::pair<double, double>> body;
  for (LegId leg : {LegId::LF, LegId::LR, LegId::RR, LegId::RF}) body.push_back(view(pose.to_world(robot.leg(leg).pivot_B)));
  svg.polyline(body, "#444", 2.0, true, "#bbb", "", 0.35);
  for (LegId leg : kAllLegs) {
    const auto [x, y] = view(pose.to_world(robot.leg(leg).pivot_B));
    svg.circle(x, y, 3, "#444", "#444");
  }
  svg.end_group();
  svg.begin_group("com-path");
  std::vector<std::pair<double, double>> path;
  for (int k = 0; k <= 40; ++k) path.push_back(view(motion->com_W(s + 0.02 * k)));
  svg.polyline(path, "#c0392b", 2.0, false, "none", "5,3");
  const auto [cx, cy] = view(com);
  svg.circle(cx, cy, 6, "#c0392b", "white", 2.0);
  svg.circle(cx, cy, 2, "#c0392b", "#c0392b");
  svg.end_group();
  svg.begin_group("km");
  const Vec2 back = -motion->tangent_W(s);
  for (LegId leg : kAllLegs) {
    const Vec2 f = in.feet_W[static_cast<std::size_t>(index(leg))];
    const double km = std::max(0.0, frame.km_double(leg, f));
    const auto [x1, y1] = view(f);
    const auto [x2, y2] = view(f + km * back);
    svg.begin_group("km-" + std::string(leg_name(leg)));
    svg.line(x1, y1, x2, y2, "#555", 2.0);
    svg.text(x2, y2 + (y2 > y1 ? 14 : -6), "KM " + f3(km), 10, "middle", "#555");
    svg.end_group();
  }
  svg.end_group();
  svg.begin_group("feet");
  for (LegId leg : kAllLegs) {
    const auto [x, y] = view(in.feet_W[static_cast<std::size_t>(index(leg))]);
    svg.begin_group("foot-" + std::string(leg_name(leg)));
    const bool lifted = leg == d.lt;
    svg.circle(x, y, 7, "#111", lifted ? "white" : "#111", 2.0);
    svg.text(x + 10, y - 8, std::string(leg_name(leg)) + (lifted ? " (LT)" : d.nlt && leg == *d.nlt ? " (NLT)" : ""), 12,
             "start", "#111", true);
    svg.end_group();
  }
  svg.end_group();
  svg.begin_group("chosen");
  if (d.found) {
    const auto [x, y] = view(d.foothold_W);
    svg.polyline({{x - 9, y - 9}, {x + 9, y + 9}}, "#e74c3c", 3.0);
    svg.polyline({{x - 9, y + 9}, {x + 9, y - 9}}, "#e74c3c", 3.0);
    svg.text(x + 12, y + 16, "P, KM = " + f3(d.km_lt) + " m", 12, "start", "#e74c3c", true);
  }
  svg.end_group();
  svg.begin_group("scale-bar");
  const double y0 = view.top + 2 * view.half - 14;
  svg.line(20, y0, 20 + view.scale * 0.5, y0, "#111", 3.0);
  svg.text(20 + view.scale * 0.25, y0 - 6, "0.5 m", 11, "middle");
  svg.text(20 + view.scale * 0.5 + 12, y0 + 4, "world frame W, x right, y up", 10, "start", "#666");
  svg.end_group();

  const double px = 2 * view.half + 10;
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
  if (in.terrain) {
    svg.text(px, ly + 52, "brown: forbidden ground; red dashed: the", 11, "start", "#b71c1c");
    svg.text(px, ly + 66, "combined area before it was cut away", 11, "start", "#b71c1c");
    ly += 30;
  }
  svg.end_group();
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
  return svg.str();
}

nlohmann::json explain_json(const ExplainInput& in, const ExplainOutput& out) {
  const FootholdDecision& d = out.decision;
  const DecisionTrace& tr = *out.trace;
  nlohmann::json j;
  j["t"] = in.t;
  j["LT"] = std::string(leg_name(d.lt));
  j["found"] = d.found;
  j["reason"] = d.reason;
  j["NLT"] = d.nlt ? nlohmann::json(std::string(leg_name(*d.nlt))) : nlohmann::json(nullptr);
  j["P"] = d.found ? nlohmann::json::array({d.foothold_W.x(), d.foothold_W.y()}) : nlohmann::json(nullptr);
  if (tr.chosen) j["P_exact"] = {exact::to_rational_string(tr.chosen->x()), exact::to_rational_string(tr.chosen->y())};
  j["km_lt"] = d.km_lt;
  j["km_min"] = d.km_min;
  j["td_min"] = d.td_min;
  j["td_d"] = d.td_d;
  j["area_o"] = d.o_relaxed ? "relaxed" : "strict";
  nlohmann::json feet;
  for (LegId leg : kAllLegs)
    feet[std::string(leg_name(leg))] = {in.feet_W[static_cast<std::size_t>(index(leg))].x(), in.feet_W[static_cast<std::size_t>(index(leg))].y()};
  j["feet"] = feet;
  j["areas"]["D"] = region_json(tr.D);
  for (const auto& r : tr.O_rings) j["areas"]["O_rings"].push_back(region_json(r));
  for (const auto& r : tr.OD) j["areas"]["OD"].push_back(region_json(r));
  for (const PieceTrace& p : tr.pieces)
    j["areas"]["pieces"].push_back({{"NLT", std::string(leg_name(p.nlt))}, {"s_lift", exact::to_double(p.s_lift)},
                                    {"s_lift_exact", exact::to_rational_string(p.s_lift)},
                                    {"A", region_json(p.area_a)}, {"B", region_json(p.area_b)}, {"C", region_json(p.area_c)},
                                    {"landed", region_json(p.landed)}, {"next_lift", region_json(p.next_lift)},
                                    {"piece", region_json(p.piece)}});
  for (const auto& r : tr.combined) j["areas"]["combined"].push_back(region_json(r));
  nlohmann::json tried = nlohmann::json::array();
  for (const NltAttempt& a : d.attempts)
    tried.push_back({{"NLT", std::string(leg_name(a.nlt))}, {"pieces", a.pieces}, {"rejected", a.rejected}});
  j["NLT_tried"] = tried;
  j["config"] = {{"motion", motion_to_json(in.motion)}, {"gait", gait_to_json(in.gait, true)}, {"robot_file", in.robot.file}};
  return j;
}

namespace {
LegId event_leg(const JsonNode& e, const std::string& key) {
  const JsonNode n = e.at(key);
  const auto leg = parse_leg(n.as_string());
  if (!leg) n.fail("unknown leg name (expected LF, RF, RR or LR)");
  return *leg;
}
}  // namespace

ExplainInput explain_input_from_state(const std::string& path, const RobotConfig& robot, const MotionSpec& motion,
                                      const GaitParams& gait) {
  const nlohmann::json doc = load_json_file(path, kMaxConfigBytes);
  const JsonNode root(doc, path, "");
  root.allow_only({"t", "lt", "feet"});
  ExplainInput in;
  in.robot = robot;
  in.motion = motion;
  in.gait = gait;
  in.t = root.number_in("t", 0.0, limits::kMaxDuration);
  const JsonNode lt = root.at("lt");
  const auto leg = parse_leg(lt.as_string());
  if (!leg) lt.fail("unknown leg name");
  in.lt = *leg;
  const JsonNode feet = root.at("feet");
  feet.allow_only({"LF", "RF", "RR", "LR"});
  if (gait.mode == GaitMode::Periodic)
    throw UsageError("crawlsim explain --state: the periodic gait has no foothold search to explain (use wave or random)");
  const auto profile = make_motion(motion, robot.model.com_B);
  const Pose2 pose = profile->body_pose(profile->path_length(in.t));
  for (LegId l : kAllLegs) {
    const JsonNode f = feet.at(std::string(leg_name(l)));
    Vec2& foot = in.feet_W[static_cast<std::size_t>(index(l))];
    foot = limits::world_point(f);
    if (!robot.model.leg(l).area.contains_B(pose.to_body(foot)))
      f.fail("the foot is outside " + std::string(leg_name(l)) + "'s reachable area at t = " + format_double(in.t, "%.6g") + " s");
  }
  in.source = "state " + path;
  return in;
}

ExplainInput explain_input_from_run(const std::string& dir, std::optional<int> decision, std::optional<double> time) {
  const nlohmann::json summary = load_json_file(dir + "/summary.json");
  const JsonNode cfg(summary, dir + "/summary.json", "");
  const JsonNode config = cfg.at("config");
  ExplainInput in;
  in.robot = parse_robot(config.at("robot").raw(), dir + "/summary.json#/config/robot");
  in.motion = parse_motion(config.at("motion").raw(), dir + "/summary.json#/config/motion");
  in.gait = parse_gait(config.at("gait").raw(), dir + "/summary.json#/config/gait");
  if (config.has("terrain")) {
    TerrainConfig t = parse_terrain(config.at("terrain").raw(), dir + "/summary.json#/config/terrain");
    in.terrain = std::make_shared<const Terrain>(std::move(t.terrain));
  }
  if (config.has("start")) {
    const JsonNode start = config.at("start");
    StartStance stance;
    stance.kind = start.one_of("kind", {"config", "random", "perturbed"}, std::string("config"));
    const JsonNode feet = start.at("feet_B");
    for (LegId l : kAllLegs) {
      const JsonNode f = feet.at(std::string(leg_name(l)));
      Vec2& foot = stance.feet_B[static_cast<std::size_t>(index(l))];
      foot = f.as_vec2();
      if (!in.robot.model.leg(l).area.contains_B(foot)) f.fail("the foot is outside " + std::string(leg_name(l)) + "'s reachable area");
    }
    in.robot.model = with_stance(in.robot.model, stance);
  }
  in.feet_W = in.robot.model.initial_feet_B(in.motion.crab_angle);
  const std::string events_path = dir + "/events.jsonl";
  int count = 0;
  bool found = false;
  std::string found_where;
  std::array<Vec2, kLegCount> feet = in.feet_W;
  bool done = false;  // every line is still read, so that a malformed one is reported
  for_each_jsonl(read_input_file(events_path), events_path, [&](const JsonLine& l) {
    const JsonNode e(l.value, l.where(events_path), "");
    const std::string kind = e.string("event");
    const double t = e.number_in("t", 0.0, limits::kMaxDuration);
    if (done) return true;
    if (kind == "touchdown") {
      feet[static_cast<std::size_t>(index(event_leg(e, "leg")))] = limits::world_point(e.at("at"));
    } else if (kind == "decision") {
      ++count;
      if ((decision && count == *decision) || (time && t <= *time + 1e-12)) {
        in.t = t;
        in.lt = event_leg(e, "LT");
        in.feet_W = feet;
        found = true;
        found_where = l.where(events_path);
        done = decision.has_value();
      }
      done = done || (time && t > *time + 1e-12);
    }
    return true;
  });
  if (!found)
    throw UsageError(dir + "/events.jsonl has no " +
                     (decision ? "decision number " + std::to_string(*decision) + " (it has " + std::to_string(count) + ")"
                               : "decision at or before t = " + f3(*time) + " s"));
  const auto profile = make_motion(in.motion, in.robot.model.com_B);
  const Pose2 pose = profile->body_pose(profile->path_length(in.t));
  for (LegId l : kAllLegs)
    if (!in.robot.model.leg(l).area.contains_B(pose.to_body(in.feet_W[static_cast<std::size_t>(index(l))])))
      throw ConfigError(found_where, "", "the feet rebuilt from the run put " + std::string(leg_name(l)) +
                                             " outside its reachable area at this decision (an edited run folder?)");
  in.source = "from " + dir + (decision ? ", decision " + std::to_string(*decision) : ", t <= " + f3(*time) + " s");
  return in;
}

}  // namespace crawlsim
