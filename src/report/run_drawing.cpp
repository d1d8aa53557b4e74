// SPDX-License-Identifier: MIT
#include "crawlsim/report/run_drawing.hpp"

#include <filesystem>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <limits>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/report/terrain_drawing.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

constexpr const char* kLegColour[kLegCount] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad"};

struct Sample {
  double t, com_x, com_y, margin;
  std::array<double, kLegCount> km;
  std::array<Vec2, kLegCount> feet;
  std::array<double, kLegCount> fz;                  ///< NaN when the run has no forces
  std::array<std::vector<double>, kLegCount> tau;    ///< per joint; NaN when absent
};

struct Timeline {
  std::vector<Sample> samples;
  bool forces = false, torques = false;
  std::size_t joints = 0;  ///< the most <leg>_tau<k> columns of a leg
};

std::string f2(double v) { return format_double(std::abs(v) < 0.005 ? 0.0 : v, "%.2f"); }

Timeline read_timeline(const std::string& text, const std::string& path) {
  const CsvTable csv = CsvTable::parse(text, path);
  const std::size_t c_t = csv.column("t"), c_x = csv.column("com_x"), c_y = csv.column("com_y"),
                    c_margin = csv.column("stability_margin");
  const auto optional_column = [&](const std::string& name) -> std::optional<std::size_t> {
    if (!csv.has_column(name)) return std::nullopt;
    return csv.column(name);
  };
  std::array<std::size_t, kLegCount> c_fx{}, c_fy{}, c_km{};
  std::array<std::optional<std::size_t>, kLegCount> c_fz;
  std::array<std::vector<std::size_t>, kLegCount> c_tau;
  Timeline out;
  for (LegId l : kAllLegs) {
    const std::string n(leg_name(l));
    const auto k = static_cast<std::size_t>(index(l));
    c_fx[k] = csv.column(n + "_x");
    c_fy[k] = csv.column(n + "_y");
    c_km[k] = csv.column("KM_" + n);
    c_fz[k] = optional_column(n + "_fz");
    out.forces = out.forces || c_fz[k].has_value();
    while (const auto c = optional_column(n + "_tau" + std::to_string(c_tau[k].size() + 1))) c_tau[k].push_back(*c);
    out.joints = std::max(out.joints, c_tau[k].size());
  }
  out.torques = out.joints > 0;
  const double w = limits::kMaxWorldCoordinate, big = 1e12;
  const auto value = [&](std::size_t r, std::optional<std::size_t> c, double bound, const char* unit) {
    return c ? csv.number_in_or_empty(r, *c, -bound, bound, unit).value_or(std::nan("")) : std::nan("");
  };
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    Sample s{csv.number_in(r, c_t, 0.0, limits::kMaxDuration, "s"), csv.number_in(r, c_x, -w, w, "m"), csv.number_in(r, c_y, -w, w, "m"),
             value(r, c_margin, w, "m"), {}, {}, {}, {}};
    for (std::size_t k = 0; k < kLegCount; ++k) {
      s.feet[k] = Vec2(csv.number_in(r, c_fx[k], -w, w, "m"), csv.number_in(r, c_fy[k], -w, w, "m"));
      s.km[k] = value(r, c_km[k], w, "m");
      s.fz[k] = value(r, c_fz[k], big, "N");
      s.tau[k].assign(out.joints, std::nan(""));
      for (std::size_t j = 0; j < c_tau[k].size(); ++j) s.tau[k][j] = value(r, c_tau[k][j], big, "N m");
    }
    if (!out.samples.empty() && s.t < out.samples.back().t)
      csv.fail(r, c_t, "times must not decrease (the row before has " + csv.text(r - 1, c_t) + ")");
    out.samples.push_back(s);
  }
  if (out.samples.empty()) throw ConfigError(path, "", "no samples (only a header)");
  return out;
}

struct RunEvent {
  std::string kind;
  LegId leg = LegId::LF;
  Vec2 at{0.0, 0.0};
  double t = 0.0, touchdown_t = 0.0;
};

LegId event_leg(const JsonNode& e) {
  const JsonNode n = e.at("leg");
  const auto leg = parse_leg(n.as_string());
  if (!leg) n.fail("unknown leg name (expected LF, RF, RR or LR)");
  return *leg;
}

std::vector<RunEvent> read_events(const std::string& text, const std::string& path) {
  std::vector<RunEvent> out;
  for_each_jsonl(text, path, [&](const JsonLine& l) {
    const JsonNode e(l.value, l.where(path), "");
    RunEvent ev;
    ev.kind = e.string("event");
    ev.t = e.number_in("t", 0.0, limits::kMaxDuration);
    if (ev.kind == "touchdown") {
      ev.leg = event_leg(e);
      ev.at = limits::world_point(e.at("at"));
    } else if (ev.kind == "lift") {
      ev.leg = event_leg(e);
      ev.touchdown_t = e.number_in("touchdown_t", 0.0, limits::kMaxDuration);
    }
    out.push_back(ev);
    return true;
  });
  return out;
}

struct RunSummary {
  bool success = false;
  double end_time = 0.0;
  std::optional<double> failure_time;
  std::string failure_reason, failure_leg, motion_type, gait_mode;
  double speed = 0.0;
  std::shared_ptr<const Terrain> terrain;  ///< config.terrain, when the run had one
  nlohmann::json robot;                    ///< config.robot, when present
};

std::vector<std::string> robot_joint_names(const nlohmann::json& robot, const std::string& path) {
  if (robot.is_null()) return {};
  try {
    return parse_robot(robot, path + "#/config/robot").model.joint_names();
  } catch (const ConfigError&) {
    return {};
  }
}

RunSummary read_summary(const std::string& text, const std::string& path, double last_sample_t) {
  const nlohmann::json doc = parse_json_text(text, path);
  const JsonNode root(doc, path, "");
  RunSummary s;
  s.success = root.boolean_or("success", false);
  s.end_time = root.has("end_time") ? root.number_in("end_time", 0.0, limits::kMaxDuration) : last_sample_t;
  if (root.has("failure") && root.at("failure").raw().is_object()) {
    const JsonNode f = root.at("failure");
    s.failure_time = f.has("time") ? f.number_in("time", 0.0, limits::kMaxDuration) : 0.0;
    s.failure_reason = f.string_or("reason", "");
    if (f.has("leg") && !f.at("leg").raw().is_null()) s.failure_leg = f.string("leg");
  }
  const JsonNode config = root.at("config");
  s.motion_type = config.at("motion").string_or("type", "");
  s.speed = config.at("motion").number_or("speed", 0.0);
  s.gait_mode = config.at("gait").string_or("mode", "");
  if (config.has("terrain"))
    s.terrain = std::make_shared<const Terrain>(parse_terrain(config.at("terrain").raw(), path + "#/config/terrain").terrain);
  if (config.has("robot")) s.robot = config.at("robot").raw();
  return s;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> run_drawings(const std::string& dir, const RunTexts& texts) {
  const Timeline timeline = read_timeline(texts.timeline_csv, dir + "/timeline.csv");
  const auto& samples = timeline.samples;
  const RunSummary summary = read_summary(texts.summary_json, dir + "/summary.json", samples.back().t);
  const std::vector<RunEvent> events = read_events(texts.events_jsonl, dir + "/events.jsonl");
  const double t_end = summary.end_time;

  // --- run.svg: top view
  std::array<Vec2, kLegCount> feet{};
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  auto grow = [&](double x, double y) {
    xmin = std::min(xmin, x); xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y);
  };
  for (const Sample& s : samples) grow(s.com_x, s.com_y);
  std::vector<std::pair<int, Vec2>> prints;
  feet = samples.front().feet;
  for (int k = 0; k < kLegCount; ++k) prints.emplace_back(k, feet[static_cast<std::size_t>(k)]);
  std::vector<std::array<Vec2, 3>> supports;
  for (const auto& e : events) {
    if (e.kind == "touchdown") {
      const int k = index(e.leg);
      feet[static_cast<std::size_t>(k)] = e.at;
      prints.emplace_back(k, feet[static_cast<std::size_t>(k)]);
    } else if (e.kind == "lift") {
      const int k = index(e.leg);
      std::array<Vec2, 3> tri;
      int n = 0;
      for (int j = 0; j < kLegCount; ++j)
        if (j != k) tri[static_cast<std::size_t>(n++)] = feet[static_cast<std::size_t>(j)];
      supports.push_back(tri);
    }
  }
  for (const auto& [k, p] : prints) grow(p.x(), p.y());
  const double pad = 0.2, span = std::max(xmax - xmin, ymax - ymin) + 2 * pad;
  const double size = 760, scale = size / span, top = 60;
  const double plot_h = std::max(300.0, (ymax - ymin + 2 * pad) * scale);
  auto X = [&](double x) { return 20 + (x - xmin + pad) * scale; };
  auto Y = [&](double y) { return top + plot_h - (y - ymin + pad) * scale; };
  SvgWriter run(size + 260, plot_h + 110, "crawlsim run: top view");
  const bool success = summary.success;
  const std::string title = std::string(success ? "Run succeeded" : "Run failed") + " — " + summary.motion_type + " at " +
                            f2(summary.speed) + " m/s, " + summary.gait_mode + " gait, " + f2(t_end) + " s";
  run.text((size + 260) / 2, 28, title, 15, "middle", "#222", true);
  if (summary.terrain)
    draw_terrain(run, *summary.terrain, Vec2(xmin - pad, ymin - pad), Vec2(xmax + pad, ymax + pad),
                 [&](const Vec2& p) { return std::make_pair(X(p.x()), Y(p.y())); });
  run.begin_group("support-patterns");
  for (const auto& tri : supports)
    run.polyline({{X(tri[0].x()), Y(tri[0].y())}, {X(tri[1].x()), Y(tri[1].y())}, {X(tri[2].x()), Y(tri[2].y())}}, "#999",
                 0.6, true, "#999", "", 0.04);
  run.end_group();
  run.begin_group("com-path");
  std::vector<std::pair<double, double>> path;
  for (const Sample& s : samples) path.emplace_back(X(s.com_x), Y(s.com_y));
  run.polyline(path, "#222", 2.0);
  run.end_group();
  for (int k = 0; k < kLegCount; ++k) {
    run.begin_group("footprints-" + std::string(leg_name(static_cast<LegId>(k))));
    std::vector<std::pair<double, double>> seq;
    for (const auto& [leg, p] : prints)
      if (leg == k) seq.emplace_back(X(p.x()), Y(p.y()));
    run.polyline(seq, kLegColour[k], 0.8, false, "none", "3,3");
    for (const auto& [x, y] : seq) run.circle(x, y, 3.5, kLegColour[k], kLegColour[k]);
    run.end_group();
  }
  if (!success && summary.failure_time) {
    run.begin_group("failure");
    const Sample& last = samples.back();
    run.polyline({{X(last.com_x) - 9, Y(last.com_y) - 9}, {X(last.com_x) + 9, Y(last.com_y) + 9}}, "#e74c3c", 3.0);
    run.polyline({{X(last.com_x) - 9, Y(last.com_y) + 9}, {X(last.com_x) + 9, Y(last.com_y) - 9}}, "#e74c3c", 3.0);
    run.text(size + 30, 200, "failure at t = " + f2(*summary.failure_time) + " s:", 12, "start", "#a00", true);
    run.text(size + 30, 216, summary.failure_reason, 11, "start", "#a00");
    if (!summary.failure_leg.empty()) run.text(size + 30, 232, "leg " + summary.failure_leg, 11, "start", "#a00");
    run.end_group();
  }
  run.begin_group("legend");
  for (int k = 0; k < kLegCount; ++k) {
    run.circle(size + 36, 80 + 18.0 * k, 4, kLegColour[k], kLegColour[k]);
    run.text(size + 48, 84 + 18.0 * k, std::string(leg_name(static_cast<LegId>(k))) + " footholds in sequence", 11);
  }
  run.line(size + 28, 158, size + 44, 158, "#222", 2.0);
  run.text(size + 48, 162, "CoM path", 11);
  if (summary.terrain) {
    run.rect(size + 28, 188, 14, 12, "none", "#5d4037");
    run.text(size + 48, 198, "forbidden ground (terrain)", 11);
  }
  run.text(size + 30, 180, "grey triangles: support at each lift-off", 11);
  run.line(20, top + plot_h + 30, 20 + scale * 0.5, top + plot_h + 30, "#111", 3.0);
  run.text(20 + scale * 0.25, top + plot_h + 24, "0.5 m", 11, "middle");
  run.end_group();
  std::vector<std::pair<std::string, std::string>> files{{dir + "/run.svg", run.str()}};

  // --- gait.svg: gait diagram, margin and KM; with a body mass the normal forces and, for
  // three-dof legs, the joint torques
  const double W = 900, x0 = 70, pw = 780;
  const double panels_bottom = 500 + (timeline.forces ? 150 : 0) + 130.0 * static_cast<double>(timeline.joints);
  auto T = [&](double t) { return x0 + pw * t / std::max(t_end, 1e-9); };
  SvgWriter g(W, panels_bottom + 60, "crawlsim run: gait diagram");
  g.begin_group("scale");
  g.text(W - 20, 44, "scale: time axis below, 0 to " + f2(t_end) + " s", 10, "end", "#666");
  g.end_group();
  g.text(W / 2, 26,
         std::string("Gait diagram — lifted intervals per leg (bars), stability margin and KM") +
             (timeline.forces ? ", normal forces" : "") + (timeline.torques ? ", joint torques" : ""),
         15, "middle", "#222", true);
  g.begin_group("gait-diagram");
  const std::array<LegId, kLegCount> rows{LegId::LF, LegId::RF, LegId::LR, LegId::RR};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = 50 + 30.0 * static_cast<double>(r);
    g.text(x0 - 8, y + 15, std::string(leg_name(rows[r])), 12, "end", "#222", true);
    g.rect(x0, y, pw, 22, "#ddd", "#fafafa");
    for (const auto& e : events) {
      if (e.kind != "lift" || e.leg != rows[r]) continue;
      const double a = e.t, b = std::min(e.touchdown_t, t_end);
      g.rect(T(a), y + 2, std::max(1.0, T(b) - T(a)), 18, kLegColour[index(rows[r])], kLegColour[index(rows[r])]);
    }
  }
  g.end_group();
  using Series = std::function<double(const Sample&, int)>;
  auto plot = [&](const std::string& id, double top_y, double h, const std::string& label, bool per_leg, const Series& value) {
    double lo = 0.0, hi = 0.0;
    for (const Sample& s : samples)
      for (int k = per_leg ? 0 : -1; k < (per_leg ? kLegCount : 0); ++k) {
        const double v = value(s, k);
        if (!std::isnan(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
      }
    hi = std::max(hi, lo + 1e-3);
    auto V = [&](double v) { return top_y + h - h * (v - lo) / (hi - lo); };
    g.begin_group(id);
    g.rect(x0, top_y, pw, h, "#bbb", "none");
    g.line(x0, V(0.0), x0 + pw, V(0.0), "#999", 1.0, "3,3");
    g.text(x0 - 6, top_y + 10, f2(hi), 10, "end");
    g.text(x0 - 6, top_y + h, f2(lo), 10, "end");
    g.vertical_text(20, top_y + h / 2, label, 11);
    for (int k = per_leg ? 0 : -1; k < (per_leg ? kLegCount : 0); ++k) {
      std::vector<std::pair<double, double>> pts;
      for (const Sample& s : samples) {
        const double v = value(s, k);
        if (std::isnan(v)) {
          g.polyline(pts, k < 0 ? "#222" : kLegColour[k], 1.2);
          pts.clear();
          continue;
        }
        pts.emplace_back(T(s.t), V(v));
      }
      g.polyline(pts, k < 0 ? "#222" : kLegColour[k], 1.2);
    }
    g.end_group();
  };
  plot("stability-margin", 190, 130, "margin [m]", false, [](const Sample& s, int) { return s.margin; });
  plot("kinematic-margins", 350, 130, "KM [m]", true, [](const Sample& s, int k) { return s.km[static_cast<std::size_t>(k)]; });
  double y = 500;
  if (timeline.forces) {
    plot("normal-forces", y, 120, "f_z [N]", true, [](const Sample& s, int k) { return s.fz[static_cast<std::size_t>(k)]; });
    y += 150;
  }
  const std::vector<std::string> joint_names =
      timeline.joints > 0 ? robot_joint_names(summary.robot, dir + "/summary.json") : std::vector<std::string>{};
  for (std::size_t j = 0; j < timeline.joints; ++j) {
    const std::string number = std::to_string(j + 1);
    const std::string name = j < joint_names.size() ? joint_names[j] : "joint " + number;
    std::string id = "torque-" + name, words = name;
    std::replace_if(id.begin(), id.end(), [](char c) { return c == '_' || c == ' '; }, '-');
    std::replace(words.begin(), words.end(), '_', ' ');
    plot(id, y, 100, words + " τ" + number + " [N·m]", true,
         [j](const Sample& s, int k) { return s.tau[static_cast<std::size_t>(k)][j]; });
    y += 130;
  }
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
  files.emplace_back(dir + "/gait.svg", g.str());
  return files;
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
