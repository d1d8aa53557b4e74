// SPDX-License-Identifier: MIT
#include "crawlsim/theory/vmax.hpp"

#include <cstdio>
#include <sstream>

#include "crawlsim/core/format.hpp"
#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/core/paper_reference.hpp"

namespace crawlsim {

namespace {
/// Whether equation i is the bound (the last one) of inputs that break the theory's assumptions.
bool bound_fails(const VmaxResult& r, std::size_t i) { return !r.violation.empty() && i + 1 == r.equations.size(); }
}  // namespace

VmaxResult compute_vmax(const VmaxInputs& in) {
  VmaxResult r;
  r.inputs = in;
  const double ls = in.l_step, t = in.t_step;
  r.equations.push_back({"(1)", "V = l / (4 t_step), l = l_step", ls / (4.0 * t),
                         "support patterns of Fig. 9, body motion during the step ignored"});
  r.equations.push_back({"(3)", "V = l_step / (3 t_step)", ls / (3.0 * t), "eqs. (1)+(2): rear foot reaches front foot (d = 0)"});
  if (in.d && !in.a) {
    r.vmax = (ls + *in.d) / (7.0 * t);
    r.l_actual = ls + t * r.vmax;
    r.a_used = 0.5 * (r.l_actual - *in.d);
    r.equations.push_back({"(2)+(4)", "V = (l_step + d) / (7 t_step)", r.vmax,
                           "a = (l - d)/2 solved with l = l_step + t_step V"});
    if (r.a_used < 0.0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "d = %.4f m exceeds the step l = %.4f m, so a = (l - d)/2 = %.4f m < 0", *in.d,
                    r.l_actual, r.a_used);
      r.violation = buf;
    }
  } else {
    r.a_used = in.a.value_or(paper::kA);
    r.vmax = (ls - r.a_used) / (3.0 * t);
    r.l_actual = ls + t * r.vmax;
    r.equations.push_back({"(4)", "V = (l_step - a) / (3 t_step)", r.vmax, "a given"});
    if (!(r.a_used < ls)) r.violation = "a must be smaller than l_step (the CoM cannot travel a full stroke while two legs move)";
  }
  return r;
}

VmaxInputs vmax_inputs_from_robot(const RobotModel& robot, const std::string& robot_file) {
  VmaxInputs in;
  in.l_step = robot.stroke_x();
  in.d = robot.gap_d();
  in.source = "robot " + robot_file;
  if (robot.transfer.theory_t_step) {
    in.t_step = *robot.transfer.theory_t_step;
    in.t_step_source = "robot transfer.theory_t_step";
  } else {
    in.t_step = robot.transfer.duration(in.l_step);
    in.t_step_source = "transfer profile (l_step + 2 clearance) / foot_speed";
  }
  return in;
}

std::string format_vmax_text(const VmaxResult& r) {
  std::ostringstream os;
  char buf[256];
  os << "crawlsim vmax — theoretical maximum crawl velocity (Dresscher et al. 2014, Sec. 4)\n";
  os << "inputs (" << r.inputs.source << "):\n";
  std::snprintf(buf, sizeof buf, "  l_step = %.4f m\n  t_step = %.4f s   (%s)\n", r.inputs.l_step, r.inputs.t_step,
                r.inputs.t_step_source.c_str());
  os << buf;
  if (r.inputs.d) {
    std::snprintf(buf, sizeof buf, "  d      = %.4f m\n", *r.inputs.d);
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "  a      = %.4f m   (%s)\n\n", r.a_used, r.inputs.a ? "given" : (r.inputs.d ? "solved" : "paper"));
  os << buf;
  std::snprintf(buf, sizeof buf, "  %-8s %-34s %10s\n", "eq.", "formula", "V [m/s]");
  os << buf;
  for (std::size_t i = 0; i < r.equations.size(); ++i) {
    const auto& e = r.equations[i];
    if (bound_fails(r, i)) std::snprintf(buf, sizeof buf, "  %-8s %-34s %10s\n", e.label.c_str(), e.formula.c_str(), "n/a");
    else std::snprintf(buf, sizeof buf, "  %-8s %-34s %10.4f\n", e.label.c_str(), e.formula.c_str(), e.value);
    os << buf;
  }
  if (!r.violation.empty()) {
    os << "\nthe theory does not apply: " << r.violation << "\n";
    return os.str();
  }
  std::snprintf(buf, sizeof buf, "\nV_max = %.4f m/s (l = l_step + t_step V = %.4f m)\n", r.vmax, r.l_actual);
  os << buf;
  return os.str();
}

nlohmann::json vmax_to_json(const VmaxResult& r) {
  nlohmann::json j;
  j["inputs"] = {{"l_step", tidy_decimal(r.inputs.l_step)}, {"t_step", tidy_decimal(r.inputs.t_step)}, {"source", r.inputs.source},
                 {"t_step_source", r.inputs.t_step_source}};
  if (r.inputs.a) j["inputs"]["a"] = tidy_decimal(*r.inputs.a);
  if (r.inputs.d) j["inputs"]["d"] = tidy_decimal(*r.inputs.d);
  j["l_step"] = tidy_decimal(r.inputs.l_step);
  j["t_step"] = tidy_decimal(r.inputs.t_step);
  if (r.inputs.d) j["d"] = tidy_decimal(*r.inputs.d);
  j["a"] = tidy_decimal(r.a_used);
  j["l"] = tidy_decimal(r.l_actual);
  j["V"] = tidy_decimal(r.vmax);
  if (!r.violation.empty()) {
    j["V"] = nullptr;
    j["violation"] = r.violation;
  }
  nlohmann::json eqs = nlohmann::json::array();
  for (std::size_t i = 0; i < r.equations.size(); ++i) {
    const auto& e = r.equations[i];
    nlohmann::json eq{{"equation", e.label}, {"formula", e.formula}, {"V", tidy_decimal(e.value)}, {"note", e.note}};
    if (bound_fails(r, i)) eq["V"] = nullptr;
    eqs.push_back(eq);
  }
  j["equations"] = eqs;
  return j;
}

}  // namespace crawlsim
