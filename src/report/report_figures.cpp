// SPDX-License-Identifier: MIT
#include "crawlsim/report/report_figures.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/report/svg_writer.hpp"
#include "crawlsim/core/paper_reference.hpp"

namespace crawlsim {

namespace {

/// An axis ends at the next tenth above its largest value; a value this close above a tenth
/// [the axis' unit] (a density read back from a table) ends it there.
constexpr double kAxisEndSlack = 1e-9;

double axis_step(double top, double base) { return base * std::max(1.0, std::ceil(top / (10.0 * base))); }

std::string f2(double v) { return format_double(v, "%.2f"); }

std::vector<MaxVelocityRow> of_gait(const std::vector<MaxVelocityRow>& rows, const std::string& gait) {
  std::vector<MaxVelocityRow> out;
  for (const auto& r : rows)
    if (r.gait == gait && r.direction == "left") out.push_back(r);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.param < b.param; });
  return out;
}

const char* gait_colour(const std::string& gait) {
  return gait == "wave" ? SvgWriter::kWave : gait == "random" ? SvgWriter::kRandom : SvgWriter::kPeriodic;
}

struct PlotArea {
  double x0, y0, pw, ph, x_top, y_top;
  double X(double x) const { return x0 + pw * x / x_top; }
  double Y(double y) const { return y0 - ph * y / y_top; }
};

template <class YText>
void draw_axes(SvgWriter& svg, const PlotArea& a, double x_step, double y_step, const std::string& x_label,
               const std::string& y_label, YText y_text) {
  svg.begin_group("axes");
  for (double y = 0; y <= a.y_top + kAxisTickSlack; y += y_step) {
    svg.line(a.x0, a.Y(y), a.x0 + a.pw, a.Y(y), SvgWriter::kGrid);
    svg.text(a.x0 - 8, a.Y(y) + 4, y_text(y), 11, "end");
  }
  for (double x = 0; x <= a.x_top + kAxisTickSlack; x += x_step) {
    svg.line(a.X(x), a.y0, a.X(x), a.y0 - a.ph, SvgWriter::kGrid);
    svg.text(a.X(x), a.y0 + 18, f2(x), 11, "middle");
  }
  svg.line(a.x0, a.y0, a.x0 + a.pw, a.y0, "#222", 1.5);
  svg.line(a.x0, a.y0, a.x0, a.y0 - a.ph, "#222", 1.5);
  svg.text(a.x0 + a.pw / 2, a.y0 + 40, x_label, 12, "middle");
  svg.vertical_text(a.x0 - 46, a.y0 - a.ph / 2, y_label, 12);
  svg.end_group();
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
      if (r.gait == gait && r.direction == "left" && std::abs(r.param - crab_angle) < kGridTolerance) {
        pts.emplace_back(X(r.speed), Y(static_cast<double>(r.successes) / r.starts));
        starts = std::max(starts, r.starts);
      }
    if (pts.empty()) continue;
    std::sort(pts.begin(), pts.end());
    const char* colour = gait_colour(gait);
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
  dtop = std::ceil(dtop * 10.0 - kAxisEndSlack) / 10.0;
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
      if (r.gait == gait && r.density && std::abs(r.param) < kGridTolerance) g.push_back(&r);
    if (g.empty()) continue;
    std::sort(g.begin(), g.end(), [](const auto* a, const auto* b) { return *a->density < *b->density; });
    const char* colour = gait_colour(gait);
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
      if (s.gait == gait && s.density && std::abs(s.param) < kGridTolerance && s.speed == vmin)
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
  for (double v = axis_step(vscale, 0.25); v <= vscale + kAxisTickSlack; v += axis_step(vscale, 0.25)) {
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
    const char* colour = gait_colour(gait);
    if (has_start_spread(g)) {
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
  if (has_start_spread(rows)) svg.text(12, H - 20, spread_note(rows), 10, "start", SvgWriter::kTheory);
  svg.begin_group("paper");
  for (const auto& [v, deg] : {std::pair<double, double>{paper::kForwardSpeed, 0.0}, {paper::kBestCrabSpeed, paper::kBestCrabAngleDeg}}) {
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
    const double r0 = paper::kTurnMinRadius, v0 = paper::kTurnSpeed;
    svg.polyline({{X(r0), Y(v0)}, {X(rmax), Y(v0)}}, SvgWriter::kPaper, 1.5, false, "none", "2,3");
    svg.circle(X(r0), Y(v0), 5, SvgWriter::kPaper, "#f1c40f", 1.5);
    svg.text(X(r0) + 8, Y(v0) - 8, "paper: >= " + format_double(v0, "%g") + " m/s for r > " + format_double(r0, "%g") + " m", 11);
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
    const char* colour = gait_colour(gait);
    if (has_start_spread(g)) {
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
  if (has_start_spread(rows)) svg.text(12, H - 6, spread_note(rows), 10, "start", SvgWriter::kTheory);
  return svg.str();
}

}  // namespace crawlsim
