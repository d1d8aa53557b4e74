// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {
std::string fmt(double v) { return format_double(v, "%.10g"); }
std::string fmt17(double v) { return format_double(v, "%.17g"); }
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
std::string actuator_columns(const RunRecord* r, std::size_t joints) {
  if (!r || !r->actuators) return std::string(4 + joints, ',');
  const ActuatorEnvelope& a = *r->actuators;
  const bool f = a.forces, j = a.joints, fj = a.forces && a.joints;
  auto col = [](bool on, double v) { return "," + (on ? fmt(v) : std::string()); };
  std::string out = col(f, a.peak_normal_force_N) + col(f, a.max_friction_coefficient);
  for (std::size_t k = 0; k < joints; ++k) out += k < a.peak_torque_Nm.size() ? col(fj, a.peak_torque_Nm[k]) : ",";
  return out + col(j, a.peak_joint_speed_rad_s) + col(fj, a.peak_power_W);
}
std::string actuator_header(const std::vector<std::string>& joint_names) {
  std::string out = ",peak_normal_force_N,max_friction_coefficient";
  for (const std::string& name : joint_names) out += ",peak_torque_" + name + "_Nm";
  return out + ",peak_joint_speed_rad_s,peak_power_W";
}
}  // namespace

namespace {
std::string terrain_columns(const SweepSpec& spec, const RunSpec& s) {
  if (!spec.terrain.generated()) return "";
  const int seeds = spec.terrain.seeds;
  return fmt(spec.terrain.densities[static_cast<std::size_t>(s.terrain / seeds)]) + "," +
         std::to_string(spec.terrain.seed + static_cast<std::uint64_t>(s.terrain % seeds)) + ",";
}
}  // namespace

std::string runs_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  std::string out = "id,motion,gait," + std::string(spec.motion == MotionType::Crab ? "crab_angle_rad" : "radius_m") +
                    ",direction," + std::string(spec.terrain.generated() ? "terrain_density,terrain_seed," : "") +
                    "start,speed_mps,success,end_time_s,failure_reason,failure_leg,transfers,distance_m,min_margin_m\n";
  for (const RunRecord& r : records) {
    const RunSpec& s = runs[static_cast<std::size_t>(r.id)];
    out += std::to_string(r.id) + "," + motion_type_name(spec.motion) + "," + gait_mode_name(s.gait) + "," +
           format_shortest(s.param) + "," + (s.direction > 0 ? "left" : "right") + "," + terrain_columns(spec, s) +
           std::to_string(s.start) + "," + format_shortest(s.speed) + "," + (r.success ? "1" : "0") + "," + fmt17(r.end_time) + "," + csv_text(r.reason) + "," + r.leg + "," +
           std::to_string(r.transfers) + "," + fmt17(r.distance) + "," + fmt17(r.min_margin) + "\n";
  }
  return out;
}

namespace {

struct CellKey {
  int gait_index;
  std::size_t param_index;
  int direction;
  int density_index;  ///< generated terrains: index into TerrainSweep::densities, else 0
  bool operator<(const CellKey& o) const {
    return std::tie(gait_index, param_index, direction, density_index) <
           std::tie(o.gait_index, o.param_index, o.direction, o.density_index);
  }
};

/// The speed curve of one start in one cell: highest successful speed, highest contiguous one,
/// first failure and the fastest successful run.
struct StartCurve {
  double best = 0.0, contiguous = 0.0, first_fail = 0.0;
  bool any_fail = false;
  std::string first_reason;
  const RunRecord* fastest = nullptr;
};

StartCurve curve_of(std::vector<std::pair<double, const RunRecord*>> list) {
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  StartCurve c;
  for (const auto& [v, r] : list) {
    if (r->success) {
      c.best = v;
      c.fastest = r;
      if (!c.any_fail) c.contiguous = v;
    } else if (!c.any_fail) {
      c.any_fail = true;
      c.first_fail = v;
      c.first_reason = r->reason + (r->leg.empty() ? "" : " (" + r->leg + ")");
    }
  }
  return c;
}

using Cells = std::map<CellKey, std::map<int, std::vector<std::pair<double, const RunRecord*>>>>;

Cells cells_of(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  Cells cells;
  for (const RunRecord& r : records) {
    const RunSpec& s = runs[static_cast<std::size_t>(r.id)];
    const int gi = static_cast<int>(std::find(spec.gaits.begin(), spec.gaits.end(), s.gait) - spec.gaits.begin());
    const std::size_t pi = static_cast<std::size_t>(std::find(spec.params.begin(), spec.params.end(), s.param) - spec.params.begin());
    const int seeds = spec.terrain.generated() ? spec.terrain.seeds : 1;
    cells[{gi, pi, s.direction, s.terrain / seeds}][(s.terrain % seeds) * spec.starts.count + s.start].emplace_back(s.speed, &r);
  }
  return cells;
}

std::string cell_columns(const SweepSpec& spec, const CellKey& key) {
  const double param = spec.params[key.param_index];
  return motion_type_name(spec.motion) + "," + gait_mode_name(spec.gaits[static_cast<std::size_t>(key.gait_index)]) + "," +
         fmt(param) + (spec.motion == MotionType::Crab ? "," + fmt(param * 180.0 / kPi) : std::string()) + "," +
         (key.direction > 0 ? "left" : "right") +
         (spec.terrain.generated() ? "," + fmt(spec.terrain.densities[static_cast<std::size_t>(key.density_index)]) : std::string());
}

std::string cell_header(const SweepSpec& spec) {
  return "motion,gait," + std::string(spec.motion == MotionType::Crab ? "crab_angle_rad,crab_angle_deg" : "radius_m") +
         ",direction" + (spec.terrain.generated() ? ",terrain_density" : "");
}

}  // namespace

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::string max_velocity_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs,
                             const std::vector<RunRecord>& records, const std::vector<std::string>& joint_names,
                             std::optional<double> vmax, const std::vector<std::optional<double>>& vmax_alpha) {
  const bool many = spec.starts.count > 1 || (spec.terrain.generated() && spec.terrain.seeds > 1);
  std::string out = cell_header(spec) +
                    ",max_success_speed_mps,max_contiguous_speed_mps,first_failure_speed_mps,first_failure_reason,"
                    "ratio_to_vmax,vmax_eq4_mps" + std::string(vmax_alpha.empty() ? "" : ",vmax_alpha_mps") +
                    actuator_header(joint_names) +
                    std::string(many ? ",samples,max_success_speed_min_mps,max_success_speed_q1_mps,"
                                       "max_success_speed_median_mps,max_success_speed_q3_mps,max_success_speed_max_mps"
                                     : "") + "\n";
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::vector<double> bests;
    for (const auto& [k, list] : starts) bests.push_back(curve_of(list).best);
    const StartCurve c = curve_of(starts.begin()->second);
    std::string ratio = vmax ? fmt(c.best / *vmax) : std::string(), alpha_col;
    if (!vmax_alpha.empty()) {
      const auto& va = vmax_alpha[key.param_index];
      ratio = va ? fmt(c.best / *va) : std::string();
      alpha_col = "," + (va ? fmt(*va) : std::string());
    }
    out += cell_columns(spec, key) + "," + fmt(c.best) + "," + fmt(c.contiguous) + "," +
           (c.any_fail ? fmt(c.first_fail) : std::string()) + "," + csv_text(c.first_reason) + "," + ratio + "," +
           (vmax ? fmt(*vmax) : std::string()) + alpha_col + actuator_columns(c.fastest, joint_names.size());
    if (many) {
      out += "," + std::to_string(bests.size());
      for (double p : {0.0, 0.25, 0.5, 0.75, 1.0}) out += "," + fmt(quantile(bests, p));
    }
    out += "\n";
  }
  return out;
}

std::string success_rate_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  std::string out = cell_header(spec) + ",speed_mps,samples,successes,success_rate\n";
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::map<double, std::pair<int, int>> by_speed;
    for (const auto& [k, list] : starts)
      for (const auto& [v, r] : list) {
        auto& [n, ok] = by_speed[v];
        ++n;
        ok += r->success ? 1 : 0;
      }
    for (const auto& [v, counts] : by_speed)
      out += cell_columns(spec, key) + "," + fmt(v) + "," + std::to_string(counts.first) + "," + std::to_string(counts.second) +
             "," + fmt(static_cast<double>(counts.second) / counts.first) + "\n";
  }
  return out;
}

std::string starts_csv(const std::vector<StartStance>& stances) {
  std::string out = "start,kind,draws";
  for (LegId leg : kAllLegs) out += "," + std::string(leg_name(leg)) + "_x_B_m," + std::string(leg_name(leg)) + "_y_B_m";
  out += "\n";
  for (const StartStance& s : stances) {
    out += std::to_string(s.start) + "," + s.kind + "," + std::to_string(s.draws);
    for (const Vec2& f : s.feet_B) out += "," + fmt17(f.x()) + "," + fmt17(f.y());
    out += "\n";
  }
  return out;
}

}  // namespace crawlsim
