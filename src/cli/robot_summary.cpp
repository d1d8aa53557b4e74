// SPDX-License-Identifier: MIT
#include "robot_summary.hpp"

#include <sstream>

#include "crawlsim/core/format.hpp"
#include "crawlsim/robot/joint_chain.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim::cli {

namespace {

std::string point(const Vec2& p) { return "(" + format_double(p.x(), "%.4f") + ", " + format_double(p.y(), "%.4f") + ")"; }

std::string kinematics_text(const LegModel& leg) {
  const auto model = leg.joint_model();
  if (!model) return "areas only (no joints)";
  std::string s = dynamic_cast<const JointChainLeg*>(model.get()) ? "chain" : "three-dof";
  for (int k = 0; k < model->joint_count(); ++k)
    s += (k ? ", " : ": ") + model->joint_names()[static_cast<std::size_t>(k)] + " [" + format_double(model->limits(k).x(), "%.3f") +
         ", " + format_double(model->limits(k).y(), "%.3f") + "]";
  return s + " rad";
}

}  // namespace

std::string robot_summary_text(const RobotConfig& robot, const UrdfImport* import) {
  const RobotModel& r = robot.model;
  std::ostringstream o;
  o << "robot " << r.name << " (" << robot.file << ")\n";
  for (const LegModel& leg : r.legs) {
    o << "  " << leg_name(leg.id) << "  pivot " << point(leg.pivot_B) << " m, area " << format_double(leg.area.area(), "%.4f")
      << " m² (" << leg.area.vertices_B().size() << " vertices, centre " << point(leg.area.centroid_B()) << "), "
      << kinematics_text(leg) << "\n";
    if (import) {
      const ChainArea& a = import->areas[leg.id];
      o << "      foot link " << import->foot_links[leg.id] << "; area "
        << (a.from_fig2b ? "the Fig. 2b polygon of this layout" : "derived from the kinematics") << ", " << a.checked_points
        << " points checked reachable\n";
    }
  }
  o << "  body: " << (r.body.mass_kg ? format_double(*r.body.mass_kg, "%.4g") + " kg" : std::string("no mass")) << ", CoM "
    << point(r.com_B) << " m at " << format_double(r.body.com_height_m, "%.4f") << " m above the ground\n";
  const VmaxResult v = compute_vmax(vmax_inputs_from_robot(r, robot.file));
  o << "  stroke l_step " << format_double(v.inputs.l_step, "%.4f") << " m, gap d "
    << (v.inputs.d ? format_double(*v.inputs.d, "%.4f") : std::string("-")) << " m, t_step " << format_double(v.inputs.t_step, "%.4f")
    << " s: V_max " << (v.violation.empty() ? format_double(v.vmax, "%.4f") + " m/s (eq. 4)" : "none (" + v.violation + ")") << "\n";
  if (import && !import->ignored_links.empty()) {
    o << "  links off the legs' chains (masses folded in):";
    for (const std::string& l : import->ignored_links) o << " " << l;
    o << "\n";
  }
  return o.str();
}

std::string format_robot_check(const RobotCheck& check) {
  std::ostringstream o;
  for (LegId id : kAllLegs) {
    if (!check.has_kinematics[id]) {
      o << "  check " << leg_name(id) << ": no kinematics to check against\n";
      continue;
    }
    o << "  check " << leg_name(id) << ": " << check.checked[id] << " points of the area";
    if (check.unreachable_B[id]) o << ", " << point(*check.unreachable_B[id]) << " OUT OF REACH inside the joint limits\n";
    else o << ", all reachable inside the joint limits\n";
  }
  return o.str();
}

}  // namespace crawlsim::cli
