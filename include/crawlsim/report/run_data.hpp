// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/io/run_reader.hpp"

namespace crawlsim {

class Terrain;

/// @brief What the drawings need of a run's events.jsonl (every line is read and checked): its
/// lifts and touchdowns in order, its end when that is its last event, and how many it holds.
struct RunEvents {
  std::vector<RunEvent> steps;  ///< LiftEvent and TouchdownEvent
  std::optional<EndEvent> end;  ///< the last event, when it is the run's success or failure
  std::size_t count = 0;        ///< events in the file
};

/// @brief What the drawings need of a commanded run's summary.json#/command.
struct CommandOutcome {
  bool reached_end = false;      ///< reached_end: the reference clock reached the command's end
  double reference_clock = 0.0;  ///< reference_clock_s [s]: less than the run's time when the planner held it
};

/// @brief What the drawings need of a run's summary.json.
struct RunSummary {
  bool success = false;
  double end_time = 0.0;
  std::optional<double> sample_period;  ///< config.sample_period [s], when recorded
  std::optional<double> failure_time;
  std::string failure_reason, failure_leg, motion_type, gait_mode;
  double speed = 0.0;
  std::shared_ptr<const Terrain> terrain;  ///< config.terrain, when the run had one
  nlohmann::json robot;                    ///< config.robot, when present
  std::optional<CommandOutcome> command;   ///< command, for a commanded run
};
// timeline.csv's text is read by read_timeline(text, path) of io/run_reader.hpp.
/// events.jsonl's text (for_each_event of io/run_reader.hpp); ConfigError naming path:line
/// and the field for a malformed line.
RunEvents read_events(const std::string& text, const std::string& path);
/// summary.json's text; `last_sample_t` is the end time when the summary gives none.
RunSummary read_summary(const std::string& text, const std::string& path, double last_sample_t);
/// ConfigError unless the three files are one whole run: events.jsonl ends with the run's end
/// (a `success` or `failure` event at summary.json's end_time) and timeline.csv reaches it
/// (its last sample within one sample period of end_time). `dir` names the folder.
void check_run_complete(const RunTimeline& timeline, const RunEvents& events, const RunSummary& summary,
                        const std::string& dir);
/// The joint names of the robot a summary records (`path` names summary.json), or none when
/// it records none or one crawlsim cannot read.
std::vector<std::string> robot_joint_names(const nlohmann::json& robot, const std::string& path);

}  // namespace crawlsim
