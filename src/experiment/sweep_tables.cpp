// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/experiment/max_velocity_record.hpp"
#include "crawlsim/io/line_files.hpp"

namespace crawlsim {

namespace {
std::string fmt(double v) { return format_double(v, "%.10g"); }
std::string fmt17(double v) { return format_double(v, "%.17g"); }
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
           std::to_string(s.start) + "," + format_shortest(s.speed) + "," + (r.success ? "1" : "0") + "," + fmt17(r.end_time) + "," + csv_quoted(r.reason) + "," + r.leg + "," +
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

SweepCell cell_of(const SweepSpec& spec, const CellKey& key) {
  SweepCell c;
  c.motion = motion_type_name(spec.motion);
  c.gait = gait_mode_name(spec.gaits[static_cast<std::size_t>(key.gait_index)]);
  c.direction = key.direction > 0 ? "left" : "right";
  c.param = spec.params[key.param_index];
  c.crab_angle_deg = c.param * 180.0 / kPi;
  if (spec.terrain.generated()) c.density = spec.terrain.densities[static_cast<std::size_t>(key.density_index)];
  return c;
}

/// The actuator peaks of a run (NaN where not computed): force, friction, a torque per joint
/// of the sweep's `joints` names (the envelope's peak_torque_Nm, in that order), speed, power.
std::vector<double> actuator_values(const RunRecord* r, std::size_t joints) {
  std::vector<double> v(4 + joints, kNoActuatorValue);
  if (!r || !r->actuators) return v;
  const ActuatorEnvelope& a = *r->actuators;
  const bool f = a.forces, j = a.joints, fj = a.forces && a.joints;
  const auto on = [](bool b, double x) { return b ? x : kNoActuatorValue; };
  v[0] = on(f, a.peak_normal_force_N);
  v[1] = on(f, a.max_friction_coefficient);
  for (std::size_t k = 0; k < joints && k < a.peak_torque_Nm.size(); ++k) v[2 + k] = on(fj, a.peak_torque_Nm[k]);
  v[2 + joints] = on(j, a.peak_joint_speed_rad_s);
  v[3 + joints] = on(fj, a.peak_power_W);
  return v;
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
  MaxVelocityTable table;
  table.crab = spec.motion == MotionType::Crab;
  table.density = spec.terrain.generated();
  table.vmax_alpha = !vmax_alpha.empty();
  table.spread = spec.starts.count > 1 || (spec.terrain.generated() && spec.terrain.seeds > 1);
  table.torque_joints = joint_names;
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::vector<double> bests;
    for (const auto& [k, list] : starts) bests.push_back(curve_of(list).best);
    const StartCurve c = curve_of(starts.begin()->second);
    MaxVelocityRow r;
    static_cast<SweepCell&>(r) = cell_of(spec, key);
    r.max_success = c.best;
    r.max_contiguous = c.contiguous;
    if (c.any_fail) r.first_failure_speed = c.first_fail;
    r.first_failure_reason = c.first_reason;
    if (vmax) r.ratio_to_vmax = c.best / *vmax;
    r.vmax = vmax.value_or(0.0);
    if (table.vmax_alpha) {
      r.vmax_alpha = vmax_alpha[key.param_index];
      r.ratio_to_vmax = r.vmax_alpha ? std::optional<double>(c.best / *r.vmax_alpha) : std::nullopt;
    }
    r.torque_joints = joint_names;
    r.actuators = actuator_values(c.fastest, joint_names.size());
    if (table.spread) {
      r.starts = static_cast<int>(bests.size());
      r.spread = std::array<double, 5>{quantile(bests, 0.0), quantile(bests, 0.25), quantile(bests, 0.5),
                                       quantile(bests, 0.75), quantile(bests, 1.0)};
    }
    table.rows.push_back(std::move(r));
  }
  return max_velocity_text(table);
}

std::string success_rate_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records) {
  const bool crab = spec.motion == MotionType::Crab, density = spec.terrain.generated();
  std::string out = sweep_cell_header(crab, density) + ",speed_mps,samples,successes,success_rate\n";
  for (const auto& [key, starts] : cells_of(spec, runs, records)) {
    std::map<double, std::pair<int, int>> by_speed;
    for (const auto& [k, list] : starts)
      for (const auto& [v, r] : list) {
        auto& [n, ok] = by_speed[v];
        ++n;
        ok += r->success ? 1 : 0;
      }
    const SweepCell cell = cell_of(spec, key);
    for (const auto& [v, counts] : by_speed) {
      append_sweep_cell(out, cell, crab, density);
      out += "," + fmt(v) + "," + std::to_string(counts.first) + "," + std::to_string(counts.second) +
             "," + fmt(static_cast<double>(counts.second) / counts.first) + "\n";
    }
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
