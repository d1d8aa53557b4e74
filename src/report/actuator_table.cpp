// SPDX-License-Identifier: MIT
#include "crawlsim/report/actuator_table.hpp"

#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

/// A peak at most this (a joint that never moves or loads, up to rounding) is shown without the
/// leg and instant where it occurred.
constexpr double kUnplacedPeak = 1e-9;

std::string value(const nlohmann::json& peak, const char* fmt) {
  if (!peak.is_object()) return "-";
  return format_double(peak.at("value").get<double>(), fmt);
}

std::string where(const nlohmann::json& peak) {
  if (!peak.is_object() || !(peak.at("value").get<double>() > kUnplacedPeak)) return "";
  std::string s = peak.contains("leg") ? peak["leg"].get<std::string>() + ", " : std::string();
  return "(" + s + "t = " + format_double(peak.at("t").get<double>(), "%.2f") + " s)";
}

std::string pad(const std::string& s, std::size_t w, bool right) {
  if (s.size() >= w) return s;
  return right ? std::string(w - s.size(), ' ') + s : s + std::string(w - s.size(), ' ');
}

struct Row {
  std::string leg, joint, torque, speed, power;
};

std::string joints_section(const nlohmann::json& a, bool md, bool forces, const std::vector<std::string>& joint_names) {
  std::string out;
  std::vector<Row> rows;
  for (const auto& [leg, joints] : a["legs"].items())
    for (const std::string& jn : joint_names) {
      if (!joints.contains(jn)) continue;
      const auto& j = joints.at(jn);
      rows.push_back({leg, jn, forces ? value(j.at("peak_abs_torque_Nm"), "%.2f") : "-",
                      value(j.at("peak_abs_speed_rad_s"), "%.2f"), forces ? value(j.at("peak_abs_power_W"), "%.1f") : "-"});
    }
  for (const std::string& jn : joint_names) {
    if (!a["joints"].contains(jn)) continue;
    const auto& j = a["joints"].at(jn);
    rows.push_back({"all", jn, forces ? value(j.at("peak_abs_torque_Nm"), "%.2f") : "-",
                    value(j.at("peak_abs_speed_rad_s"), "%.2f"), forces ? value(j.at("peak_abs_power_W"), "%.1f") : "-"});
  }
  if (md) {
    out += "| leg | joint | peak \\|τ\\| [N·m] | peak \\|q̇\\| [rad/s] | peak \\|τ·q̇\\| [W] |\n|---|---|---|---|---|\n";
    for (const Row& r : rows)
      out += "| " + r.leg + " | " + r.joint + " | " + r.torque + " | " + r.speed + " | " + r.power + " |\n";
  } else {
    out += "  leg  joint        peak |tau| [N m]  peak |qd| [rad/s]  peak |tau qd| [W]\n";
    for (const Row& r : rows)
      out += "  " + pad(r.leg, 4, false) + " " + pad(r.joint, 10, false) + pad(r.torque, 18, true) + pad(r.speed, 19, true) +
             pad(r.power, 19, true) + "\n";
  }
  out += md ? "\n" : "";
  for (const std::string& jn : joint_names) {
    if (!a["joints"].contains(jn)) continue;
    const auto& j = a["joints"].at(jn);
    const std::string at_torque = forces ? where(j["peak_abs_torque_Nm"]) : "";
    const std::string at_speed = where(j["peak_abs_speed_rad_s"]);
    if (!at_torque.empty() || !at_speed.empty())
      out += std::string(md ? "- " : "") + jn + ": peak torque " + (at_torque.empty() ? "0" : at_torque) + ", peak speed " +
             (at_speed.empty() ? "0" : at_speed) + "\n";
  }
  return out;
}

std::string forces_section(const nlohmann::json& a, bool md) {
  std::string out;
  const auto& neg = a["negative_normal_force"];
  out += std::string(md ? "- " : "") + "peak normal force " + value(a["peak_normal_force_N"], "%.2f") + " N " +
         where(a["peak_normal_force_N"]) + "; friction coefficient needed " + value(a["max_friction_coefficient"], "%.4f") +
         (where(a["max_friction_coefficient"]).empty() ? std::string(" (no horizontal force)")
                                                       : " " + where(a["max_friction_coefficient"])) + "; negative normal forces: " +
         (neg["samples"].get<long>() == 0 ? std::string("none")
                                          : std::to_string(neg["samples"].get<long>()) + " samples, first " +
                                                neg["first"]["leg"].get<std::string>() + " at t = " +
                                                format_double(neg["first"]["t"].get<double>(), "%.2f") + " s") +
         "\n";
  if (a.contains("feet")) {
    std::string per;
    for (const auto& [leg, f] : a["feet"].items())
      per += (per.empty() ? "" : ", ") + leg + " " + value(f["peak_normal_force_N"], "%.1f") + " N / μ " +
             value(f["max_friction_coefficient"], "%.3f");
    out += std::string(md ? "- " : "") + "per foot, peak normal force / friction coefficient needed: " + per + "\n";
  }
  return out;
}

std::string limits_section(const nlohmann::json& l, bool md, const std::vector<std::string>& joint_names) {
  if (l["inside"].get<bool>())
    return std::string(md ? "- " : "") + "joint limits: every foot, on the ground and on the swing profile, stays inside\n";
  const auto& f = l["first"];
  std::string out = std::string(md ? "- " : "") + "joint limits: WARNING — " + std::to_string(l["excursions"].get<long>()) +
                    " excursions (" + std::to_string(l["samples_outside"].get<long>()) + " samples); first at t = " +
                    format_double(f["t"].get<double>(), "%.2f") + " s: " + f["leg"].get<std::string>() + " " +
                    f["joint"].get<std::string>() + " (" + f["phase"].get<std::string>() + ")\n";
  for (const std::string& jn : joint_names) {
    const auto& w = l["largest_excess_rad"].value(jn, nlohmann::json());
    if (w.is_object())
      out += std::string(md ? "  - " : "    ") + jn + " beyond its limits by up to " + value(w, "%.3f") + " rad " + where(w) + "\n";
  }
  return out;
}

}  // namespace

std::string actuator_table(const nlohmann::json& a, const std::string& title, TableFormat format,
                           const std::vector<std::string>& joint_names) {
  const bool md = format == TableFormat::Markdown;
  const bool forces = a.contains("mass_kg");
  std::string out = md ? "#### " + title + "\n\n" : title + "\n";
  if (forces)
    out += "body " + format_double(a["mass_kg"].get<double>(), "%g") + " kg, CoM " +
           format_double(a["com_height_m"].get<double>(), "%.3f") + " m above the ground, g = " +
           format_double(a["gravity_mps2"].get<double>(), "%g") + " m/s²; ";
  out += "peaks over " + std::to_string(a.value("samples", 0L)) + " samples, every " +
         format_double(a.value("sample_period_s", 0.0), "%g") + " s\n" + (md ? "\n" : "");
  if (a.contains("joints"))
    out += joints_section(a, md, forces, joint_names);
  else
    out += std::string(md ? "- " : "") + "no three-dof legs: joint angles, speeds and torques need legs of type three-dof\n";
  if (forces)
    out += forces_section(a, md);
  else
    out += std::string(md ? "- " : "") + "no body.mass: forces, torques and power need the body mass\n";
  if (a.contains("joint_limits")) out += limits_section(a["joint_limits"], md, joint_names);
  return out;
}

}  // namespace crawlsim
