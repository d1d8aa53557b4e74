// SPDX-License-Identifier: MIT
#include "crawlsim/report/run_data.hpp"

#include "crawlsim/core/format.hpp"

#include <variant>

#include <nlohmann/json.hpp>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

RunEvents read_events(const std::string& text, const std::string& path) {
  RunEvents out;
  for_each_event(text, path, [&](const RunEvent& e, const std::string&) {
    ++out.count;
    out.end.reset();
    if (const auto* end = std::get_if<EndEvent>(&e)) out.end = *end;
    else if (std::holds_alternative<LiftEvent>(e) || std::holds_alternative<TouchdownEvent>(e)) out.steps.push_back(e);
    return true;
  });
  return out;
}

RunSummary read_summary(const std::string& text, const std::string& path, double last_sample_t) {
  const nlohmann::json doc = parse_json_text(text, path);
  const JsonNode root(doc, path, "");
  RunSummary s;
  s.success = root.boolean_or("success", false);
  s.end_time = root.has("end_time") ? root.number_in("end_time", 0.0, limits::kMaxDuration) : last_sample_t;
  if (root.has("failure") && root.at("failure").raw().is_object()) {
    const JsonNode f = root.at("failure");
    s.failure_time = f.has("time") ? f.number_in("time", 0.0, limits::kMaxDuration) : 0.0;
    s.failure_reason = f.string_or("reason", "");
    if (f.has("leg") && !f.at("leg").raw().is_null()) s.failure_leg = f.string("leg");
  }
  if (root.has("command") && root.at("command").raw().is_object()) {
    const JsonNode c = root.at("command");
    s.command = CommandOutcome{c.boolean_or("reached_end", false),
                               c.has("reference_clock_s") ? c.number_in("reference_clock_s", 0.0, limits::kMaxDuration) : 0.0};
  }
  const JsonNode config = root.at("config");
  if (config.has("sample_period")) s.sample_period = config.number_in("sample_period", limits::kMinPeriod, limits::kMaxSamplePeriod);
  s.motion_type = config.at("motion").string_or("type", "");
  s.speed = config.at("motion").number_or("speed", 0.0);
  s.gait_mode = config.at("gait").string_or("mode", "");
  if (config.has("terrain"))
    s.terrain = std::make_shared<const Terrain>(parse_terrain(config.at("terrain").raw(), path + "#/config/terrain").terrain);
  if (config.has("robot")) s.robot = config.at("robot").raw();
  return s;
}

void check_run_complete(const RunTimeline& timeline, const RunEvents& events, const RunSummary& summary,
                        const std::string& dir) {
  const std::string events_path = dir + "/events.jsonl";
  if (!events.end)
    throw ConfigError(events_path, events.count == 0 ? "" : "line " + std::to_string(events.count),
                      "the run's last event is not its end (success or failure): a truncated or edited file?");
  if (events.end->t != summary.end_time)
    throw ConfigError(events_path, "line " + std::to_string(events.count),
                      "the run ends at t = " + format_shortest(events.end->t) + " s, but summary.json's end_time is " +
                          format_shortest(summary.end_time) + " s: files of different runs?");
  const double last = timeline.samples.back().row.t;
  const double period = summary.sample_period.value_or(last > 0.0 ? last : 0.0);
  if (summary.end_time - last > period * (1.0 + kSamplePeriodSlack) || last > summary.end_time + period * kSamplePeriodSlack)
    throw ConfigError(dir + "/timeline.csv", "line " + std::to_string(timeline.samples.size() + 1),
                      "the last sample is at t = " + format_shortest(last) + " s, but the run ends at " +
                          format_shortest(summary.end_time) + " s (samples every " + format_shortest(period) +
                          " s): a truncated file?");
}

std::vector<std::string> robot_joint_names(const nlohmann::json& robot, const std::string& path) {
  if (robot.is_null()) return {};
  try {
    return parse_robot(robot, path + "#/config/robot").model.joint_names();
  } catch (const ConfigError&) {
    return {};
  }
}

}  // namespace crawlsim
