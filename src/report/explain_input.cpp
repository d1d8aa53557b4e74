// SPDX-License-Identifier: MIT
#include <algorithm>
#include <array>
#include <cmath>
#include <variant>

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/report/explain.hpp"

namespace crawlsim {

namespace {

std::string f3(double v) { return format_double(v, "%.3f"); }

StartStance start_stance(const JsonNode& start, const RobotModel& robot) {
  StartStance stance;
  stance.kind = start.one_of("kind", {"config", "random", "perturbed"}, std::string("config"));
  const JsonNode feet = start.at("feet_B");
  PerLeg<Vec2> feet_B;
  for (LegId l : kAllLegs) {
    const JsonNode f = feet.at(std::string(leg_name(l)));
    feet_B[l] = f.as_vec2();
    if (!robot.leg(l).area.contains_B(feet_B[l])) f.fail("the foot is outside " + std::string(leg_name(l)) + "'s reachable area");
  }
  stance.feet_B = feet_B.array();
  return stance;
}

/// A commanded run's path was predicted anew at every instant, which explain cannot rebuild
/// from the folder: it replays Fig. 12's motions only.
void refuse_commanded_run(const JsonNode& config, const std::string& dir) {
  if (!config.has("motion")) return;
  const JsonNode motion = config.at("motion");
  if (motion.raw().is_object() && motion.has("file") && motion.has("planner"))
    throw UsageError("crawlsim explain: " + dir + " is a commanded run (" + motion.raw().value("type", std::string("?")) +
                     "); explain replays runs of Fig. 12's motions (crab, turn, crab-turn) only");
}

}  // namespace

ExplainInput explain_input_from_state(const std::string& path, const RobotConfig& robot, const MotionSpec& motion,
                                      const GaitParams& gait) {
  const nlohmann::json doc = load_json_file(path, kMaxConfigBytes);
  const JsonNode root(doc, path, "");
  root.allow_only({"t", "lt", "feet"});
  ExplainInput in;
  in.robot = robot;
  in.motion = motion;
  in.gait = gait;
  in.t = root.number_in("t", 0.0, limits::kMaxDuration);
  const JsonNode lt = root.at("lt");
  const auto leg = parse_leg(lt.as_string());
  if (!leg) lt.fail("unknown leg name");
  in.lt = *leg;
  const JsonNode feet = root.at("feet");
  feet.allow_only({"LF", "RF", "RR", "LR"});
  if (gait.mode == GaitMode::Periodic)
    throw UsageError("crawlsim explain --state: the periodic gait has no foothold search to explain (use wave or random)");
  const auto profile = make_motion(motion, robot.model.com_B);
  const Pose2 pose = profile->body_pose(profile->path_length(in.t));
  for (LegId l : kAllLegs) {
    const JsonNode f = feet.at(std::string(leg_name(l)));
    in.feet_W[l] = limits::world_point(f);
    if (!robot.model.leg(l).area.contains_B(pose.to_body(in.feet_W[l])))
      f.fail("the foot is outside " + std::string(leg_name(l)) + "'s reachable area at t = " + format_double(in.t, "%.6g") + " s");
  }
  in.source = "state " + path;
  return in;
}

ExplainInput explain_input_from_run(const std::string& dir, std::optional<int> decision, std::optional<double> time) {
  const nlohmann::json summary = load_json_file(dir + "/summary.json");
  const JsonNode cfg(summary, dir + "/summary.json", "");
  const JsonNode config = cfg.at("config");
  refuse_commanded_run(config, dir);
  ExplainInput in;
  in.robot = parse_robot(config.at("robot").raw(), dir + "/summary.json#/config/robot");
  in.motion = parse_motion(config.at("motion").raw(), dir + "/summary.json#/config/motion");
  in.gait = parse_gait(config.at("gait").raw(), dir + "/summary.json#/config/gait");
  if (config.has("terrain")) {
    TerrainConfig t = parse_terrain(config.at("terrain").raw(), dir + "/summary.json#/config/terrain");
    in.terrain = std::make_shared<const Terrain>(std::move(t.terrain));
  }
  if (config.has("start")) in.robot.model = with_stance(in.robot.model, start_stance(config.at("start"), in.robot.model));
  in.feet_W = in.robot.model.initial_feet_B(in.motion.crab_angle);
  const std::string events_path = dir + "/events.jsonl";
  int count = 0;
  bool found = false;
  std::string found_where;
  PerLeg<Vec2> feet = in.feet_W;
  bool done = false;  // every line is still read, so that a malformed one is reported
  double last_event_t = 0.0;
  bool ended = false;  // the last event is the run's end
  std::string last_where;
  for_each_event(read_input_file(events_path), events_path, [&](const RunEvent& e, const std::string& where) {
    ended = std::holds_alternative<EndEvent>(e);
    last_where = where;
    const double t = event_time(e);
    last_event_t = std::max(last_event_t, t);
    if (done) return true;
    if (const auto* touchdown = std::get_if<TouchdownEvent>(&e)) {
      feet[touchdown->leg] = touchdown->at_W;
    } else if (const auto* d = std::get_if<DecisionEvent>(&e)) {
      ++count;
      if ((decision && count == *decision) || (time && t <= *time + kEventTimeSlack)) {
        in.t = t;
        in.lt = d->decision->lt;
        in.feet_W = feet;
        found = true;
        found_where = where;
        done = decision.has_value();
      }
      done = done || (time && t > *time + kEventTimeSlack);
    }
    return true;
  });
  if (!ended)
    throw ConfigError(last_where.empty() ? events_path : last_where, "",
                      "the run's last event is not its end (success or failure): a truncated or edited file?");
  if (!found)
    throw UsageError(dir + "/events.jsonl has no " +
                     (decision ? "decision number " + std::to_string(*decision) + " (it has " + std::to_string(count) + ")"
                               : "decision at or before t = " + f3(*time) + " s"));
  const auto profile = make_motion(in.motion, in.robot.model.com_B);
  const Pose2 pose = profile->body_pose(profile->path_length(in.t));
  for (LegId l : kAllLegs)
    if (!in.robot.model.leg(l).area.contains_B(pose.to_body(in.feet_W[l])))
      throw ConfigError(found_where, "", "the feet rebuilt from the run put " + std::string(leg_name(l)) +
                                             " outside its reachable area at this decision (an edited run folder?)");
  in.source = "from " + dir + (decision ? ", decision " + std::to_string(*decision) : ", t <= " + f3(*time) + " s");
  if (time) {
    const double end = cfg.has("end_time") ? cfg.number_in("end_time", 0.0, limits::kMaxDuration) : last_event_t;
    in.time_request = ExplainTimeRequest{*time, end};
    if (in.time_request->past_end()) in.source += " (past the run's end)";
  }
  return in;
}

}  // namespace crawlsim
