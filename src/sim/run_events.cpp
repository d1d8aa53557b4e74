// SPDX-License-Identifier: MIT
#include "crawlsim/sim/run_events.hpp"

#include <algorithm>

#include <initializer_list>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace crawlsim {

namespace {

// ---- the writer: one JSON object per event (nlohmann sorts the keys) ----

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

nlohmann::json to_json(const JointLimitEvent& e) {
  nlohmann::json j{{"t", e.t}, {"event", "joint_limit"}, {"leg", name(e.leg)}, {"joint", e.joint},
                   {"phase", e.swing ? "swing" : "stance"}};
  if (e.q) j["q"] = *e.q;
  return j;
}

nlohmann::json to_json(const NegativeNormalForceEvent& e) {
  return {{"t", e.t}, {"event", "negative_normal_force"}, {"leg", name(e.leg)}, {"fz", e.fz}};
}

nlohmann::json to_json(const PlannerEvent& e) {
  return {{"t", e.t}, {"event", "planner"}, {"action", std::string(planner_action_name(e.action))}, {"reason", e.reason}};
}

// ---- the reader: the same fields, through the io layer's checked view ----

/// The field, which must be one of `choices` (JsonNode::one_of's message).
std::string choice(const EventFields& e, const char* key, std::initializer_list<const char*> choices) {
  const std::string s = e.text(key);
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  e.fail(key, "expected one of " + list + ", found \"" + s + "\"");
}

LiftEvent read_lift(const EventFields& e, double t) {
  LiftEvent l;
  l.t = t;
  l.leg = e.leg("leg");
  l.touchdown_t = e.time("touchdown_t");
  l.from_W = e.point("from");
  l.to_W = e.point("to");
  return l;
}

DecisionEvent read_decision(const EventFields& e, double t) {
  auto d = std::make_shared<FootholdDecision>();
  d->t = t;
  d->lt = e.leg("LT");
  d->found = e.flag("found");
  d->km_min = e.number("km_min");
  d->td_min = e.number("td_min");
  d->td_d = e.number("td_d");
  d->exit_sp = e.number("exit_sp");
  d->o_relaxed = e.has("area_o") && choice(e, "area_o", {"strict", "relaxed"}) == "relaxed";
  const std::unique_ptr<EventFields> v = e.object("vertices");
  d->o_vertices = v->count("O");
  d->d_vertices = v->count("D");
  d->od_vertices = v->count("OD");
  for (const std::unique_ptr<EventFields>& a : e.objects("NLT_tried"))
    d->attempts.push_back({a->leg("NLT"), a->count("lift_samples"), a->count("pieces"), a->count("vertices"), a->text("rejected")});
  if (d->found) {
    d->foothold_W = e.point("P");
    d->nlt = e.leg("NLT");
    d->km_lt = e.number("km_lt");
  } else {
    d->reason = e.text("reason");
  }
  return DecisionEvent(std::shared_ptr<const FootholdDecision>(std::move(d)));
}

EndEvent read_failure(const EventFields& e, double t) {
  EndEvent end{t, false, e.text("reason"), std::nullopt};
  if (!e.is_null("leg")) end.leg = e.leg("leg");
  return end;
}

JointLimitEvent read_joint_limit(const EventFields& e, double t) {
  JointLimitEvent j;
  j.t = t;
  j.leg = e.leg("leg");
  j.joint = e.text("joint");
  j.swing = choice(e, "phase", {"swing", "stance"}) == "swing";
  if (e.has("q")) j.q = e.number("q");
  return j;
}

}  // namespace

std::string event_line(const RunEvent& event) {
  return std::visit([](const auto& e) { return to_json(e).dump(); }, event);
}

double event_time(const RunEvent& event) {
  return std::visit(
      [](const auto& e) {
        if constexpr (std::is_same_v<std::decay_t<decltype(e)>, DecisionEvent>) return e.decision->t;
        else return e.t;
      },
      event);
}

RunEvent read_event(const EventFields& e) {
  const std::string kind = e.text("event");
  const double t = e.time("t");
  if (kind == "touchdown") {
    const LegId leg = e.leg("leg");
    return TouchdownEvent{t, leg, e.point("at")};
  }
  if (kind == "lift") return read_lift(e, t);
  if (kind == "decision") return read_decision(e, t);
  if (kind == "success") return EndEvent{t, true, {}, std::nullopt};
  if (kind == "failure") return read_failure(e, t);
  if (kind == "joint_limit") return read_joint_limit(e, t);
  if (kind == "negative_normal_force") {
    const LegId leg = e.leg("leg");
    return NegativeNormalForceEvent{t, leg, e.number("fz")};
  }
  if (kind == "planner") {
    const std::string action = e.text("action");
    const auto at = std::find(kPlannerActionNames.begin(), kPlannerActionNames.end(), action);
    if (at == kPlannerActionNames.end()) {
      std::string list;
      for (std::string_view n : kPlannerActionNames) list += (list.empty() ? "" : ", ") + std::string(n);
      e.fail("action", "expected one of " + list + ", found \"" + action + "\"");
    }
    return PlannerEvent{t, static_cast<PlannerAction>(at - kPlannerActionNames.begin()), e.text("reason")};
  }
  e.fail("event", "expected one of decision, lift, touchdown, joint_limit, negative_normal_force, planner, success, failure, found \"" +
                      kind + "\"");
}

}  // namespace crawlsim
