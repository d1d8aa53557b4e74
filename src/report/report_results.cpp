// SPDX-License-Identifier: MIT
#include "crawlsim/report/report_results.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/report/report_figures.hpp"
#include "crawlsim/core/paper_reference.hpp"

namespace crawlsim {

namespace {

const std::string kBestAngle = paper::kBestCrabAngleName;

/// A crab angle read from max_velocity.csv (10 significant digits) is a paper angle [rad] when
/// this close to it.
constexpr double kTableAngleTolerance = 1e-6;

std::string f2(double v) { return format_double(v, "%.2f"); }

std::string g(double v) { return format_double(v, "%g"); }

double best_speed(const std::vector<MaxVelocityRow>& rows, const std::string& gait, double* at = nullptr) {
  double b = 0.0;
  for (const auto& r : rows)
    if (r.gait == gait && r.max_success > b) {
      b = r.max_success;
      if (at) *at = r.param;
    }
  return b;
}

std::string speed_at_angle(const std::vector<MaxVelocityRow>& rows, const std::string& gait, double deg) {
  for (const auto& r : rows)
    if (r.gait == gait && std::abs(r.param - deg * kPi / 180.0) < kTableAngleTolerance) return f2(r.max_success) + " m/s";
  return std::string("(not swept)");
}

std::string turn_radii_holding(const std::vector<SuccessRateRow>& rows, const std::string& gait, double speed) {
  std::vector<std::pair<double, bool>> radii;
  for (const auto& r : rows)
    if (r.gait == gait && r.direction == "left" && std::abs(r.speed - speed) < kGridTolerance)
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

std::string of_vmax(const ReportData& data, double v) {
  return data.vmax_geom > 0 ? " (" + f2(100 * v / data.vmax_geom) + " % of V_max)" : std::string();
}

std::string crab_rows(const ReportData& data, const std::vector<MaxVelocityRow>& c) {
  double at = 0.0;
  const double wmax = best_speed(c, "wave", &at);
  std::string md;
  md += "| wave gait, straight forward (crab angle 0) | " + g(paper::kForwardSpeed) + " m/s (" + g(paper::kForwardPercent) + " %) | " +
        speed_at_angle(c, "wave", 0) + " |\n";
  md += "| wave gait, crab angle " + kBestAngle + " | " + g(paper::kBestCrabSpeed) + " m/s (" + g(paper::kBestCrabPercent) + " %) | " +
        speed_at_angle(c, "wave", paper::kBestCrabAngleDeg) + " |\n";
  md += "| wave gait, best crab angle | " + g(paper::kBestCrabSpeed) + " m/s at " + kBestAngle + " | " + f2(wmax) + " m/s at " + f2(at * 180 / kPi) + "°" + of_vmax(data, wmax) + " |\n";
  md += "| random gait, straight motion | poor | forward " + speed_at_angle(c, "random", 0) + ", best " + f2(best_speed(c, "random")) +
        " m/s |\n";
  bool periodic = false;
  for (const auto& r : c) periodic = periodic || r.gait == "periodic";
  if (periodic) {
    double v0 = 0.0;
    for (const auto& r : c)
      if (r.gait == "periodic" && std::abs(r.param) < kGridTolerance) v0 = r.max_success;
    md += "| periodic wave gait (McGhee–Frank baseline), forward | — | periodic wave gait reaches " + f2(v0) + " m/s forward" +
          of_vmax(data, v0) +
          (data.periodic_top > 0 ? "; its β = 3/4 limit with the CoM centred is " + f2(data.periodic_top) + " m/s" : std::string()) +
          " |\n";
  }
  return md;
}

std::string turn_rows(const ReportData& data, const std::vector<MaxVelocityRow>& t) {
  const auto& success = data.turn_success;
  return "| normal turns walk " + g(paper::kTurnSpeed) + " m/s (every start, left turns) | for r > " + g(paper::kTurnMinRadius) +
         " m | wave: " + turn_radii_holding(success, "wave", paper::kTurnSpeed) +
         "; random: " + turn_radii_holding(success, "random", paper::kTurnSpeed) + " |\n" +
         "| normal turns: better gait | random | wave best " + f2(best_speed(t, "wave")) + " m/s, random best " +
         f2(best_speed(t, "random")) + " m/s |\n";
}

std::string crab_turn_rows(const std::vector<MaxVelocityRow>& t) {
  int irregular = 0;
  for (const auto& r : t) irregular += r.max_success > r.max_contiguous + kGridTolerance;
  return "| crab turns | too unpredictable to be useful | wave best " + f2(best_speed(t, "wave")) + " m/s, random best " +
         f2(best_speed(t, "random")) + " m/s; " + std::to_string(irregular) + " of " + std::to_string(t.size()) +
         " curves non-monotone in speed |\n";
}

}  // namespace

std::string results_section(const ReportData& data, ReportFiles& files) {
  const std::string& dir = data.dir;
  std::string md = "## Results\n\n";
  md += "Maximum speed = the highest grid "
        "speed whose run (" + data.duration + ") succeeded (success need not be monotone in speed; `max_velocity.csv` also gives the highest "
        "speed below which every grid speed succeeded).\n\n";
  md += "| quantity | paper | crawlsim |\n|---|---|---|\n";
  md += "| theoretical V_max, eq. (5) (l_step " + g(paper::kLStep) + ", t_step " + g(paper::kTStep) + ", a " + g(paper::kA) + ") | " +
        g(paper::kVmax) + " m/s | " + f2(data.vmax_paper) + " m/s |\n";
  md += "| V_max from the robot geometry, eqs. (2)+(4) | — | " +
        (data.vmax_geom > 0 ? f2(data.vmax_geom) + " m/s" : std::string("does not apply to this robot (`crawlsim vmax` says why)")) + " |\n";
  if (const auto c = data.panels.find("crab"); c != data.panels.end()) {
    md += crab_rows(data, c->second);
    files[dir + "/fig13a.svg"] = polar_speed_figure(c->second, data.vmax_geom, data.curve);
  }
  if (const auto t = data.panels.find("turn"); t != data.panels.end()) {
    md += turn_rows(data, t->second);
    files[dir + "/fig13b.svg"] = radius_speed_figure(t->second, "Fig. 13b — normal turn: maximum stable speed against radius", true);
  }
  if (const auto t = data.panels.find("crab-turn"); t != data.panels.end()) {
    md += crab_turn_rows(t->second);
    files[dir + "/fig13c.svg"] = radius_speed_figure(t->second, "Fig. 13c — crab turn: maximum stable speed against radius", false);
  }
  md += "\nThe per-run results are in `*/runs.csv`, the per-curve maxima in `*/max_velocity.csv`.\n\n";
  for (const std::string f : {"fig13a.svg", "fig13b.svg", "fig13c.svg"})
    if (files.count(dir + "/" + f)) md += "[![" + f + "](" + f + ")](" + f + ")\n\n";
  return md;
}

namespace {

std::string starts_table(const std::vector<MaxVelocityRow>& crab, const std::vector<SuccessRateRow>& success,
                           const std::string& duration) {
  if (!has_start_spread(crab)) return "";
  std::string out;
  for (const auto& [deg, name] : {std::pair<double, const char*>{0.0, "forward (0)"}, {paper::kBestCrabAngleDeg, paper::kBestCrabAngleName}, {90.0, "π/2"}, {180.0, "π"}}) {
    const double a = deg * kPi / 180.0;
    out += std::string("| ") + name;
    for (const std::string gait : {"wave", "random"}) {
      const MaxVelocityRow* row = nullptr;
      for (const auto& r : crab)
        if (r.gait == gait && r.direction == "left" && std::abs(r.param - a) < kTableAngleTolerance && r.spread) row = &r;
      std::string reach = "(" + g(paper::kBestCrabSpeed) + " m/s not swept)";
      for (const auto& s : success)
        if (s.gait == gait && s.direction == "left" && std::abs(s.param - a) < kTableAngleTolerance && std::abs(s.speed - paper::kBestCrabSpeed) < kGridTolerance)
          reach = std::to_string(s.successes) + "/" + std::to_string(s.starts) + " (" +
                  format_double(100.0 * s.successes / s.starts, "%.0f") + " %)";
      out += row ? " | " + f2((*row->spread)[2]) + " m/s (" + f2((*row->spread)[1]) + "–" + f2((*row->spread)[3]) + ") | " + reach +
                       " | " + f2(row->max_success) + " m/s"
                 : std::string(" | (not swept) | | ");
    }
    out += " |\n";
  }
  const std::string best = g(paper::kBestCrabSpeed) + " m/s";
  return "## Starts: capability or luck?\n\nThe paper calls its " + best + " at " + kBestAngle + " a \"lucky coincidence\" of the initial "
         "condition. Over the starts of each cell: the median (quartiles) of the highest speed that walked " + duration + ", the "
         "fraction of starts that walk at " + best + ", and start 0 (the config's stance).\n\n"
         "| crab angle | wave: median (quartiles) | wave: starts walking " + best + " | wave: start 0 | random: median "
         "(quartiles) | random: starts walking " + best + " | random: start 0 |\n|---|---|---|---|---|---|---|\n" + out + "\n";
}

std::string terrain_table(const std::vector<MaxVelocityRow>& rows, const std::vector<SuccessRateRow>& success) {
  std::map<double, std::map<std::string, std::pair<double, std::string>>> table;
  double vmin = 1e9;
  for (const auto& s : success) vmin = std::min(vmin, s.speed);
  for (const auto& r : rows)
    if (r.density && std::abs(r.param) < kGridTolerance) table[*r.density][r.gait].first = r.curve_speed();
  for (const auto& s : success)
    if (s.density && std::abs(s.param) < kGridTolerance && s.speed == vmin && table.count(*s.density))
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
    if (p != gaits.end() && best_free > p->second.first + kGridTolerance) wins += (wins.empty() ? "" : ", ") + format_double(100 * d, "%.0f") + " %";
  }
  return "## Terrain: forbidden cells\n\nForward (crab angle 0) over random forbidden cells (`terrain/`; docs/model.md, "
         "\"Terrain\"): per density, the median over terrain seeds × starts of the highest speed that walked, and the "
         "samples that walk at the lowest grid speed (" + f2(vmin < 1e9 ? vmin : 0.0) + " m/s; the periodic gait runs start 0 "
         "only, so its samples are the terrain seeds). A free gait beats the periodic "
         "baseline at " + (wins.empty() ? std::string("no density") : "densities " + wins) + ".\n\n"
         "| density | wave: median speed | wave: walk | random: median speed | random: walk | periodic: median speed | periodic: walk |\n"
         "|---|---|---|---|---|---|---|\n" + out + "\n[![Terrain: speed and success rate against density](terrain.svg)](terrain.svg)\n\n";
}

}  // namespace

std::string starts_section(const ReportData& data, ReportFiles& files) {
  const auto crab = data.panels.find("crab");
  if (crab == data.panels.end() || !data.crab_success_read) return "";
  const auto& success = data.crab_success;
  std::string md = starts_table(crab->second, success, data.duration);
  if (md.empty()) return md;
  const bool forward = std::any_of(success.begin(), success.end(), [](const SuccessRateRow& r) { return std::abs(r.param) < kGridTolerance; });
  if (forward) {
    files[data.dir + "/success_forward.svg"] =
        success_rate_figure(success, 0.0, "Starts that walk " + data.duration + " against speed, forward", data.duration);
    md += "[![Success rate against speed, forward](success_forward.svg)](success_forward.svg)\n\n";
  }
  return md;
}

std::string terrain_section(const ReportData& data, ReportFiles& files) {
  if (data.terrain_rows.empty()) return "";
  files[data.dir + "/terrain.svg"] = terrain_speed_figure(data.terrain_rows, data.terrain_success, data.duration);
  return terrain_table(data.terrain_rows, data.terrain_success);
}

}  // namespace crawlsim
