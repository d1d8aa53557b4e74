// SPDX-License-Identifier: MIT
#include "crawlsim/sim/run_events.hpp"

namespace crawlsim {

namespace {

nlohmann::json point_json(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }
std::string name(LegId leg) { return std::string(leg_name(leg)); }

nlohmann::json to_json(const LiftEvent& e) {
  return {{"t", e.t}, {"event", "lift"}, {"leg", name(e.leg)}, {"from", point_json(e.from_W)},
          {"to", point_json(e.to_W)}, {"touchdown_t", e.touchdown_t}};
}

nlohmann::json to_json(const TouchdownEvent& e) {
  return {{"t", e.t}, {"event", "touchdown"}, {"leg", name(e.leg)}, {"at", point_json(e.at_W)}};
}

nlohmann::json to_json(const DecisionEvent& e) {
  const FootholdDecision& d = *e.decision;
  nlohmann::json j{{"t", d.t}, {"event", "decision"}, {"LT", name(d.lt)}, {"found", d.found},
                   {"km_min", d.km_min}, {"td_min", d.td_min}, {"td_d", d.td_d}, {"exit_sp", d.exit_sp},
                   {"area_o", d.o_relaxed ? "relaxed" : "strict"},
                   {"vertices", {{"O", d.o_vertices}, {"D", d.d_vertices}, {"OD", d.od_vertices}}}};
  nlohmann::json tried = nlohmann::json::array();
  for (const NltAttempt& a : d.attempts)
    tried.push_back({{"NLT", name(a.nlt)}, {"lift_samples", a.lift_samples}, {"pieces", a.pieces},
                     {"vertices", a.vertices}, {"rejected", a.rejected}});
  j["NLT_tried"] = tried;
  if (d.found) {
    j["P"] = point_json(d.foothold_W);
    j["NLT"] = name(*d.nlt);
    j["km_lt"] = d.km_lt;
  } else {
    j["reason"] = d.reason;
  }
  return j;
}

nlohmann::json to_json(const EndEvent& e) {
  if (e.success) return {{"t", e.t}, {"event", "success"}};
  return {{"t", e.t}, {"event", "failure"}, {"reason", e.reason},
          {"leg", e.leg ? nlohmann::json(name(*e.leg)) : nlohmann::json(nullptr)}};
}

nlohmann::json to_json(const OtherEvent& e) { return e.json; }

}  // namespace

std::string event_line(const RunEvent& event) {
  return std::visit([](const auto& e) { return to_json(e).dump(); }, event);
}

}  // namespace crawlsim
