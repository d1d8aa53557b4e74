// SPDX-License-Identifier: MIT
#include "crawlsim/report/explain.hpp"

#include <stdexcept>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/motion_config.hpp"

namespace crawlsim {

namespace {

nlohmann::json region_json(const ConvexRegion& r) {
  nlohmann::json verts = nlohmann::json::array();
  for (const auto& v : r.vertices())
    verts.push_back({{"exact", {exact::to_rational_string(v.x()), exact::to_rational_string(v.y())}},
                     {"double", {exact::to_double(v.x()), exact::to_double(v.y())}}});
  return {{"vertices", verts}, {"area_m2", r.empty() ? 0.0 : r.area()}};
}

}  // namespace

std::string explain_time_note(const ExplainInput& in) {
  if (!in.time_request || !in.time_request->past_end()) return "";
  return "--time " + format_double(in.time_request->t, "%g") + " s is past the run's end (" + format_double(in.time_request->run_end, "%.3f") +
         " s): explaining its last decision, at t = " + format_double(in.t, "%.3f") + " s";
}

ExplainOutput explain_decision(const ExplainInput& in) {
  const auto motion = make_motion(in.motion, in.robot.model.com_B);
  const GaitGenerator gen(in.robot.model, *motion, in.gait, in.kernel, in.terrain.get());
  ExplainOutput out;
  out.trace = std::make_shared<DecisionTrace>();
  out.decision = gen.calculate(in.t, in.lt, in.feet_W, out.trace.get());
  if (in.kernel == KernelKind::Filtered) {
    const FootholdDecision fast = gen.calculate(in.t, in.lt, in.feet_W);
    const auto& d = out.decision;
    const bool same = fast.found == d.found && fast.reason == d.reason && fast.nlt == d.nlt &&
                      fast.foothold_W == d.foothold_W && fast.km_lt == d.km_lt && fast.km_min == d.km_min &&
                      fast.td_d == d.td_d && fast.attempts.size() == d.attempts.size();
    if (!same) throw std::logic_error("explain: the filtered kernel's decision differs from the exact kernel's");
  }
  return out;
}

nlohmann::json explain_json(const ExplainInput& in, const ExplainOutput& out) {
  const FootholdDecision& d = out.decision;
  const DecisionTrace& tr = *out.trace;
  nlohmann::json j;
  j["t"] = in.t;
  j["LT"] = std::string(leg_name(d.lt));
  j["found"] = d.found;
  j["reason"] = d.reason;
  j["NLT"] = d.nlt ? nlohmann::json(std::string(leg_name(*d.nlt))) : nlohmann::json(nullptr);
  j["P"] = d.found ? nlohmann::json::array({d.foothold_W.x(), d.foothold_W.y()}) : nlohmann::json(nullptr);
  if (tr.chosen) j["P_exact"] = {exact::to_rational_string(tr.chosen->x()), exact::to_rational_string(tr.chosen->y())};
  j["km_lt"] = d.km_lt;
  j["km_min"] = d.km_min;
  j["td_min"] = d.td_min;
  j["td_d"] = d.td_d;
  j["area_o"] = d.o_relaxed ? "relaxed" : "strict";
  nlohmann::json feet;
  const PerLeg<Vec2> feet_W(in.feet_W);
  for (LegId leg : kAllLegs) feet[std::string(leg_name(leg))] = {feet_W[leg].x(), feet_W[leg].y()};
  j["feet"] = feet;
  j["areas"]["D"] = region_json(tr.D);
  for (const auto& r : tr.O_rings) j["areas"]["O_rings"].push_back(region_json(r));
  for (const auto& r : tr.OD) j["areas"]["OD"].push_back(region_json(r));
  for (const PieceTrace& p : tr.pieces)
    j["areas"]["pieces"].push_back({{"NLT", std::string(leg_name(p.nlt))}, {"s_lift", exact::to_double(p.s_lift)},
                                    {"s_lift_exact", exact::to_rational_string(p.s_lift)},
                                    {"A", region_json(p.area_a)}, {"B", region_json(p.area_b)}, {"C", region_json(p.area_c)},
                                    {"landed", region_json(p.landed)}, {"next_lift", region_json(p.next_lift)},
                                    {"piece", region_json(p.piece)}});
  for (const auto& r : tr.combined) j["areas"]["combined"].push_back(region_json(r));
  nlohmann::json tried = nlohmann::json::array();
  for (const NltAttempt& a : d.attempts)
    tried.push_back({{"NLT", std::string(leg_name(a.nlt))}, {"pieces", a.pieces}, {"rejected", a.rejected}});
  j["NLT_tried"] = tried;
  if (in.time_request) {
    j["time_request"] = {{"t", in.time_request->t}, {"run_end_time", in.time_request->run_end}, {"past_run_end", in.time_request->past_end()}};
    if (in.time_request->past_end()) j["time_request"]["note"] = explain_time_note(in);
  }
  j["config"] = {{"motion", motion_to_json(in.motion)}, {"gait", gait_to_json(in.gait, true)}, {"robot_file", in.robot.file}};
  return j;
}

}  // namespace crawlsim
