// SPDX-License-Identifier: MIT
#include "crawlsim/report/run_data.hpp"

#include "crawlsim/core/format.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

namespace {

LegId event_leg(const JsonNode& e) {
  const JsonNode n = e.at("leg");
  const auto leg = parse_leg(n.as_string());
  if (!leg) n.fail("unknown leg name (expected LF, RF, RR or LR)");
  return *leg;
}

}  // namespace

RunTimeline read_timeline(const std::string& text, const std::string& path) {
  const CsvTable csv = CsvTable::parse(text, path);
  const std::size_t c_t = csv.column("t"), c_x = csv.column("com_x"), c_y = csv.column("com_y"),
                    c_margin = csv.column("stability_margin");
  const auto optional_column = [&](const std::string& name) -> std::optional<std::size_t> {
    if (!csv.has_column(name)) return std::nullopt;
    return csv.column(name);
  };
  std::array<std::size_t, kLegCount> c_fx{}, c_fy{}, c_km{};
  std::array<std::optional<std::size_t>, kLegCount> c_fz;
  std::array<std::vector<std::size_t>, kLegCount> c_tau;
  RunTimeline out;
  for (LegId l : kAllLegs) {
    const std::string n(leg_name(l));
    const auto k = static_cast<std::size_t>(index(l));
    c_fx[k] = csv.column(n + "_x");
    c_fy[k] = csv.column(n + "_y");
    c_km[k] = csv.column("KM_" + n);
    c_fz[k] = optional_column(n + "_fz");
    out.forces = out.forces || c_fz[k].has_value();
    while (const auto c = optional_column(n + "_tau" + std::to_string(c_tau[k].size() + 1))) c_tau[k].push_back(*c);
    out.joints = std::max(out.joints, c_tau[k].size());
  }
  out.torques = out.joints > 0;
  const double w = limits::kMaxWorldCoordinate, big = 1e12;
  const auto value = [&](std::size_t r, std::optional<std::size_t> c, double bound, const char* unit) {
    return c ? csv.number_in_or_empty(r, *c, -bound, bound, unit).value_or(std::nan("")) : std::nan("");
  };
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    TimelineSample s{csv.number_in(r, c_t, 0.0, limits::kMaxDuration, "s"), csv.number_in(r, c_x, -w, w, "m"), csv.number_in(r, c_y, -w, w, "m"),
             value(r, c_margin, w, "m"), {}, {}, {}, {}};
    for (std::size_t k = 0; k < kLegCount; ++k) {
      s.feet[k] = Vec2(csv.number_in(r, c_fx[k], -w, w, "m"), csv.number_in(r, c_fy[k], -w, w, "m"));
      s.km[k] = value(r, c_km[k], w, "m");
      s.fz[k] = value(r, c_fz[k], big, "N");
      s.tau[k].assign(out.joints, std::nan(""));
      for (std::size_t j = 0; j < c_tau[k].size(); ++j) s.tau[k][j] = value(r, c_tau[k][j], big, "N m");
    }
    if (!out.samples.empty() && s.t < out.samples.back().t)
      csv.fail(r, c_t, "times must not decrease (the row before has " + csv.text(r - 1, c_t) + ")");
    out.samples.push_back(s);
  }
  if (out.samples.empty()) throw ConfigError(path, "", "no samples (only a header)");
  return out;
}


std::vector<EventRow> read_events(const std::string& text, const std::string& path) {
  std::vector<EventRow> out;
  for_each_jsonl(text, path, [&](const JsonLine& l) {
    const JsonNode e(l.value, l.where(path), "");
    EventRow ev;
    ev.kind = e.string("event");
    ev.t = e.number_in("t", 0.0, limits::kMaxDuration);
    if (ev.kind == "touchdown") {
      ev.leg = event_leg(e);
      ev.at = limits::world_point(e.at("at"));
    } else if (ev.kind == "lift") {
      ev.leg = event_leg(e);
      ev.touchdown_t = e.number_in("touchdown_t", 0.0, limits::kMaxDuration);
    }
    out.push_back(ev);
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

void check_run_complete(const RunTimeline& timeline, const std::vector<EventRow>& events, const RunSummary& summary,
                        const std::string& dir) {
  const std::string events_path = dir + "/events.jsonl";
  if (events.empty() || (events.back().kind != "success" && events.back().kind != "failure"))
    throw ConfigError(events_path, events.empty() ? "" : "line " + std::to_string(events.size()),
                      "the run's last event is not its end (success or failure): a truncated or edited file?");
  if (events.back().t != summary.end_time)
    throw ConfigError(events_path, "line " + std::to_string(events.size()),
                      "the run ends at t = " + format_shortest(events.back().t) + " s, but summary.json's end_time is " +
                          format_shortest(summary.end_time) + " s: files of different runs?");
  const double last = timeline.samples.back().t;
  const double period = summary.sample_period.value_or(last > 0.0 ? last : 0.0);
  if (summary.end_time - last > period * (1.0 + 1e-9) || last > summary.end_time + period * 1e-9)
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
