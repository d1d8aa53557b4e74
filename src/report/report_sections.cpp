// SPDX-License-Identifier: MIT
#include "crawlsim/report/report_sections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/report/markdown_html.hpp"
#include "crawlsim/report/robot_drawing.hpp"

namespace crawlsim {

namespace {

constexpr double kMaxReportSeconds = 1e9;

std::string f2(double v) { return format_double(v, "%.2f"); }

std::string cell(const JsonNode& n, const char* key) {
  if (!n.has(key)) return "—";
  const auto& v = n.at(key).raw();
  if (v.is_string()) return md_code(n.string(key), true);
  if (v.is_number()) return format_double(n.number_in(key, 0.0, kMaxReportSeconds), "%.1f");
  return "—";
}

}  // namespace

std::string robot_section(const std::string& dir, ReportFiles& files) {
  const std::string file = first_spec_file(dir);
  if (file.empty()) return "";
  const SweepSpec spec = SweepSpec::from_json(load_json_file(file), file);
  const RobotModel robot = parse_robot(spec.robot_source, file + "#/robot").model;
  std::vector<std::array<Vec2, kLegCount>> stances;
  for (const StartStance& s : sweep_stances(spec, robot, sweep_terrains(spec, robot)))
    if (s.start > 0) stances.push_back(s.feet_B);
  files[dir + "/robot.svg"] = (robot_top_view(robot, "The robot swept: " + robot.name + " (top view, frame B)", stances));
  std::string md = "[![Top view of the robot: body, pivots, reachable areas, initial stance and CoM](robot.svg)](robot.svg)\n\n";
  std::string per_sweep;
  for (const char* m : kReportSweeps) {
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
  for (const char* m : kReportSweeps) {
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

namespace {

/// The cell formats of max_velocity.csv's actuator columns (force, friction, a torque per joint,
/// speed, power).
std::vector<const char*> actuator_formats(std::size_t joints) {
  std::vector<const char*> formats{"%.1f", "%.3f"};
  formats.insert(formats.end(), joints, "%.2f");
  formats.insert(formats.end(), {"%.2f", "%.1f"});
  return formats;
}

std::string actuator_header(const std::vector<std::string>& joints) {
  std::string torques, rule = "|---|---|---|---|---|";
  for (std::string words : joints) {
    std::replace(words.begin(), words.end(), '_', '-');
    torques += "peak " + words + " torque [N·m] | ";
    rule += "---|";
  }
  return "| gait | curves with a success | fastest run | peak normal force [N] | friction coefficient needed | " + torques +
         "peak joint speed [rad/s] | peak joint power [W] |\n" + rule + "---|---|\n";
}

/// The row of one gait: its curves with actuator peaks, the fastest run and the largest peaks; "" without curves.
std::string actuator_row(const std::string& motion, const std::string& gait, const std::vector<MaxVelocityRow>& rows) {
  const std::size_t joints = rows.front().torque_joints.size();
  std::vector<double> env(rows.front().actuators.size(), std::nan(""));
  int curves = 0;
  double fastest = 0.0, fastest_param = 0.0;
  for (const auto& r : rows) {
    if (r.gait != gait || r.actuators.size() != env.size() || std::isnan(r.actuators[0])) continue;
    ++curves;
    if (r.max_success > fastest) {
      fastest = r.max_success;
      fastest_param = r.param;
    }
    for (std::size_t k = 0; k < env.size(); ++k)
      if (!std::isnan(r.actuators[k]) && !(r.actuators[k] <= env[k])) env[k] = r.actuators[k];
  }
  if (curves == 0) return "";
  const std::string param = motion == "crab" ? f2(fastest_param * 180.0 / kPi) + "°" : "r = " + f2(fastest_param) + " m";
  std::string out = "| " + gait + " | " + std::to_string(curves) + " | " + f2(fastest) + " m/s (" + param + ") |";
  const std::vector<const char*> formats = actuator_formats(joints);
  for (std::size_t k = 0; k < env.size() && k < formats.size(); ++k)
    out += " " + (std::isnan(env[k]) ? std::string("—") : format_double(env[k], formats[k])) + " |";
  return out + "\n";
}

}  // namespace

std::string actuator_section(const std::string& motion, const std::vector<MaxVelocityRow>& rows) {
  if (rows.empty()) return "";
  std::string out;
  for (const std::string gait : {"wave", "random", "periodic"}) out += actuator_row(motion, gait, rows);
  if (out.empty()) return out;
  return "\n## Actuator requirements — " + motion +
         "\n\nLargest value over the fastest successful run of every curve (crab angle or radius; with starts, of start 0) of the sweep; the "
         "robot's body.mass is an example value unless the robot file says otherwise. Torques need three-dof legs. The friction "
         "coefficient is the largest |f_t|/f_n of a stance foot; the four-foot force split (docs/model.md, \"Actuator requirements\") leaves "
         "a foot about to be lifted almost no normal force but its share of the horizontal force, so the value grows "
         "without bound near lift-offs: a large one describes that split, not a ground the robot needs.\n\n" +
         actuator_header(rows.front().torque_joints) + out;
}

std::string files_section(const std::string& dir, const ReportFiles& files) {
  std::string out = "## Files\n\n";
  for (const std::string f : {"robot.svg", "fig13a.svg", "fig13b.svg", "fig13c.svg", "success_forward.svg", "terrain.svg", "vmax.json",
                              "provenance.json"})
    if (files.count(dir + "/" + f) || (f.find(".svg") == std::string::npos && std::filesystem::exists(dir + "/" + f)))
      out += "- [" + f + "](" + f + ")\n";
  for (const char* m : kReportSweeps)
    for (const std::string f : {"runs.csv", "max_velocity.csv", "success_rate.csv", "starts.csv", "sweep.json", "provenance.json"})
      if (std::filesystem::exists(dir + "/" + m + "/" + f)) out += "- [" + std::string(m) + "/" + f + "](" + m + "/" + f + ")\n";
  return out;
}

}  // namespace crawlsim
