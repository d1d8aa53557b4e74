// SPDX-License-Identifier: MIT
#include "crawlsim/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/report/markdown_html.hpp"
#include "crawlsim/report/robot_drawing.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

constexpr double kMaxReportVmax = 1e6;
constexpr double kMaxReportSeconds = 1e9;     ///< wall times in provenance.json [s]
constexpr std::size_t kMaxReportText = 4096;  ///< longer texts from input files are cut

std::string one_line(std::string text) {
  if (text.size() > kMaxReportText) {
    std::size_t cut = kMaxReportText;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "…";
  }
  for (char& ch : text)
    if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
  return text;
}

/// `text` as one Markdown code span that no backtick, line break or (in a table cell) pipe inside
/// it can end early.
std::string md_code(const std::string& raw, bool in_table = false) {
  std::string text = one_line(raw);
  std::size_t run = 0, longest = 0;
  for (char ch : text) longest = std::max(longest, run = ch == '`' ? run + 1 : 0);
  if (in_table) {
    std::string escaped;
    for (char ch : text) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
    text = escaped;
  }
  const std::string fence(longest + 1, '`');
  const bool pad = !text.empty() && (text.front() == '`' || text.back() == '`');
  return fence + (pad ? " " : "") + text + (pad ? " " : "") + fence;
}

/// `text` as plain Markdown text on one line: punctuation that would start markup is escaped.
std::string md_text(const std::string& raw) {
  std::string out;
  for (char ch : one_line(raw)) {
    if (std::string("\\`*_[]<>|#!").find(ch) != std::string::npos) out += '\\';
    out += ch;
  }
  return out;
}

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
         "\n\nLargest value over the fastest successful run of every curve (crab angle or radius; with starts, of start 0) of the sweep; the "
         "robot's body.mass is an example value unless the robot file says otherwise. Torques need three-dof legs. The friction "
         "coefficient is the largest |f_t|/f_n of a stance foot; the four-foot force split (docs/model.md, \"Actuator requirements\") leaves "
         "a foot about to be lifted almost no normal force but its share of the horizontal force, so the value grows "
         "without bound near lift-offs: a large one describes that split, not a ground the robot needs.\n\n"
         "| gait | curves with a success | fastest run | peak normal force [N] | friction coefficient needed | peak hip-yaw torque [N·m] | "
         "peak hip-pitch torque [N·m] | peak knee torque [N·m] | peak joint speed [rad/s] | peak joint power [W] |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n" +
         out;
}

/// The gait name in a CSV cell (ConfigError naming file:line and column unless wave, random or periodic).
std::string gait_cell(const CsvTable& csv, std::size_t row, std::size_t col) {
  const std::string& g = csv.text(row, col);
  if (!parse_gait_mode(g)) csv.fail(row, col, "expected wave, random or periodic, found \"" + g + "\"");
  return g;
}

std::vector<MaxVelocityRow> of_gait(const std::vector<MaxVelocityRow>& rows, const std::string& gait) {
  std::vector<MaxVelocityRow> out;
  for (const auto& r : rows)
    if (r.gait == gait && r.direction == "left") out.push_back(r);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.param < b.param; });
  return out;
}

/// The swept radii [m] at which every start of `gait`'s left turn walked at `speed` [m/s], as
/// ranges of consecutive grid radii ("0.50, 2.00–2.50 m"), or why there are none.
std::string turn_radii_holding(const std::vector<SuccessRateRow>& rows, const std::string& gait, double speed) {
  std::vector<std::pair<double, bool>> radii;
  for (const auto& r : rows)
    if (r.gait == gait && r.direction == "left" && std::abs(r.speed - speed) < 1e-9)
      radii.emplace_back(r.param, r.starts > 0 && r.successes == r.starts);
  if (radii.empty()) {
    const bool swept = std::any_of(rows.begin(), rows.end(), [&](const SuccessRateRow& r) { return r.gait == gait; });
    return swept ? "(" + f2(speed) + " m/s not in the speed grid)" : std::string("(not swept)");
  }
  std::sort(radii.begin(), radii.end());
  std::string out;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!radii[i].second) continue;
    std::size_t j = i;
    while (j + 1 < radii.size() && radii[j + 1].second) ++j;
    out += (out.empty() ? "" : ", ") + f2(radii[i].first) + (j > i ? "–" + f2(radii[j].first) : std::string());
    i = j;
  }
  const std::string swept = " of " + f2(radii.front().first) + "–" + f2(radii.back().first) + " m";
  return out.empty() ? "none" + swept : "r = " + out + " m" + swept;
}

/// A Cartesian plot area: origin (x0, y0) in SVG units, pw × ph wide, values 0…x_top, 0…y_top.
struct PlotArea {
  double x0, y0, pw, ph, x_top, y_top;
  double X(double x) const { return x0 + pw * x / x_top; }
  double Y(double y) const { return y0 - ph * y / y_top; }
};

/// Grid lines every x_step / y_step, tick labels (y ticks through `y_text`), axes and labels.
template <class YText>
void draw_axes(SvgWriter& svg, const PlotArea& a, double x_step, double y_step, const std::string& x_label,
               const std::string& y_label, YText y_text) {
  svg.begin_group("axes");
  for (double y = 0; y <= a.y_top + 1e-9; y += y_step) {
    svg.line(a.x0, a.Y(y), a.x0 + a.pw, a.Y(y), SvgWriter::kGrid);
    svg.text(a.x0 - 8, a.Y(y) + 4, y_text(y), 11, "end");
  }
  for (double x = 0; x <= a.x_top + 1e-9; x += x_step) {
    svg.line(a.X(x), a.y0, a.X(x), a.y0 - a.ph, SvgWriter::kGrid);
    svg.text(a.X(x), a.y0 + 18, f2(x), 11, "middle");
  }
  svg.line(a.x0, a.y0, a.x0 + a.pw, a.y0, "#222", 1.5);
  svg.line(a.x0, a.y0, a.x0, a.y0 - a.ph, "#222", 1.5);
  svg.text(a.x0 + a.pw / 2, a.y0 + 40, x_label, 12, "middle");
  svg.vertical_text(a.x0 - 46, a.y0 - a.ph / 2, y_label, 12);
  svg.end_group();
}

bool spread_of(const std::vector<MaxVelocityRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const MaxVelocityRow& r) { return r.spread && r.starts > 1; });
}

std::string spread_note(const std::vector<MaxVelocityRow>& rows) {
  int n = 1;
  for (const auto& r : rows) n = std::max(n, r.starts);
  return "thick: median over " + std::to_string(n) + " starts; band: quartiles; thin dashed: start 0";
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

std::vector<MaxVelocityRow> read_max_velocity(const std::string& path, const std::string& motion) {
  const CsvTable csv = CsvTable::load(path);
  const bool crab = csv.has_column("crab_angle_rad");
  const std::size_t c_param = csv.column(crab ? "crab_angle_rad" : "radius_m");
  const std::size_t c_gait = csv.column("gait"), c_dir = csv.column("direction"), c_max = csv.column("max_success_speed_mps"),
                    c_cont = csv.column("max_contiguous_speed_mps"), c_reason = csv.column("first_failure_reason"),
                    c_motion = csv.column("motion"), c_vmax = csv.column("vmax_eq4_mps");
  std::optional<std::size_t> c_alpha;
  if (csv.has_column("vmax_alpha_mps")) c_alpha = csv.column("vmax_alpha_mps");
  std::array<std::optional<std::size_t>, kActuatorColumns.size()> c_act;
  for (std::size_t k = 0; k < kActuatorColumns.size(); ++k)
    if (csv.has_column(kActuatorColumns[k])) c_act[k] = csv.column(kActuatorColumns[k]);
  constexpr std::array<const char*, 5> kSpread{"max_success_speed_min_mps", "max_success_speed_q1_mps",
                                                "max_success_speed_median_mps", "max_success_speed_q3_mps",
                                                "max_success_speed_max_mps"};
  const bool spread = csv.has_column("samples");
  const bool has_density = csv.has_column("terrain_density");
  const std::size_t c_density = has_density ? csv.column("terrain_density") : 0;
  std::array<std::size_t, 5> c_spread{};
  std::size_t c_starts = 0;
  if (spread) {
    c_starts = csv.column("samples");
    for (std::size_t k = 0; k < 5; ++k) c_spread[k] = csv.column(kSpread[k]);
  }
  if (csv.rows() == 0) throw ConfigError(path, "", "no rows after the header (an unfinished or truncated sweep?)");
  std::vector<MaxVelocityRow> rows;
  std::map<std::tuple<std::string, double, std::string, double>, std::size_t> seen;  // density -1: none
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    MaxVelocityRow r;
    r.motion = csv.text(i, c_motion);
    if (!motion.empty() && r.motion != motion)
      csv.fail(i, c_motion, "expected motion " + motion + " (the folder's name), found \"" + r.motion + "\"");
    r.gait = gait_cell(csv, i, c_gait);
    r.direction = csv.text(i, c_dir);
    if (!motion.empty() && (motion == "crab") != crab)
      csv.fail(i, c_param, std::string("a ") + motion + " sweep has column " + (motion == "crab" ? "crab_angle_rad" : "radius_m"));
    r.param = crab ? csv.number_in(i, c_param, -limits::kMaxAngle, limits::kMaxAngle)
                   : csv.number_in(i, c_param, limits::kMinRadius, limits::kMaxRadius);
    r.max_success = csv.number_in(i, c_max, 0.0, limits::kMaxSpeed);
    r.max_contiguous = csv.number_in(i, c_cont, 0.0, limits::kMaxSpeed);
    if (r.max_contiguous > r.max_success) csv.fail(i, c_cont, "exceeds max_success_speed_mps (" + csv.text(i, c_max) + ")");
    r.first_failure_reason = csv.text(i, c_reason);
    r.vmax = csv.number_in_or_empty(i, c_vmax, 0.0, kMaxReportVmax).value_or(0.0);
    if (c_alpha)
      r.vmax_alpha = csv.number_in_or_empty(i, *c_alpha, 0.0, kMaxReportVmax);
    for (std::size_t k = 0; k < kActuatorColumns.size(); ++k)
      r.actuators[k] = c_act[k] ? csv.number_in_or_empty(i, *c_act[k], 0.0, 1e12).value_or(std::nan("")) : std::nan("");
    if (has_density) r.density = csv.number_in(i, c_density, 0.0, limits::kMaxTerrainDensity);
    if (spread) {
      const double n = csv.number_in(i, c_starts, 1, static_cast<int>(limits::kMaxGridRuns));
      if (n != std::floor(n)) csv.fail(i, c_starts, "expected a whole number of samples");
      r.starts = static_cast<int>(n);
      std::array<double, 5> q{};
      for (std::size_t k = 0; k < 5; ++k) {
        q[k] = csv.number_in(i, c_spread[k], 0.0, limits::kMaxSpeed);
        if (k > 0 && q[k] < q[k - 1]) csv.fail(i, c_spread[k], "quantiles must not decrease (min <= q1 <= median <= q3 <= max)");
      }
      r.spread = q;
    }
    const auto key = std::make_tuple(r.gait, r.param, r.direction, r.density.value_or(-1.0));
    if (const auto [it, fresh] = seen.emplace(key, i); !fresh)
      csv.fail(i, c_param, "repeats the row of line " + std::to_string(it->second + 2) + " (same gait, " +
                               (crab ? "crab angle" : "radius") + ", direction" + (has_density ? ", density" : "") + ")");
    rows.push_back(r);
  }
  return rows;
}

std::vector<SuccessRateRow> read_success_rate(const std::string& path) {
  const CsvTable csv = CsvTable::load(path);
  const bool crab = csv.has_column("crab_angle_rad");
  const std::size_t c_param = csv.column(crab ? "crab_angle_rad" : "radius_m"), c_gait = csv.column("gait"),
                    c_dir = csv.column("direction"), c_speed = csv.column("speed_mps"), c_n = csv.column("samples"),
                    c_ok = csv.column("successes"), c_rate = csv.column("success_rate");
  auto whole = [&](std::size_t r, std::size_t c, int lo, int hi) {
    const double v = csv.number(r, c);
    if (!(v >= lo && v <= hi) || v != std::floor(v)) csv.fail(r, c, "expected a whole number " + limits::range_text(lo, hi) + ", found " + csv.text(r, c));
    return static_cast<int>(v);
  };
  std::vector<SuccessRateRow> rows;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    SuccessRateRow r;
    r.gait = gait_cell(csv, i, c_gait);
    r.direction = csv.text(i, c_dir);
    r.param = csv.number_in(i, c_param, -limits::kMaxRadius, limits::kMaxRadius);
    r.speed = csv.number_in(i, c_speed, 0.0, limits::kMaxSpeed);
    r.starts = whole(i, c_n, 1, static_cast<int>(limits::kMaxGridRuns));
    r.successes = whole(i, c_ok, 0, r.starts);
    if (csv.has_column("terrain_density")) {
      r.density = csv.number_in(i, csv.column("terrain_density"), 0.0, limits::kMaxTerrainDensity);
    }
    if (std::abs(csv.number(i, c_rate) - static_cast<double>(r.successes) / r.starts) > 1e-9)
      csv.fail(i, c_rate, "must be successes / samples");
    rows.push_back(r);
  }
  return rows;
}

std::string success_rate_figure(const std::vector<SuccessRateRow>& rows, double crab_angle, const std::string& title,
                                const std::string& duration) {
  const double W = 640, H = 470, x0 = 70, y0 = 330, pw = 520, ph = 260;
  double vtop = 0.5;
  for (const auto& r : rows) vtop = std::max(vtop, r.speed);
  vtop = std::ceil(vtop * 4.0 + 0.01) / 4.0;
  const PlotArea area{x0, y0, pw, ph, vtop, 1.0};
  auto X = [&](double v) { return area.X(v); };
  auto Y = [&](double p) { return area.Y(p); };
  SvgWriter svg(W, H, title);
  svg.text(W / 2, 28, title, 15, "middle", "#222", true);
  draw_axes(svg, area, axis_step(vtop, 0.1), 0.25, "commanded CoM speed [m/s]", "starts that walk " + duration,
            [](double p) { return format_double(100 * p, "%.0f") + " %"; });
  double lx = x0;
  for (const std::string gait : {"periodic", "wave", "random"}) {
    std::vector<std::pair<double, double>> pts;
    int starts = 0;
    for (const auto& r : rows)
      if (r.gait == gait && r.direction == "left" && std::abs(r.param - crab_angle) < 1e-9) {
        pts.emplace_back(X(r.speed), Y(static_cast<double>(r.successes) / r.starts));
        starts = std::max(starts, r.starts);
      }
    if (pts.empty()) continue;
    std::sort(pts.begin(), pts.end());
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    svg.begin_group("gait-" + gait);
    svg.polyline(pts, colour, 2.0);
    for (const auto& [x, y] : pts) svg.circle(x, y, 2.5, colour, colour);
    svg.line(lx, H - 22, lx + 24, H - 22, colour, 2.5);
    svg.text(lx + 30, H - 18, gait + " (" + std::to_string(starts) + (starts == 1 ? " sample)" : " samples)"), 11);
    svg.end_group();
    lx += 170;
  }
  return svg.str();
}

std::string terrain_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::vector<SuccessRateRow>& success,
                                 const std::string& duration) {
  const double W = 1000, H = 470, pw = 380, ph = 280, y0 = 350;
  double dtop = 0.1, vtop = 0.25, vmin = 1e9;
  for (const auto& r : rows) {
    dtop = std::max(dtop, r.density.value_or(0.0));
    vtop = std::max(vtop, r.spread ? (*r.spread)[4] : r.max_success);
  }
  for (const auto& s : success) vmin = std::min(vmin, s.speed);
  dtop = std::ceil(dtop * 10.0 - 1e-9) / 10.0;
  vtop = std::ceil(vtop * 4.0 + 0.01) / 4.0;
  const PlotArea left{70, y0, pw, ph, dtop, vtop}, right{590, y0, pw, ph, dtop, 1.0};
  SvgWriter svg(W, H, "max stable speed and success rate against forbidden-ground density");
  svg.text(W / 2, 28, "Terrain: max. stable speed and success rate against the density of forbidden cells", 15, "middle", "#222", true);
  draw_axes(svg, left, axis_step(dtop, 0.1), axis_step(vtop, 0.25), "forbidden cells (density)", "max. stable speed [m/s]",
            [](double v) { return f2(v); });
  draw_axes(svg, right, axis_step(dtop, 0.1), 0.25, "forbidden cells (density)",
            "walk " + duration + " at " + f2(vmin < 1e9 ? vmin : 0.0) + " m/s", [](double p) { return format_double(100 * p, "%.0f") + " %"; });
  double lx = 70;
  for (const std::string gait : {"periodic", "wave", "random"}) {
    std::vector<const MaxVelocityRow*> g;
    for (const auto& r : rows)
      if (r.gait == gait && r.density && std::abs(r.param) < 1e-9) g.push_back(&r);
    if (g.empty()) continue;
    std::sort(g.begin(), g.end(), [](const auto* a, const auto* b) { return *a->density < *b->density; });
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    svg.begin_group("gait-" + gait);
    std::vector<std::pair<double, double>> median, band, rate;
    for (const auto* r : g) median.emplace_back(left.X(*r->density), left.Y(r->curve_speed()));
    if (g.front()->spread) {
      for (const auto* r : g) band.emplace_back(left.X(*r->density), left.Y((*r->spread)[3]));
      for (auto it = g.rbegin(); it != g.rend(); ++it) band.emplace_back(left.X(*(*it)->density), left.Y((*(*it)->spread)[1]));
      svg.band({band}, colour, 0.18);
    }
    svg.polyline(median, colour, 2.5);
    for (const auto& [x, y] : median) svg.circle(x, y, 3, colour, colour);
    for (const auto& s : success)
      if (s.gait == gait && s.density && std::abs(s.param) < 1e-9 && s.speed == vmin)
        rate.emplace_back(right.X(*s.density), right.Y(static_cast<double>(s.successes) / s.starts));
    std::sort(rate.begin(), rate.end());
    svg.polyline(rate, colour, 2.5);
    for (const auto& [x, y] : rate) svg.circle(x, y, 3, colour, colour);
    svg.line(lx, H - 22, lx + 24, H - 22, colour, 2.5);
    svg.text(lx + 30, H - 18, gait + (gait == "periodic" ? " (baseline)" : ""), 11);
    svg.end_group();
    lx += 170;
  }
  svg.text(W - 20, H - 18, "line: median over terrain seeds x starts; band: quartiles", 10, "end", SvgWriter::kTheory);
  return svg.str();
}

std::string polar_speed_figure(const std::vector<MaxVelocityRow>& rows, double vmax, const VmaxCurve& curve) {
  const double W = 860, H = 600, cx = 300, cy = 310, R = 240;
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
    if (vmax > 0) svg.circle(cx, cy, R * vmax / vscale, SvgWriter::kTheory, "none", 1.5, "6,4");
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
    auto polar = [&](const auto& speed) {
      std::vector<std::pair<double, double>> pts;
      for (const auto& r : g) pts.emplace_back(cx + R * speed(r) / vscale * std::cos(r.param), cy - R * speed(r) / vscale * std::sin(r.param));
      return pts;
    };
    const auto pts = polar([](const MaxVelocityRow& r) { return r.curve_speed(); });
    svg.begin_group("gait-" + gait);
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    if (spread_of(g)) {
      svg.band({polar([](const MaxVelocityRow& r) { return (*r.spread)[3]; }), polar([](const MaxVelocityRow& r) { return (*r.spread)[1]; })},
               colour, 0.2);
      svg.polyline(polar([](const MaxVelocityRow& r) { return r.max_success; }), colour, 1.2, true, "none", "4,3");
      svg.polyline(pts, colour, 2.5, true);
    } else {
      svg.polyline(pts, colour, 2.5, true, colour, "", 0.12);
    }
    for (const auto& [x, y] : pts) svg.circle(x, y, 2.5, colour, colour);
    svg.end_group();
  }
  if (spread_of(rows)) svg.text(12, H - 20, spread_note(rows), 10, "start", SvgWriter::kTheory);
  svg.begin_group("paper");
  for (const auto& [v, deg] : {std::pair<double, double>{0.4, 0.0}, {0.75, 45.0}}) {
    const double a = deg * kPi / 180.0;
    svg.circle(cx + R * v / vscale * std::cos(a), cy - R * v / vscale * std::sin(a), 5, SvgWriter::kPaper, "#f1c40f", 1.5);
  }
  svg.end_group();
  legend(svg, W - 230, 80, true);
  return svg.str();
}

std::string radius_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::string& title, bool mark_paper_turns) {
  const double W = 640, H = 520, x0 = 70, y0 = 360, pw = 520, ph = 300;
  double rmax = 0.5, vtop = 0.5;
  const double vmax = rows.empty() ? 0.0 : rows.front().vmax;
  vtop = std::max(vtop, vmax);
  for (const auto& r : rows) {
    rmax = std::max(rmax, r.param);
    vtop = std::max({vtop, r.max_success, r.spread ? (*r.spread)[4] : 0.0});
  }
  vtop = std::ceil(vtop * 4.0 + 0.01) / 4.0;
  rmax = std::ceil(rmax);
  const PlotArea area{x0, y0, pw, ph, rmax, vtop};
  auto X = [&](double r) { return area.X(r); };
  auto Y = [&](double v) { return area.Y(v); };
  SvgWriter svg(W, H, title);
  svg.text(W / 2, 28, title, 15, "middle", "#222", true);
  draw_axes(svg, area, axis_step(rmax, 0.5), axis_step(vtop, 0.25), "turn radius of the CoM path [m]", "max. stable speed [m/s]",
            [](double v) { return f2(v); });
  svg.begin_group("vmax");
  if (vmax > 0) {
    svg.line(x0, Y(vmax), x0 + pw, Y(vmax), SvgWriter::kTheory, 1.5, "6,4");
    svg.text(x0 + pw - 4, Y(vmax) - 6, "eq. (4) V_max (straight motion) " + f2(vmax) + " m/s", 10, "end", SvgWriter::kTheory);
  }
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
    std::vector<std::pair<double, double>> pts, start0, band;
    for (const auto& r : g) {
      pts.emplace_back(X(r.param), Y(r.curve_speed()));
      start0.emplace_back(X(r.param), Y(r.max_success));
    }
    svg.begin_group("gait-" + gait);
    const char* colour = gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
    if (spread_of(g)) {
      for (const auto& r : g) band.emplace_back(X(r.param), Y((*r.spread)[3]));
      for (auto it = g.rbegin(); it != g.rend(); ++it) band.emplace_back(X(it->param), Y((*it->spread)[1]));
      svg.band({band}, colour, 0.2);
      svg.polyline(start0, colour, 1.2, false, "none", "4,3");
    }
    svg.polyline(pts, colour, 2.5);
    for (const auto& [x, y] : pts) svg.circle(x, y, 3, colour, colour);
    svg.end_group();
  }
  legend(svg, x0 + pw - 210, y0 + 58, mark_paper_turns, "paper (turns)");
  if (spread_of(rows)) svg.text(12, H - 6, spread_note(rows), 10, "start", SvgWriter::kTheory);
  return svg.str();
}

namespace {

constexpr const char* kMotions[] = {"crab", "turn", "crab-turn", "terrain"};

/// The first sweep of DIR (crab, turn, crab-turn): its spec file, or "" when none has one.
std::string first_spec_file(const std::string& dir) {
  for (const char* m : kMotions)
    if (std::filesystem::exists(dir + "/" + m + "/sweep-spec.json")) return dir + "/" + m + "/sweep-spec.json";
  return "";
}

/// robot.svg from the first sweep's robot and starts; the Markdown that shows it.
std::string robot_section(const std::string& dir, std::map<std::string, std::string>& pending) {
  const std::string file = first_spec_file(dir);
  if (file.empty()) return "";
  const SweepSpec spec = SweepSpec::from_json(load_json_file(file), file);
  const RobotModel robot = parse_robot(spec.robot_source, file + "#/robot").model;
  std::vector<std::array<Vec2, kLegCount>> stances;
  for (const StartStance& s : sweep_stances(spec, robot, sweep_terrains(spec, robot)))
    if (s.start > 0) stances.push_back(s.feet_B);
  pending[dir + "/robot.svg"] = (robot_top_view(robot, "The robot swept: " + robot.name + " (top view, frame B)", stances));
  std::string md = "[![Top view of the robot: body, pivots, reachable areas, initial stance and CoM](robot.svg)](robot.svg)\n\n";
  std::string per_sweep;
  for (const char* m : kMotions) {
    const std::string f = dir + "/" + m + "/sweep-spec.json";
    if (!std::filesystem::exists(f)) continue;
    const StartSpec st = SweepSpec::from_json(load_json_file(f), f).starts;
    if (st.count > 1)
      per_sweep += std::string(per_sweep.empty() ? "" : "; ") + m + ": " + std::to_string(st.count) + " starts, seed " +
                   std::to_string(st.seed) +
                   (st.perturb > 0.0 ? ", each foot of start 0 moved by at most " + format_double(st.perturb, "%g") + " m"
                    : st.margin > 0.0 ? ", feet at least " + format_double(st.margin, "%g") + " m inside their areas"
                                      : ", random stances");
  }
  if (!per_sweep.empty())
    md += "Starts per cell (" + per_sweep + "). Start 0 is the stance drawn in blue" +
          std::string(robot.start_com_offset_motion ? " (for forward motion: it turns with the crab angle)" : "") +
          (spec.starts.count > 1 ? "; the red dots are the " + std::string(first_spec_file(dir).find("/crab/") != std::string::npos ? "crab" : "first") +
                                       " sweep's other starts"
                                 : std::string()) +
          "; every sweep lists its starts' feet in `starts.csv`. The periodic gait places its feet by its schedule and runs "
          "start 0 only.\n\n";
  return md;
}

std::string cell(const JsonNode& n, const char* key) {
  if (!n.has(key)) return "—";
  const auto& v = n.at(key).raw();
  if (v.is_string()) return md_code(n.string(key), true);
  if (v.is_number()) return format_double(n.number_in(key, 0.0, kMaxReportSeconds), "%.1f");
  return "—";
}

/// Version, command line, wall time and kernel of the executions that wrote DIR.
std::string provenance_section(const std::string& dir) {
  std::string rows;
  std::string version;
  if (std::filesystem::exists(dir + "/provenance.json")) {
    const auto j = load_json_file(dir + "/provenance.json");
    const JsonNode p(j, dir + "/provenance.json", "");
    p.require_object();
    rows += "| all | " + cell(p, "command_line") + " | " + cell(p, "wall_time_s") + " | " + cell(p, "kernel") + " | |\n";
    if (p.has("crawlsim_version")) version = p.string("crawlsim_version");
  }
  for (const char* m : kMotions) {
    const std::string path = dir + "/" + m + "/provenance.json";
    if (!std::filesystem::exists(path)) continue;
    const auto j = load_json_file(path);
    const JsonNode p(j, path, "");
    p.require_object();
    std::string kernels;
    if (p.has("kernels") && p.at("kernels").raw().is_object())
      for (const auto& [name, k] : p.at("kernels").raw().items()) {
        const JsonNode e = p.at("kernels").at(name);
        kernels += name + ": " + format_double(e.number_or("runs", 0.0), "%.0f") + " runs, " +
                   format_double(e.number_or("fallbacks", 0.0), "%.0f") + " of " +
                   format_double(e.number_or("decisions", 0.0), "%.0f") + " decisions exact; ";
      }
    if (kernels.size() >= 2) kernels.resize(kernels.size() - 2);
    rows += std::string("| ") + m + " | " + cell(p, "command_line") + " | " + cell(p, "wall_time_s") + " | " + cell(p, "kernel") +
            " | " + kernels + " |\n";
    if (version.empty() && std::filesystem::exists(dir + "/" + m + "/sweep.json")) {
      const auto sj = load_json_file(dir + "/" + m + "/sweep.json");
      const JsonNode sn(sj, dir + "/" + m + "/sweep.json", "");
      if (sn.has("crawlsim_version")) version = sn.string("crawlsim_version");
    }
  }
  if (rows.empty()) return "";
  return "## Provenance\n\ncrawlsim " + (version.empty() ? std::string("(version not recorded)") : md_code(version)) +
         ". This section is the only part of the report that differs between executions of the same sweeps.\n\n"
         "| sweep | command | wall time [s] | kernel | decisions |\n|---|---|---|---|---|\n" + rows + "\n";
}

/// The starts table of issue "robust answers": at four crab angles, per free gait, the median
/// and quartiles of the highest successful speed and the fraction of starts that walk 0.75 m/s.
std::string starts_section(const std::vector<MaxVelocityRow>& crab, const std::vector<SuccessRateRow>& success,
                           const std::string& duration) {
  if (!spread_of(crab)) return "";
  std::string out;
  for (const auto& [deg, name] : {std::pair<double, const char*>{0.0, "forward (0)"}, {45.0, "π/4"}, {90.0, "π/2"}, {180.0, "π"}}) {
    const double a = deg * kPi / 180.0;
    out += std::string("| ") + name;
    for (const std::string gait : {"wave", "random"}) {
      const MaxVelocityRow* row = nullptr;
      for (const auto& r : crab)
        if (r.gait == gait && r.direction == "left" && std::abs(r.param - a) < 1e-6 && r.spread) row = &r;
      std::string reach = "(0.75 m/s not swept)";
      for (const auto& s : success)
        if (s.gait == gait && s.direction == "left" && std::abs(s.param - a) < 1e-6 && std::abs(s.speed - 0.75) < 1e-9)
          reach = std::to_string(s.successes) + "/" + std::to_string(s.starts) + " (" +
                  format_double(100.0 * s.successes / s.starts, "%.0f") + " %)";
      out += row ? " | " + f2((*row->spread)[2]) + " m/s (" + f2((*row->spread)[1]) + "–" + f2((*row->spread)[3]) + ") | " + reach +
                       " | " + f2(row->max_success) + " m/s"
                 : std::string(" | (not swept) | | ");
    }
    out += " |\n";
  }
  return "## Starts: capability or luck?\n\nThe paper calls its 0.75 m/s at π/4 a \"lucky coincidence\" of the initial "
         "condition. Over the starts of each cell: the median (quartiles) of the highest speed that walked " + duration + ", the "
         "fraction of starts that walk at 0.75 m/s, and start 0 (the config's stance).\n\n"
         "| crab angle | wave: median (quartiles) | wave: starts walking 0.75 m/s | wave: start 0 | random: median "
         "(quartiles) | random: starts walking 0.75 m/s | random: start 0 |\n|---|---|---|---|---|---|---|\n" + out + "\n";
}

/// The terrain table: per density, each gait's median highest speed and success rate at the lowest
/// grid speed, and where the free gaits beat the periodic one.
std::string terrain_section(const std::vector<MaxVelocityRow>& rows, const std::vector<SuccessRateRow>& success) {
  std::map<double, std::map<std::string, std::pair<double, std::string>>> table;
  double vmin = 1e9;
  for (const auto& s : success) vmin = std::min(vmin, s.speed);
  for (const auto& r : rows)
    if (r.density && std::abs(r.param) < 1e-9) table[*r.density][r.gait].first = r.curve_speed();
  for (const auto& s : success)
    if (s.density && std::abs(s.param) < 1e-9 && s.speed == vmin && table.count(*s.density))
      table[*s.density][s.gait].second = std::to_string(s.successes) + "/" + std::to_string(s.starts);
  std::string out, wins;
  for (const auto& [d, gaits] : table) {
    out += "| " + format_double(100 * d, "%.0f") + " %";
    for (const std::string g : {"wave", "random", "periodic"}) {
      const auto it = gaits.find(g);
      out += it == gaits.end() ? " | — | —" : " | " + f2(it->second.first) + " m/s | " + it->second.second;
    }
    out += " |\n";
    const auto p = gaits.find("periodic");
    double best_free = -1.0;
    for (const std::string g : {"wave", "random"})
      if (gaits.count(g)) best_free = std::max(best_free, gaits.at(g).first);
    if (p != gaits.end() && best_free > p->second.first + 1e-9) wins += (wins.empty() ? "" : ", ") + format_double(100 * d, "%.0f") + " %";
  }
  return "## Terrain: forbidden cells\n\nForward (crab angle 0) over random forbidden cells (`terrain/`; docs/model.md, "
         "\"Terrain\"): per density, the median over terrain seeds × starts of the highest speed that walked, and the "
         "samples that walk at the lowest grid speed (" + f2(vmin < 1e9 ? vmin : 0.0) + " m/s; the periodic gait runs start 0 "
         "only, so its samples are the terrain seeds). A free gait beats the periodic "
         "baseline at " + (wins.empty() ? std::string("no density") : "densities " + wins) + ".\n\n"
         "| density | wave: median speed | wave: walk | random: median speed | random: walk | periodic: median speed | periodic: walk |\n"
         "|---|---|---|---|---|---|---|\n" + out + "\n[![Terrain: speed and success rate against density](terrain.svg)](terrain.svg)\n\n";
}

/// Links to every figure and result file in DIR.
std::string files_section(const std::string& dir, const std::map<std::string, std::string>& pending) {
  std::string out = "## Files\n\n";
  for (const std::string f : {"robot.svg", "fig13a.svg", "fig13b.svg", "fig13c.svg", "success_forward.svg", "terrain.svg", "vmax.json",
                              "provenance.json"})
    if (pending.count(dir + "/" + f) || (f.find(".svg") == std::string::npos && std::filesystem::exists(dir + "/" + f)))
      out += "- [" + f + "](" + f + ")\n";
  for (const char* m : kMotions)
    for (const std::string f : {"runs.csv", "max_velocity.csv", "success_rate.csv", "starts.csv", "sweep.json", "provenance.json"})
      if (std::filesystem::exists(dir + "/" + m + "/" + f)) out += "- [" + std::string(m) + "/" + f + "](" + m + "/" + f + ")\n";
  return out;
}

}  // namespace

std::string write_report(const std::string& dir) {
  namespace fs = std::filesystem;
  if (std::error_code ec; !fs::is_directory(dir, ec)) throw UsageError(dir + ": no such folder (expected the folder of a reproduction or sweeps)");
  std::map<std::string, std::vector<MaxVelocityRow>> panels;
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (fs::exists(dir + "/" + m + "/max_velocity.csv")) panels[m] = read_max_velocity(dir + "/" + m + "/max_velocity.csv", m);
  std::vector<MaxVelocityRow> terrain_rows;
  std::vector<SuccessRateRow> terrain_success;
  if (fs::exists(dir + "/terrain/max_velocity.csv")) {
    const std::string path = dir + "/terrain/max_velocity.csv";
    terrain_rows = read_max_velocity(path, "crab");
    const bool forward = std::any_of(terrain_rows.begin(), terrain_rows.end(), [](const auto& r) { return std::abs(r.param) < 1e-9; });
    if (!terrain_rows.front().density)
      throw ConfigError(path, "", "a terrain/ folder holds a density sweep (sweep --terrain-density); this one has no terrain_density column");
    if (!forward) throw ConfigError(path, "", "a terrain/ folder holds a forward sweep (crab angle 0); this one has none");
    const std::string success = dir + "/terrain/success_rate.csv";
    if (!fs::exists(success)) throw ConfigError(success, "", "missing: the terrain figure needs it");
    terrain_success = read_success_rate(success);
  }
  if (panels.empty() && terrain_rows.empty())
    throw UsageError(dir + " holds no sweep results ({crab,turn,crab-turn,terrain}/max_velocity.csv)");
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
      robot_line = "Robot: " + md_code(name) + " from " + md_code(root.string("robot_file")) + (description.empty() ? "" : " — " + md_text(description));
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
    if (panels.empty() && !terrain_rows.empty()) vmax_geom = terrain_rows.front().vmax;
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
  std::string md = "# crawlsim reproduction of Dresscher et al. (SIMPAR 2014), Fig. 13 and eq. (5)\n\n";
  if (robot_line.empty() && fs::exists(dir + "/crab/sweep.json")) {
    const auto j = load_json_file(dir + "/crab/sweep.json");
    const JsonNode r = JsonNode(j, dir + "/crab/sweep.json", "").at("inputs").at("robot");
    const std::string description = r.has("description") ? r.string("description") : std::string();
    robot_line = "Robot: " + md_code(r.has("name") ? r.string("name") : std::string("robot")) +
                 (description.empty() ? "" : " — " + md_text(description));
  }
  if (!robot_line.empty() && robot_line.back() != '.') robot_line += ".";
  md += (robot_line.empty() ? std::string("Robot: as given in each sweep's sweep.json.") : robot_line) + "\n\n";
  std::map<std::string, std::string> pending;
  std::string duration = "the sweep's duration";
  if (const std::string f = first_spec_file(dir); !f.empty())
    duration = format_double(SweepSpec::from_json(load_json_file(f), f).duration, "%g") + " s";
  md += robot_section(dir, pending);
  md += provenance_section(dir);
  md += "## Results\n\n";
  md += "Maximum speed = the highest grid "
        "speed whose run (" + duration + ") succeeded (success need not be monotone in speed; `max_velocity.csv` also gives the highest "
        "speed below which every grid speed succeeded).\n\n";
  md += "| quantity | paper | crawlsim |\n|---|---|---|\n";
  md += "| theoretical V_max, eq. (5) (l_step 0.51, t_step 0.14, a 0.08) | 1 m/s | " + f2(vmax_paper) + " m/s |\n";
  md += "| V_max from the robot geometry, eqs. (2)+(4) | — | " +
        (vmax_geom > 0 ? f2(vmax_geom) + " m/s" : std::string("does not apply to this robot (`crawlsim vmax` says why)")) + " |\n";
  const auto of_vmax = [&](double v) { return vmax_geom > 0 ? " (" + f2(100 * v / vmax_geom) + " % of V_max)" : std::string(); };
  if (panels.count("crab")) {
    const auto& c = panels["crab"];
    double at = 0.0;
    const double wmax = best(c, "wave", &at);
    md += "| wave gait, straight forward (crab angle 0) | 0.4 m/s (40 %) | " + at_angle(c, "wave", 0) + " |\n";
    md += "| wave gait, crab angle π/4 | 0.75 m/s (75 %) | " + at_angle(c, "wave", 45) + " |\n";
    md += "| wave gait, best crab angle | 0.75 m/s at π/4 | " + f2(wmax) + " m/s at " + f2(at * 180 / kPi) + "°" +
          of_vmax(wmax) + " |\n";
    md += "| random gait, straight motion | poor | forward " + at_angle(c, "random", 0) + ", best " + f2(best(c, "random", nullptr)) + " m/s |\n";
    bool periodic = false;
    for (const auto& r : c) periodic = periodic || r.gait == "periodic";
    if (periodic) {
      double v0 = 0.0;
      for (const auto& r : c)
        if (r.gait == "periodic" && std::abs(r.param) < 1e-9) v0 = r.max_success;
      md += "| periodic wave gait (McGhee–Frank baseline), forward | — | periodic wave gait reaches " + f2(v0) + " m/s forward" +
            of_vmax(v0) +
            (periodic_top > 0 ? "; its β = 3/4 limit with the CoM centred is " + f2(periodic_top) + " m/s" : std::string()) + " |\n";
    }
    pending[dir + "/fig13a.svg"] = polar_speed_figure(c, vmax_geom, curve);
    figs += "fig13a.svg ";
  }
  if (panels.count("turn")) {
    const auto& t = panels["turn"];
    const std::string rates = dir + "/turn/success_rate.csv";
    const auto success = fs::exists(rates) ? read_success_rate(rates) : std::vector<SuccessRateRow>{};
    md += "| normal turns walk 0.1 m/s (every start, left turns) | for r > 0.45 m | wave: " + turn_radii_holding(success, "wave", 0.1) +
          "; random: " + turn_radii_holding(success, "random", 0.1) + " |\n";
    md += "| normal turns: better gait | random | wave best " + f2(best(t, "wave", nullptr)) + " m/s, random best " +
          f2(best(t, "random", nullptr)) + " m/s |\n";
    pending[dir + "/fig13b.svg"] = radius_speed_figure(t, "Fig. 13b — normal turn: maximum stable speed against radius", true);
    figs += "fig13b.svg ";
  }
  if (panels.count("crab-turn")) {
    const auto& t = panels["crab-turn"];
    int irregular = 0;
    for (const auto& r : t) irregular += r.max_success > r.max_contiguous + 1e-9;
    md += "| crab turns | too unpredictable to be useful | wave best " + f2(best(t, "wave", nullptr)) + " m/s, random best " +
          f2(best(t, "random", nullptr)) + " m/s; " + std::to_string(irregular) + " of " + std::to_string(t.size()) +
          " curves non-monotone in speed |\n";
    pending[dir + "/fig13c.svg"] = radius_speed_figure(t, "Fig. 13c — crab turn: maximum stable speed against radius", false);
    figs += "fig13c.svg ";
  }
  md += "\nThe per-run results are in `*/runs.csv`, the per-curve maxima in `*/max_velocity.csv`.\n\n";
  for (const std::string f : {"fig13a.svg", "fig13b.svg", "fig13c.svg"})
    if (figs.find(f) != std::string::npos) md += "[![" + f + "](" + f + ")](" + f + ")\n\n";
  if (panels.count("crab") && fs::exists(dir + "/crab/success_rate.csv")) {
    const auto success = read_success_rate(dir + "/crab/success_rate.csv");
    const std::string section = starts_section(panels["crab"], success, duration);
    if (!section.empty()) {
      md += section;
      const bool forward = std::any_of(success.begin(), success.end(), [](const SuccessRateRow& r) { return std::abs(r.param) < 1e-9; });
      if (forward) {
        pending[dir + "/success_forward.svg"] = success_rate_figure(success, 0.0, "Starts that walk " + duration + " against speed, forward", duration);
        md += "[![Success rate against speed, forward](success_forward.svg)](success_forward.svg)\n\n";
      }
    }
  }
  if (!terrain_rows.empty()) {
    pending[dir + "/terrain.svg"] = terrain_speed_figure(terrain_rows, terrain_success, duration);
    md += terrain_section(terrain_rows, terrain_success);
  }
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (panels.count(m)) md += actuator_section(m, panels[m]);
  md += "\n" + files_section(dir, pending);
  pending[dir + "/report.md"] = md;

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crawlsim report</title>\n"
                     "<style>body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:900px;margin:2em auto;color:#222}"
                     "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 8px;text-align:left}"
                     "th{background:#eee}img{max-width:100%;margin:1em 0;border:1px solid #ddd}"
                     "code{background:#f4f4f4;padding:0 3px;border-radius:3px}</style></head><body>\n";
  html += markdown_to_html(md);
  html += "</body></html>\n";
  pending[dir + "/report.html"] = html;
  write_files_atomic({pending.begin(), pending.end()});
  if (!pending.count(dir + "/success_forward.svg")) fs::remove(dir + "/success_forward.svg");
  return dir + "/report.html";
}

}  // namespace crawlsim
