// SPDX-License-Identifier: MIT
#include "crawlsim/report/run_drawing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <variant>
#include <vector>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/report/run_data.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/report/terrain_drawing.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

namespace {

constexpr const char* kLegColour[kLegCount] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad"};
constexpr const char* kReferenceColour = "#e67e22";
constexpr const char* kReferenceDash = "6,4";
constexpr double kReferenceWidth = 1.6;
/// A commanded run's legend has the reference path's row under the CoM path's: the rows below move down by it.
constexpr double kReferenceLegendRow = 22.0;

std::string f2(double v) { return format_double(std::abs(v) < 0.005 ? 0.0 : v, "%.2f"); }

struct Footprints {
  std::vector<std::pair<int, Vec2>> prints;
  std::vector<std::array<Vec2, 3>> supports;
};

double or_nan(const std::optional<double>& v) { return v.value_or(std::nan("")); }

Footprints collect_footprints(const std::vector<TimelineSample>& samples, const std::vector<RunEvent>& events) {
  Footprints out;
  std::array<Vec2, kLegCount> feet = samples.front().row.feet_W.array();
  for (int k = 0; k < kLegCount; ++k) out.prints.emplace_back(k, feet[static_cast<std::size_t>(k)]);
  for (const RunEvent& e : events) {
    if (const auto* touchdown = std::get_if<TouchdownEvent>(&e)) {
      const int k = index(touchdown->leg);
      feet[static_cast<std::size_t>(k)] = touchdown->at_W;
      out.prints.emplace_back(k, feet[static_cast<std::size_t>(k)]);
    } else if (const auto* lift = std::get_if<LiftEvent>(&e)) {
      const int k = index(lift->leg);
      std::array<Vec2, 3> tri;
      int n = 0;
      for (int j = 0; j < kLegCount; ++j)
        if (j != k) tri[static_cast<std::size_t>(n++)] = feet[static_cast<std::size_t>(j)];
      out.supports.push_back(tri);
    }
  }
  return out;
}

struct TopView {
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  double pad = 0.2, size = 760, top = 60, scale = 1.0, plot_h = 0.0;
  void grow(double x, double y) {
    xmin = std::min(xmin, x); xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y);
  }
  void fit() {
    scale = size / (std::max(xmax - xmin, ymax - ymin) + 2 * pad);
    plot_h = std::max(300.0, (ymax - ymin + 2 * pad) * scale);
  }
  double X(double x) const { return 20 + (x - xmin + pad) * scale; }
  double Y(double y) const { return top + plot_h - (y - ymin + pad) * scale; }
};

void draw_top_legend(SvgWriter& run, const TopView& v, bool terrain, bool reference) {
  const double size = v.size, dy = reference ? kReferenceLegendRow : 0.0;
  run.begin_group("legend");
  for (int k = 0; k < kLegCount; ++k) {
    run.circle(size + 36, 80 + 18.0 * k, 4, kLegColour[k], kLegColour[k]);
    run.text(size + 48, 84 + 18.0 * k, std::string(leg_name(static_cast<LegId>(k))) + " footholds in sequence", 11);
  }
  run.line(size + 28, 158, size + 44, 158, "#222", 2.0);
  run.text(size + 48, 162, "CoM path", 11);
  if (reference) {
    run.line(size + 28, 158 + dy, size + 44, 158 + dy, kReferenceColour, kReferenceWidth, kReferenceDash);
    run.text(size + 48, 162 + dy, "reference path (as tracked)", 11);
  }
  if (terrain) {
    run.rect(size + 28, 188 + dy, 14, 12, "none", "#5d4037");
    run.text(size + 48, 198 + dy, "forbidden ground (terrain)", 11);
  }
  run.text(size + 30, 180 + dy, "grey triangles: support at each lift-off", 11);
  run.line(20, v.top + v.plot_h + 30, 20 + v.scale * 0.5, v.top + v.plot_h + 30, "#111", 3.0);
  run.text(20 + v.scale * 0.25, v.top + v.plot_h + 24, "0.5 m", 11, "middle");
  run.end_group();
}

void draw_failure(SvgWriter& run, const TopView& v, const TimelineSample& last, const RunSummary& summary, double dy) {
  const double size = v.size;
  run.begin_group("failure");
  const double x = v.X(last.row.com_W.x()), y = v.Y(last.row.com_W.y());
  run.polyline({{x - 9, y - 9}, {x + 9, y + 9}}, "#e74c3c", 3.0);
  run.polyline({{x - 9, y + 9}, {x + 9, y - 9}}, "#e74c3c", 3.0);
  run.text(size + 30, 200 + dy, "failure at t = " + f2(*summary.failure_time) + " s:", 12, "start", "#a00", true);
  run.text(size + 30, 216 + dy, summary.failure_reason, 11, "start", "#a00");
  if (!summary.failure_leg.empty()) run.text(size + 30, 232 + dy, "leg " + summary.failure_leg, 11, "start", "#a00");
  run.end_group();
}

std::string run_verdict(const RunSummary& s) {
  if (!s.success) return "Run failed";
  if (!s.command || s.command->reached_end) return "Run succeeded";
  if (s.command->reference_clock < s.end_time - kReferenceClockSlack)
    return "Run held (did not reach the command's end: the planner held its reference at " + f2(s.command->reference_clock) +
           " s)";
  return "Run ended before the command's end";
}

std::string run_top_view(const std::vector<TimelineSample>& samples, const RunSummary& summary, const std::vector<RunEvent>& events) {
  TopView v;
  for (const TimelineSample& s : samples) v.grow(s.row.com_W.x(), s.row.com_W.y());
  for (const TimelineSample& s : samples)
    if (s.ref_W) v.grow(s.ref_W->x(), s.ref_W->y());
  const Footprints fp = collect_footprints(samples, events);
  for (const auto& [k, p] : fp.prints) v.grow(p.x(), p.y());
  v.fit();
  const double size = v.size;
  SvgWriter run(size + 260, v.plot_h + 110, "crawlsim run: top view");
  const bool fig12 = parse_motion_type(summary.motion_type).has_value();
  const std::string motion = fig12 ? summary.motion_type + " at " + f2(summary.speed) + " m/s" : "commanded " + summary.motion_type;
  const std::string title = run_verdict(summary) + " — " + motion + ", " + summary.gait_mode + " gait, " + f2(summary.end_time) + " s";
  run.text((size + 260) / 2, 28, title, 15, "middle", "#222", true);
  if (summary.terrain)
    draw_terrain(run, *summary.terrain, Vec2(v.xmin - v.pad, v.ymin - v.pad), Vec2(v.xmax + v.pad, v.ymax + v.pad),
                 [&](const Vec2& p) { return std::make_pair(v.X(p.x()), v.Y(p.y())); });
  run.begin_group("support-patterns");
  for (const auto& tri : fp.supports)
    run.polyline({{v.X(tri[0].x()), v.Y(tri[0].y())}, {v.X(tri[1].x()), v.Y(tri[1].y())}, {v.X(tri[2].x()), v.Y(tri[2].y())}}, "#999",
                 0.6, true, "#999", "", 0.04);
  run.end_group();
  const bool reference = samples.front().ref_W.has_value();
  run.begin_group("com-path");
  std::vector<std::pair<double, double>> path;
  for (const TimelineSample& s : samples) path.emplace_back(v.X(s.row.com_W.x()), v.Y(s.row.com_W.y()));
  run.polyline(path, "#222", 2.0);
  run.end_group();
  if (reference) {
    run.begin_group("reference-path");
    std::vector<std::pair<double, double>> ref;
    for (const TimelineSample& s : samples) ref.emplace_back(v.X(s.ref_W->x()), v.Y(s.ref_W->y()));
    run.polyline(ref, kReferenceColour, kReferenceWidth, false, "none", kReferenceDash);
    run.end_group();
  }
  for (int k = 0; k < kLegCount; ++k) {
    run.begin_group("footprints-" + std::string(leg_name(static_cast<LegId>(k))));
    std::vector<std::pair<double, double>> seq;
    for (const auto& [leg, p] : fp.prints)
      if (leg == k) seq.emplace_back(v.X(p.x()), v.Y(p.y()));
    run.polyline(seq, kLegColour[k], 0.8, false, "none", "3,3");
    for (const auto& [x, y] : seq) run.circle(x, y, 3.5, kLegColour[k], kLegColour[k]);
    run.end_group();
  }
  if (!summary.success && summary.failure_time) draw_failure(run, v, samples.back(), summary, reference ? kReferenceLegendRow : 0.0);
  draw_top_legend(run, v, summary.terrain != nullptr, reference);
  return run.str();
}

struct GaitPanel {
  std::string id;
  double top_y, h;
  std::string label;
  bool per_leg;
};

constexpr double kGaitWidth = 900, kGaitX0 = 70, kGaitPlotWidth = 780;

/// The time axis spans at least this [s], so a run ending at t = 0 still has one.
constexpr double kMinTimeSpan = 1e-9;

double time_x(double t, double t_end) { return kGaitX0 + kGaitPlotWidth * t / std::max(t_end, kMinTimeSpan); }

void plot_panel(SvgWriter& g, const std::vector<TimelineSample>& samples, double t_end, const GaitPanel& p,
                const std::function<double(const TimelineSample&, int)>& value) {
  const double x0 = kGaitX0, pw = kGaitPlotWidth;
  const auto T = [t_end](double t) { return time_x(t, t_end); };
  const int k_begin = p.per_leg ? 0 : -1, k_end = p.per_leg ? kLegCount : 0;
  double lo = 0.0, hi = 0.0;
  for (const TimelineSample& s : samples)
    for (int k = k_begin; k < k_end; ++k) {
      const double v = value(s, k);
      if (!std::isnan(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
    }
  hi = std::max(hi, lo + 1e-3);
  auto V = [&](double v) { return p.top_y + p.h - p.h * (v - lo) / (hi - lo); };
  g.begin_group(p.id);
  g.rect(x0, p.top_y, pw, p.h, "#bbb", "none");
  g.line(x0, V(0.0), x0 + pw, V(0.0), "#999", 1.0, "3,3");
  g.text(x0 - 6, p.top_y + 10, f2(hi), 10, "end");
  g.text(x0 - 6, p.top_y + p.h, f2(lo), 10, "end");
  g.vertical_text(20, p.top_y + p.h / 2, p.label, 11);
  for (int k = k_begin; k < k_end; ++k) {
    std::vector<std::pair<double, double>> pts;
    for (const TimelineSample& s : samples) {
      const double v = value(s, k);
      if (std::isnan(v)) {
        g.polyline(pts, k < 0 ? "#222" : kLegColour[k], 1.2);
        pts.clear();
        continue;
      }
      pts.emplace_back(T(s.row.t), V(v));
    }
    g.polyline(pts, k < 0 ? "#222" : kLegColour[k], 1.2);
  }
  g.end_group();
}

void draw_lifted_bars(SvgWriter& g, const std::vector<RunEvent>& events, double t_end) {
  const double x0 = kGaitX0, pw = kGaitPlotWidth;
  const auto T = [t_end](double t) { return time_x(t, t_end); };
  g.begin_group("gait-diagram");
  const std::array<LegId, kLegCount> rows{LegId::LF, LegId::RF, LegId::LR, LegId::RR};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = 50 + 30.0 * static_cast<double>(r);
    g.text(x0 - 8, y + 15, std::string(leg_name(rows[r])), 12, "end", "#222", true);
    g.rect(x0, y, pw, 22, "#ddd", "#fafafa");
    for (const RunEvent& e : events) {
      const auto* lift = std::get_if<LiftEvent>(&e);
      if (!lift || lift->leg != rows[r]) continue;
      const double a = lift->t, b = std::min(lift->touchdown_t, t_end);
      g.rect(T(a), y + 2, std::max(1.0, T(b) - T(a)), 18, kLegColour[index(rows[r])], kLegColour[index(rows[r])]);
    }
  }
  g.end_group();
}

void draw_time_axis(SvgWriter& g, double t_end, double panels_bottom) {
  const double x0 = kGaitX0, pw = kGaitPlotWidth;
  const auto T = [t_end](double t) { return time_x(t, t_end); };
  g.begin_group("time-axis");
  for (int i = 0; i <= 10; ++i) {
    const double t = t_end * i / 10.0;
    g.text(T(t), panels_bottom + 20, f2(t), 10, "middle");
  }
  g.text(x0 + pw / 2, panels_bottom + 44, "time [s]", 12, "middle");
  for (int k = 0; k < kLegCount; ++k) {
    g.line(x0 + 200.0 * k, 170, x0 + 200.0 * k + 20, 170, kLegColour[k], 3.0);
    g.text(x0 + 200.0 * k + 26, 174, std::string(leg_name(static_cast<LegId>(k))) + " (KM, forces, torques)", 11);
  }
  g.end_group();
}

std::string gait_diagram(const RunTimeline& timeline, const std::vector<RunEvent>& events, double t_end,
                         const std::vector<std::string>& joint_names) {
  const auto& samples = timeline.samples;
  const double W = kGaitWidth;
  const double panels_bottom = 500 + (timeline.forces ? 150 : 0) + 130.0 * static_cast<double>(timeline.joints);
  SvgWriter g(W, panels_bottom + 60, "crawlsim run: gait diagram");
  g.begin_group("scale");
  g.text(W - 20, 44, "scale: time axis below, 0 to " + f2(t_end) + " s", 10, "end", "#666");
  g.end_group();
  g.text(W / 2, 26,
         std::string("Gait diagram — lifted intervals per leg (bars), stability margin and KM") +
             (timeline.forces ? ", normal forces" : "") + (timeline.torques ? ", joint torques" : ""),
         15, "middle", "#222", true);
  draw_lifted_bars(g, events, t_end);
  plot_panel(g, samples, t_end, {"stability-margin", 190, 130, "margin [m]", false}, [](const TimelineSample& s, int) { return s.row.stability_margin; });
  plot_panel(g, samples, t_end, {"kinematic-margins", 350, 130, "KM [m]", true},
             [](const TimelineSample& s, int k) { return or_nan(s.row.km[static_cast<LegId>(k)]); });
  double y = 500;
  if (timeline.forces) {
    plot_panel(g, samples, t_end, {"normal-forces", y, 120, "f_z [N]", true},
               [](const TimelineSample& s, int k) { return or_nan(s.fz[static_cast<LegId>(k)]); });
    y += 150;
  }
  for (std::size_t j = 0; j < timeline.joints; ++j) {
    const std::string number = std::to_string(j + 1);
    const std::string name = j < joint_names.size() ? joint_names[j] : "joint " + number;
    std::string id = "torque-" + name, words = name;
    std::replace_if(id.begin(), id.end(), [](char c) { return c == '_' || c == ' '; }, '-');
    std::replace(words.begin(), words.end(), '_', ' ');
    plot_panel(g, samples, t_end, {id, y, 100, words + " τ" + number + " [N·m]", true},
               [j](const TimelineSample& s, int k) { return or_nan(s.tau[static_cast<LegId>(k)][j]); });
    y += 130;
  }
  draw_time_axis(g, t_end, panels_bottom);
  return g.str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> run_drawings(const std::string& dir, const RunTexts& texts) {
  const RunTimeline timeline = read_timeline(texts.timeline_csv, dir + "/timeline.csv");
  const RunSummary summary = read_summary(texts.summary_json, dir + "/summary.json", timeline.samples.back().row.t);
  const RunEvents events = read_events(texts.events_jsonl, dir + "/events.jsonl");
  check_run_complete(timeline, events, summary, dir);
  return {{dir + "/run.svg", run_top_view(timeline.samples, summary, events.steps)},
          {dir + "/gait.svg", gait_diagram(timeline, events.steps, summary.end_time,
                                           timeline.joints > 0 ? robot_joint_names(summary.robot, dir + "/summary.json")
                                                               : std::vector<std::string>{})}};
}

void draw_run(const std::string& dir) {
  RunTexts texts;
  texts.timeline_csv = read_input_file(dir + "/timeline.csv");
  texts.events_jsonl = read_input_file(dir + "/events.jsonl");
  texts.summary_json = read_input_file(dir + "/summary.json");
  write_files_atomic(run_drawings(dir, texts));
}

void remove_run_drawings(const std::string& dir) {
  for (const char* name : {"/run.svg", "/gait.svg"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(dir + name, ec))) std::remove((dir + name).c_str());
  }
}

}  // namespace crawlsim
