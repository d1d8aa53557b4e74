// SPDX-License-Identifier: MIT
#include "crawlsim/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/config_error.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

constexpr double kMaxReportVmax = 1e6;

/// Grid spacing of a speed or radius axis: `base` up to 10 lines, coarser beyond.
double axis_step(double top, double base) { return base * std::max(1.0, std::ceil(top / (10.0 * base))); }

std::string f2(double v) { return format_double(v, "%.2f"); }

constexpr std::array<const char*, 7> kActuatorColumns{
    "peak_normal_force_N",   "max_friction_coefficient", "peak_torque_hip_yaw_Nm", "peak_torque_hip_pitch_Nm",
    "peak_torque_knee_Nm",   "peak_joint_speed_rad_s",   "peak_power_W"};

std::string actuator_section(const std::string& motion, const std::vector<MaxVelocityRow>& rows) {
  std::string out;
  for (const std::string gait : {"wave", "random", "periodic"}) {
    std::array<double, 7> env;
    env.fill(std::nan(""));
    int curves = 0;
    double fastest = 0.0, fastest_param = 0.0;
    for (const auto& r : rows) {
      if (r.gait != gait || std::isnan(r.actuators[0])) continue;
      ++curves;
      if (r.max_success > fastest) {
        fastest = r.max_success;
        fastest_param = r.param;
      }
      for (std::size_t k = 0; k < env.size(); ++k)
        if (!std::isnan(r.actuators[k]) && !(r.actuators[k] <= env[k])) env[k] = r.actuators[k];
    }
    if (curves == 0) continue;
    auto cell = [&](std::size_t k, const char* fmt) { return std::isnan(env[k]) ? std::string("—") : format_double(env[k], fmt); };
    const std::string param = motion == "crab" ? f2(fastest_param * 180.0 / kPi) + "°" : "r = " + f2(fastest_param) + " m";
    out += "| " + gait + " | " + std::to_string(curves) + " | " + f2(fastest) + " m/s (" + param + ") | " + cell(0, "%.1f") +
           " | " + cell(1, "%.3f") + " | " + cell(2, "%.2f") + " | " + cell(3, "%.2f") + " | " + cell(4, "%.2f") + " | " +
           cell(5, "%.2f") + " | " + cell(6, "%.1f") + " |\n";
  }
  if (out.empty()) return out;
  return "\n## Actuator requirements — " + motion +
         "\n\nLargest value over the fastest successful run of every curve (crab angle or radius) of the sweep; the "
         "robot's body.mass is an example value unless the robot file says otherwise. Torques need three-dof legs.\n\n"
         "| gait | curves with a success | fastest run | peak normal force [N] | friction coefficient needed | peak hip-yaw torque [N·m] | "
         "peak hip-pitch torque [N·m] | peak knee torque [N·m] | peak joint speed [rad/s] | peak joint power [W] |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n" +
         out;
}

std::vector<MaxVelocityRow> of_gait(const std::vector<MaxVelocityRow>& rows, const std::string& gait) {
  std::vector<MaxVelocityRow> out;
  for (const auto& r : rows)
    if (r.gait == gait && r.direction == "left") out.push_back(r);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.param < b.param; });
  return out;
}

void legend(SvgWriter& svg, double x, double y, bool paper, const std::string& paper_label = "paper, wave gait") {
  svg.begin_group("legend");
  svg.rect(x - 8, y - 16, 210, paper ? 106 : 88, "#999", "white");
  svg.line(x, y, x + 24, y, SvgWriter::kWave, 2.5);
  svg.text(x + 30, y + 4, "wave gait (crawlsim)");
  svg.line(x, y + 18, x + 24, y + 18, SvgWriter::kRandom, 2.5);
  svg.text(x + 30, y + 22, "random gait (crawlsim)");
  svg.line(x, y + 36, x + 24, y + 36, SvgWriter::kPeriodic, 2.5);
  svg.text(x + 30, y + 40, "periodic wave gait (baseline)");
  svg.line(x, y + 54, x + 24, y + 54, SvgWriter::kTheory, 1.5, "6,4");
  svg.text(x + 30, y + 58, "V_max, eqs. (2)+(4)");
  if (paper) {
    svg.circle(x + 12, y + 72, 5, SvgWriter::kPaper, "#f1c40f", 1.5);
    svg.text(x + 30, y + 76, paper_label);
  }
  svg.end_group();
}

}  // namespace

std::vector<MaxVelocityRow> read_max_velocity(const std::string& path) {
  const CsvTable csv = CsvTable::load(path);
  const bool crab = csv.has_column("crab_angle_rad");
  const std::size_t c_param = csv.column(crab ? "crab_angle_rad" : "radius_m");
  const std::size_t c_gait = csv.column("gait"), c_dir = csv.column("direction"), c_max = csv.column("max_success_speed_mps"),
                    c_cont = csv.column("max_contiguous_speed_mps"), c_reason = csv.column("first_failure_reason"),
                    c_motion = csv.column("motion"), c_vmax = csv.column("vmax_eq4_mps");
  auto bounded = [&](std::size_t r, std::size_t c, double lo, double hi) {
    const double v = csv.number(r, c);
    if (v < lo || v > hi) csv.fail(r, c, "must be " + limits::range_text(lo, hi) + ", found " + csv.text(r, c));
    return v;
  };
  std::optional<std::size_t> c_alpha;
  if (csv.has_column("vmax_alpha_mps")) c_alpha = csv.column("vmax_alpha_mps");
  std::array<std::optional<std::size_t>, kActuatorColumns.size()> c_act;
  for (std::size_t k = 0; k < kActuatorColumns.size(); ++k)
    if (csv.has_column(kActuatorColumns[k])) c_act[k] = csv.column(kActuatorColumns[k]);
  if (csv.rows() == 0) throw ConfigError(path, "", "no rows after the header (an unfinished or truncated sweep?)");
  std::vector<MaxVelocityRow> rows;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    MaxVelocityRow r;
    r.motion = csv.text(i, c_motion);
    r.gait = csv.text(i, c_gait);
    r.direction = csv.text(i, c_dir);
    r.param = crab ? bounded(i, c_param, -limits::kMaxAngle, limits::kMaxAngle)
                   : bounded(i, c_param, limits::kMinRadius, limits::kMaxRadius);
    r.max_success = bounded(i, c_max, 0.0, limits::kMaxSpeed);
    r.max_contiguous = bounded(i, c_cont, 0.0, limits::kMaxSpeed);
    r.first_failure_reason = csv.text(i, c_reason);
    r.vmax = bounded(i, c_vmax, 0.0, kMaxReportVmax);
    if (c_alpha)
      if (const auto v = csv.number_or_empty(i, *c_alpha)) {
        if (*v < 0.0 || *v > kMaxReportVmax) csv.fail(i, *c_alpha, "must be " + limits::range_text(0.0, kMaxReportVmax));
        r.vmax_alpha = *v;
      }
    for (std::size_t k = 0; k < kActuatorColumns.size(); ++k)
      r.actuators[k] = c_act[k] ? csv.number_or_empty(i, *c_act[k]).value_or(std::nan("")) : std::nan("");
    rows.push_back(r);
  }
  return rows;
}

std::string polar_speed_figure(const std::vector<MaxVelocityRow>& rows, double vmax, const VmaxCurve& curve) {
  const double W = 640, H = 600, cx = 300, cy = 310, R = 240;
  const double vscale = std::max(1.1, std::ceil(vmax * 4.0 + 0.01) / 4.0);
  SvgWriter svg(W, H, "Fig. 13a: maximum stable speed against crab angle");
  svg.text(W / 2, 28, "Fig. 13a — max. stable speed [m/s] vs crab angle (straight)", 15, "middle", "#222", true);
  svg.begin_group("grid");
  for (double v = axis_step(vscale, 0.25); v <= vscale + 1e-9; v += axis_step(vscale, 0.25)) {
    svg.circle(cx, cy, R * v / vscale, SvgWriter::kGrid, "none");
    svg.text(cx + 4, cy - R * v / vscale - 3, f2(v) + " m/s", 10, "start", "#777");
  }
  for (int deg = 0; deg < 360; deg += 45) {
    const double a = deg * kPi / 180.0;
    svg.line(cx, cy, cx + R * std::cos(a), cy - R * std::sin(a), SvgWriter::kGrid);
    svg.text(cx + (R + 18) * std::cos(a), cy - (R + 18) * std::sin(a) + 4, std::to_string(deg) + "°", 11, "middle");
  }
  svg.text(cx + R + 18, cy + 20, "forward (+x)", 10, "middle", "#777");
  svg.end_group();
  svg.begin_group("vmax");
  if (curve.empty()) {
    svg.circle(cx, cy, R * vmax / vscale, SvgWriter::kTheory, "none", 1.5, "6,4");
  } else {
    std::vector<std::pair<double, double>> seg;
    auto flush = [&] {
      if (seg.size() > 1) svg.polyline(seg, SvgWriter::kTheory, 1.5, false, "none", "6,4");
      seg.clear();
    };
    for (std::size_t i = 0; i <= curve.size(); ++i) {
      const auto& [a, v] = curve[i % curve.size()];
      if (!v) {
        flush();
        continue;
      }
      const double rr = R * std::min(*v, vscale) / vscale;
      seg.emplace_back(cx + rr * std::cos(a), cy - rr * std::sin(a));
    }
    flush();
    svg.text(12, H - 6, "dashed: V_max(α), eqs. (2)+(4) along α; gaps where the theory does not apply", 10, "start",
             SvgWriter::kTheory);
  }
  svg.end_group();
  for (const std::string gait : {"periodic", "wave", "random"}) {
    const auto g = of_gait(rows, gait);
    if (g.empty()) continue;
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : g) pts.emplace_back(cx + R * r.max_success / vscale * std::cos(r.param),
                                             cy - R * r.max_success / vscale * std::sin(r.param));
    svg.begin_group("gait-" + gait);
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    svg.polyline(pts, colour, 2.5, true, colour, "", 0.12);
    for (const auto& [x, y] : pts) svg.circle(x, y, 2.5, colour, colour);
    svg.end_group();
  }
  svg.begin_group("paper");
  for (const auto& [v, deg] : {std::pair<double, double>{0.4, 0.0}, {0.75, 45.0}}) {
    const double a = deg * kPi / 180.0;
    svg.circle(cx + R * v / vscale * std::cos(a), cy - R * v / vscale * std::sin(a), 5, SvgWriter::kPaper, "#f1c40f", 1.5);
  }
  svg.end_group();
  legend(svg, W - 215, H - 100, true);
  return svg.str();
}

std::string radius_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::string& title, bool mark_paper_turns) {
  const double W = 640, H = 520, x0 = 70, y0 = 360, pw = 520, ph = 300;
  double rmax = 0.5, vtop = 0.5;
  const double vmax = rows.empty() ? 0.0 : rows.front().vmax;
  vtop = std::max(vtop, vmax);
  for (const auto& r : rows) {
    rmax = std::max(rmax, r.param);
    vtop = std::max(vtop, r.max_success);
  }
  vtop = std::ceil(vtop * 4.0 + 0.01) / 4.0;
  rmax = std::ceil(rmax);
  auto X = [&](double r) { return x0 + pw * r / rmax; };
  auto Y = [&](double v) { return y0 - ph * v / vtop; };
  SvgWriter svg(W, H, title);
  svg.text(W / 2, 28, title, 15, "middle", "#222", true);
  svg.begin_group("axes");
  for (double v = 0; v <= vtop + 1e-9; v += axis_step(vtop, 0.25)) {
    svg.line(x0, Y(v), x0 + pw, Y(v), SvgWriter::kGrid);
    svg.text(x0 - 8, Y(v) + 4, f2(v), 11, "end");
  }
  for (double r = 0; r <= rmax + 1e-9; r += axis_step(rmax, 0.5)) {
    svg.line(X(r), y0, X(r), y0 - ph, SvgWriter::kGrid);
    svg.text(X(r), y0 + 18, f2(r), 11, "middle");
  }
  svg.line(x0, y0, x0 + pw, y0, "#222", 1.5);
  svg.line(x0, y0, x0, y0 - ph, "#222", 1.5);
  svg.text(x0 + pw / 2, y0 + 40, "turn radius of the CoM path [m]", 12, "middle");
  svg.vertical_text(24, y0 - ph / 2, "max. stable speed [m/s]", 12);
  svg.end_group();
  svg.begin_group("vmax");
  svg.line(x0, Y(vmax), x0 + pw, Y(vmax), SvgWriter::kTheory, 1.5, "6,4");
  svg.text(x0 + pw - 4, Y(vmax) - 6, "eq. (4) V_max (straight motion) " + f2(vmax) + " m/s", 10, "end", SvgWriter::kTheory);
  svg.end_group();
  if (mark_paper_turns) {
    svg.begin_group("paper");
    svg.polyline({{X(0.45), Y(0.1)}, {X(rmax), Y(0.1)}}, SvgWriter::kPaper, 1.5, false, "none", "2,3");
    svg.circle(X(0.45), Y(0.1), 5, SvgWriter::kPaper, "#f1c40f", 1.5);
    svg.text(X(0.45) + 8, Y(0.1) - 8, "paper: >= 0.1 m/s for r > 0.45 m", 11);
    svg.end_group();
  }
  for (const std::string gait : {"periodic", "wave", "random"}) {
    const auto g = of_gait(rows, gait);
    if (g.empty()) continue;
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : g) pts.emplace_back(X(r.param), Y(r.max_success));
    svg.begin_group("gait-" + gait);
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    svg.polyline(pts, colour, 2.5);
    for (const auto& [x, y] : pts) svg.circle(x, y, 3, colour, colour);
    svg.end_group();
  }
  legend(svg, x0 + pw - 210, y0 + 58, mark_paper_turns, "paper (turns)");
  return svg.str();
}

std::string write_report(const std::string& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, std::vector<MaxVelocityRow>> panels;
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (fs::exists(dir + "/" + m + "/max_velocity.csv")) panels[m] = read_max_velocity(dir + "/" + m + "/max_velocity.csv");
  if (panels.empty()) throw UsageError(dir + " holds no sweep results ({crab,turn,crab-turn}/max_velocity.csv)");
  double vmax_geom = 0.0, vmax_paper = (0.51 - 0.08) / (3 * 0.14), periodic_top = 0.0;
  std::string robot_line;
  VmaxCurve curve;
  if (fs::exists(dir + "/vmax.json")) {
    const auto j = load_json_file(dir + "/vmax.json");
    const JsonNode root(j, dir + "/vmax.json", "");
    const JsonNode robot_v = root.at("robot").at("V");
    if (!robot_v.raw().is_null()) vmax_geom = robot_v.as_number_in(0.0, kMaxReportVmax);
    vmax_paper = root.at("paper_eq5").number_in("V", 0.0, kMaxReportVmax);
    periodic_top = root.number_in_or("periodic_top_speed", 0.0, 0.0, kMaxReportVmax);
    if (j.contains("robot_file")) {
      const std::string name = root.has("robot_name") ? root.string("robot_name") : std::string("robot");
      const std::string description = root.has("robot_description") ? root.string("robot_description") : std::string();
      robot_line = "Robot: `" + name + "` from `" + root.string("robot_file") + "`" + (description.empty() ? "" : " — " + description);
    }
    if (j.contains("crab_angle_curve")) {
      const JsonNode pts = root.at("crab_angle_curve");
      const std::size_t n = pts.array_size();
      if (n > 3600) pts.fail("at most 3600 points");
      for (std::size_t k = 0; k < n; ++k) {
        const JsonNode p = pts.at(k);
        const JsonNode v = p.at("V");
        curve.emplace_back(p.number_in("crab_angle_deg", -360.0, 360.0) * kPi / 180.0,
                           v.raw().is_null() ? std::nullopt : std::optional<double>(v.as_number_in(0.0, kMaxReportVmax)));
      }
    }
  } else {
    for (const auto& [m, rows] : panels)
      if (!rows.empty()) vmax_geom = rows.front().vmax;
  }
  std::string figs;
  auto best = [](const std::vector<MaxVelocityRow>& rows, const std::string& gait, double* at) {
    double b = 0.0;
    for (const auto& r : rows)
      if (r.gait == gait && r.max_success > b) {
        b = r.max_success;
        if (at) *at = r.param;
      }
    return b;
  };
  auto at_angle = [](const std::vector<MaxVelocityRow>& rows, const std::string& gait, double deg) {
    for (const auto& r : rows)
      if (r.gait == gait && std::abs(r.param - deg * kPi / 180.0) < 1e-6) return f2(r.max_success) + " m/s";
    return std::string("(not swept)");
  };
  auto turn_threshold = [](const std::vector<MaxVelocityRow>& rows, const std::string& gait) {
    const auto g = of_gait(rows, gait);
    double from = -1.0;
    for (auto it = g.rbegin(); it != g.rend(); ++it) {
      if (it->max_success + 1e-9 < 0.1) break;
      from = it->param;
    }
    return from < 0 ? std::string("never (no radius holds 0.1 m/s up to the largest)") : "r >= " + f2(from) + " m";
  };
  std::string md = "# crawlsim reproduction of Dresscher et al. (SIMPAR 2014), Fig. 13 and eq. (5)\n\n";
  if (robot_line.empty() && fs::exists(dir + "/crab/sweep.json")) {
    const auto j = load_json_file(dir + "/crab/sweep.json");
    const JsonNode r = JsonNode(j, dir + "/crab/sweep.json", "").at("inputs").at("robot");
    const std::string description = r.has("description") ? r.string("description") : std::string();
    robot_line = "Robot: `" + (r.has("name") ? r.string("name") : std::string("robot")) + "`" +
                 (description.empty() ? "" : " — " + description);
  }
  if (!robot_line.empty() && robot_line.back() != '.') robot_line += ".";
  md += (robot_line.empty() ? std::string("Robot: as given in each sweep's sweep.json.") : robot_line) + "\n\n";
  md += "Maximum speed = the highest grid "
        "speed whose 25-s run succeeded (success need not be monotone in speed; `max_velocity.csv` also gives the highest "
        "speed below which every grid speed succeeded).\n\n";
  md += "| quantity | paper | crawlsim |\n|---|---|---|\n";
  md += "| theoretical V_max, eq. (5) (l_step 0.51, t_step 0.14, a 0.08) | 1 m/s | " + f2(vmax_paper) + " m/s |\n";
  md += "| V_max from the robot geometry, eqs. (2)+(4) | — | " + f2(vmax_geom) + " m/s |\n";
  if (panels.count("crab")) {
    const auto& c = panels["crab"];
    double at = 0.0;
    const double wmax = best(c, "wave", &at);
    md += "| wave gait, straight forward (crab angle 0) | 0.4 m/s (40 %) | " + at_angle(c, "wave", 0) + " |\n";
    md += "| wave gait, crab angle π/4 | 0.75 m/s (75 %) | " + at_angle(c, "wave", 45) + " |\n";
    md += "| wave gait, best crab angle | 0.75 m/s at π/4 | " + f2(wmax) + " m/s at " + f2(at * 180 / kPi) + "° (" +
          f2(100 * wmax / vmax_geom) + " % of V_max) |\n";
    md += "| random gait, straight motion | poor | forward " + at_angle(c, "random", 0) + ", best " + f2(best(c, "random", nullptr)) + " m/s |\n";
    bool periodic = false;
    for (const auto& r : c) periodic = periodic || r.gait == "periodic";
    if (periodic) {
      double v0 = 0.0;
      for (const auto& r : c)
        if (r.gait == "periodic" && std::abs(r.param) < 1e-9) v0 = r.max_success;
      md += "| periodic wave gait (McGhee–Frank baseline), forward | — | periodic wave gait reaches " + f2(v0) + " m/s forward (" +
            f2(100 * v0 / vmax_geom) + " % of V_max)" +
            (periodic_top > 0 ? "; its β = 3/4 limit with the CoM centred is " + f2(periodic_top) + " m/s" : std::string()) + " |\n";
    }
    write_file_atomic(dir + "/fig13a.svg", polar_speed_figure(c, vmax_geom, curve));
    figs += "fig13a.svg ";
  }
  if (panels.count("turn")) {
    const auto& t = panels["turn"];
    md += "| normal turns hold 0.1 m/s | for r > 0.45 m | wave: " + turn_threshold(t, "wave") + "; random: " +
          turn_threshold(t, "random") + " |\n";
    md += "| normal turns: better gait | random | wave best " + f2(best(t, "wave", nullptr)) + " m/s, random best " +
          f2(best(t, "random", nullptr)) + " m/s |\n";
    write_file_atomic(dir + "/fig13b.svg", radius_speed_figure(t, "Fig. 13b — normal turn: maximum stable speed against radius", true));
    figs += "fig13b.svg ";
  }
  if (panels.count("crab-turn")) {
    const auto& t = panels["crab-turn"];
    int irregular = 0;
    for (const auto& r : t) irregular += r.max_success > r.max_contiguous + 1e-9;
    md += "| crab turns | too unpredictable to be useful | wave best " + f2(best(t, "wave", nullptr)) + " m/s, random best " +
          f2(best(t, "random", nullptr)) + " m/s; " + std::to_string(irregular) + " of " + std::to_string(t.size()) +
          " curves non-monotone in speed |\n";
    write_file_atomic(dir + "/fig13c.svg", radius_speed_figure(t, "Fig. 13c — crab turn: maximum stable speed against radius", false));
    figs += "fig13c.svg ";
  }
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (panels.count(m)) md += actuator_section(m, panels[m]);
  md += "\nFigures: " + figs + "\n\nThe per-run results are in `*/runs.csv`, the per-curve maxima in `*/max_velocity.csv`.\n";
  for (const std::string f : {"fig13a.svg", "fig13b.svg", "fig13c.svg"})
    if (figs.find(f) != std::string::npos) md += "\n![" + f + "](" + f + ")\n";
  write_file_atomic(dir + "/report.md", md);

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crawlsim report</title>\n"
                     "<style>body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:900px;margin:2em auto;color:#222}"
                     "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 8px;text-align:left}"
                     "th{background:#eee}img{max-width:100%;margin:1em 0;border:1px solid #ddd}</style></head><body>\n";
  std::istringstream lines(md);
  std::string l;
  bool in_table = false, header = true;
  while (std::getline(lines, l)) {
    if (l.rfind("|---", 0) == 0) continue;
    if (l.rfind("| ", 0) == 0) {
      if (!in_table) { html += "<table>\n"; in_table = true; header = true; }
      std::string row = "<tr>";
      std::stringstream cells(l.substr(2, l.size() - 4));
      std::string cell;
      while (std::getline(cells, cell, '|')) {
        const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        const std::string c = a == std::string::npos ? "" : cell.substr(a, b - a + 1);
        row += std::string(header ? "<th>" : "<td>") + xml_escape(c) + (header ? "</th>" : "</td>");
      }
      html += row + "</tr>\n";
      header = false;
      continue;
    }
    if (in_table) { html += "</table>\n"; in_table = false; }
    if (l.rfind("# ", 0) == 0) html += "<h1>" + xml_escape(l.substr(2)) + "</h1>\n";
    else if (l.rfind("## ", 0) == 0) html += "<h2>" + xml_escape(l.substr(3)) + "</h2>\n";
    else if (l.rfind("![", 0) == 0) {
      const auto p = l.find("](");
      const std::string src = l.substr(p + 2, l.size() - p - 3);
      html += "<img src=\"" + xml_escape(src) + "\" alt=\"" + xml_escape(src) + "\">\n";
    } else if (!l.empty()) html += "<p>" + xml_escape(l) + "</p>\n";
  }
  if (in_table) html += "</table>\n";
  html += "</body></html>\n";
  write_file_atomic(dir + "/report.html", html);
  return dir + "/report.html";
}

}  // namespace crawlsim
