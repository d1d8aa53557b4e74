// SPDX-License-Identifier: MIT
#include "crawlsim/report/run_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <limits>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/config_error.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

constexpr const char* kLegColour[kLegCount] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad"};

struct Sample {
  double t, com_x, com_y, margin;
  std::array<double, kLegCount> km;
  std::array<Vec2, kLegCount> feet;
  std::array<double, kLegCount> fz;                  ///< NaN when the run has no forces
  std::array<std::array<double, 3>, kLegCount> tau;  ///< NaN when absent
};

struct Timeline {
  std::vector<Sample> samples;
  bool forces = false, torques = false;
};

std::string f2(double v) { return format_double(std::abs(v) < 0.005 ? 0.0 : v, "%.2f"); }

double field(const std::vector<std::string>& f, std::optional<std::size_t> i) {
  if (!i || *i >= f.size() || f[*i].empty()) return std::nan("");
  return std::stod(f[*i]);
}

Timeline read_timeline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) header.push_back(c);
  }
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return std::nullopt;
    return static_cast<std::size_t>(it - header.begin());
  };
  std::array<std::optional<std::size_t>, kLegCount> c_fz;
  std::array<std::array<std::optional<std::size_t>, 3>, kLegCount> c_tau;
  Timeline out;
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const std::string n(leg_name(leg));
    c_fz[i] = column(n + "_fz");
    out.forces = out.forces || c_fz[i].has_value();
    for (std::size_t k = 0; k < 3; ++k) {
      c_tau[i][k] = column(n + "_tau" + std::to_string(k + 1));
      out.torques = out.torques || c_tau[i][k].has_value();
    }
  }
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    while (f.size() < std::max<std::size_t>(23, header.size())) f.emplace_back();
    Sample s{std::stod(f[0]), std::stod(f[3]), std::stod(f[4]), std::stod(f[18]), {}, {}, {}, {}};
    for (std::size_t k = 0; k < kLegCount; ++k) s.feet[k] = Vec2(std::stod(f[6 + 3 * k]), std::stod(f[7 + 3 * k]));
    for (int k = 0; k < kLegCount; ++k)
      s.km[static_cast<std::size_t>(k)] = f[19 + static_cast<std::size_t>(k)].empty() ? std::nan("") : std::stod(f[19 + static_cast<std::size_t>(k)]);
    for (std::size_t k = 0; k < kLegCount; ++k) {
      s.fz[k] = field(f, c_fz[k]);
      for (std::size_t j = 0; j < 3; ++j) s.tau[k][j] = field(f, c_tau[k][j]);
    }
    out.samples.push_back(s);
  }
  return out;
}

}  // namespace

void draw_run(const std::string& dir) {
  const Timeline timeline = read_timeline(dir + "/timeline.csv");
  const auto& samples = timeline.samples;
  const nlohmann::json summary = load_json_file(dir + "/summary.json");
  std::ifstream ev(dir + "/events.jsonl");
  if (!ev) throw ConfigError(dir + "/events.jsonl", "", "cannot open file");
  std::vector<nlohmann::json> events;
  std::string line;
  while (std::getline(ev, line)) events.push_back(nlohmann::json::parse(line));
  if (samples.empty()) throw UsageError(dir + "/timeline.csv has no samples");
  const double t_end = summary.value("end_time", samples.back().t);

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
    const std::string kind = e["event"];
    if (kind == "touchdown") {
      const int k = index(*parse_leg(e["leg"].get<std::string>()));
      feet[static_cast<std::size_t>(k)] = Vec2(e["at"][0].get<double>(), e["at"][1].get<double>());
      prints.emplace_back(k, feet[static_cast<std::size_t>(k)]);
    } else if (kind == "lift") {
      const int k = index(*parse_leg(e["leg"].get<std::string>()));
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
  const bool success = summary.value("success", false);
  const std::string title = std::string(success ? "Run succeeded" : "Run failed") + " — " +
                            summary["config"]["motion"].value("type", std::string()) + " at " +
                            f2(summary["config"]["motion"].value("speed", 0.0)) + " m/s, " +
                            summary["config"]["gait"].value("mode", std::string()) + " gait, " + f2(t_end) + " s";
  run.text((size + 260) / 2, 28, title, 15, "middle", "#222", true);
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
  if (!success && summary.contains("failure") && summary["failure"].is_object()) {
    run.begin_group("failure");
    const Sample& last = samples.back();
    run.polyline({{X(last.com_x) - 9, Y(last.com_y) - 9}, {X(last.com_x) + 9, Y(last.com_y) + 9}}, "#e74c3c", 3.0);
    run.polyline({{X(last.com_x) - 9, Y(last.com_y) + 9}, {X(last.com_x) + 9, Y(last.com_y) - 9}}, "#e74c3c", 3.0);
    const auto& f = summary["failure"];
    run.text(size + 30, 200, "failure at t = " + f2(f.value("time", 0.0)) + " s:", 12, "start", "#a00", true);
    run.text(size + 30, 216, f.value("reason", std::string()), 11, "start", "#a00");
    if (f["leg"].is_string()) run.text(size + 30, 232, "leg " + f["leg"].get<std::string>(), 11, "start", "#a00");
    run.end_group();
  }
  run.begin_group("legend");
  for (int k = 0; k < kLegCount; ++k) {
    run.circle(size + 36, 80 + 18.0 * k, 4, kLegColour[k], kLegColour[k]);
    run.text(size + 48, 84 + 18.0 * k, std::string(leg_name(static_cast<LegId>(k))) + " footholds in sequence", 11);
  }
  run.line(size + 28, 158, size + 44, 158, "#222", 2.0);
  run.text(size + 48, 162, "CoM path", 11);
  run.text(size + 30, 180, "grey triangles: support at each lift-off", 11);
  run.line(20, top + plot_h + 30, 20 + scale * 0.5, top + plot_h + 30, "#111", 3.0);
  run.text(20 + scale * 0.25, top + plot_h + 24, "0.5 m", 11, "middle");
  run.end_group();
  write_file_atomic(dir + "/run.svg", run.str());

  // --- gait.svg: gait diagram, margin and KM; with a body mass the normal forces and, for
  // three-dof legs, the joint torques
  const double W = 900, x0 = 70, pw = 780;
  const double panels_bottom = 500 + (timeline.forces ? 150 : 0) + (timeline.torques ? 3 * 130 : 0);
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
      if (e["event"] != "lift" || e["leg"] != std::string(leg_name(rows[r]))) continue;
      const double a = e["t"].get<double>(), b = std::min(e["touchdown_t"].get<double>(), t_end);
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
  if (timeline.torques)
    for (std::size_t j = 0; j < 3; ++j) {
      static const std::array<const char*, 3> id{"torque-hip-yaw", "torque-hip-pitch", "torque-knee"};
      static const std::array<const char*, 3> label{"hip yaw τ1 [N·m]", "hip pitch τ2 [N·m]", "knee τ3 [N·m]"};
      plot(id[j], y, 100, label[j], true, [j](const Sample& s, int k) { return s.tau[static_cast<std::size_t>(k)][j]; });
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
  write_file_atomic(dir + "/gait.svg", g.str());
}

}  // namespace crawlsim
