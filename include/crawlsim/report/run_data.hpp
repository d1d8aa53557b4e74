// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

class Terrain;

/// @brief One row of a run's timeline.csv.
struct TimelineSample {
  double t, com_x, com_y, margin;
  std::array<double, kLegCount> km;
  std::array<Vec2, kLegCount> feet;
  std::array<double, kLegCount> fz;                  ///< NaN when the run has no forces
  std::array<std::vector<double>, kLegCount> tau;    ///< per joint; NaN when absent
};

/// @brief A run's timeline.csv: its samples and which optional columns it has.
struct RunTimeline {
  std::vector<TimelineSample> samples;
  bool forces = false, torques = false;
  std::size_t joints = 0;  ///< the most <leg>_tau<k> columns of a leg
};

/// @brief One line of a run's events.jsonl as the drawings read it (touchdown, lift or another kind).
struct EventRow {
  std::string kind;
  LegId leg = LegId::LF;
  Vec2 at{0.0, 0.0};
  double t = 0.0, touchdown_t = 0.0;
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
};
/// timeline.csv's text (`path` names it in messages); ConfigError when malformed or empty.
RunTimeline read_timeline(const std::string& text, const std::string& path);
/// events.jsonl's text; ConfigError naming path:line for a malformed line.
std::vector<EventRow> read_events(const std::string& text, const std::string& path);
/// summary.json's text; `last_sample_t` is the end time when the summary gives none.
RunSummary read_summary(const std::string& text, const std::string& path, double last_sample_t);
/// ConfigError unless the three files are one whole run: events.jsonl ends with the run's end
/// (a `success` or `failure` event at summary.json's end_time) and timeline.csv reaches it
/// (its last sample within one sample period of end_time). `dir` names the folder.
void check_run_complete(const RunTimeline& timeline, const std::vector<EventRow>& events, const RunSummary& summary,
                        const std::string& dir);
/// The joint names of the robot a summary records (`path` names summary.json), or none when
/// it records none or one crawlsim cannot read.
std::vector<std::string> robot_joint_names(const nlohmann::json& robot, const std::string& path);

}  // namespace crawlsim
