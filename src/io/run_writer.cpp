// SPDX-License-Identifier: MIT
#include "crawlsim/io/run_writer.hpp"

#include <cmath>

#include "crawlsim/io/atomic_file.hpp"

namespace crawlsim {

nlohmann::json run_summary(const RunResult& r, const nlohmann::json& config) {
  nlohmann::json j;
  j["success"] = r.success;
  if (r.success) {
    j["failure"] = nullptr;
  } else {
    j["failure"] = {{"time", r.end_time}, {"reason", r.failure_reason},
                    {"leg", r.failure_leg ? nlohmann::json(std::string(leg_name(*r.failure_leg))) : nlohmann::json(nullptr)}};
  }
  j["end_time"] = r.end_time;
  j["distance"] = r.distance;
  j["mean_speed"] = r.mean_speed;
  j["transfers"] = r.transfers;
  j["decisions"] = r.decisions;
  std::string seq;
  for (LegId leg : r.sequence) seq += (seq.empty() ? "" : " ") + std::string(leg_name(leg));
  j["leg_sequence"] = seq;
  j["min_stability_margin"] = r.min_margin;
  j["min_longitudinal_margin"] = std::isfinite(r.min_longitudinal_margin) ? r.min_longitudinal_margin : 0.0;
  if (!r.periodic.is_null()) j["periodic"] = r.periodic;
  if (!r.command.is_null()) j["command"] = r.command;
  if (r.actuators) j["actuators"] = r.actuators->to_json();
  j["config"] = config;
  return j;
}

namespace {

std::string events_text(const RunResult& r) {
  std::string events;
  events.reserve(r.event_bytes);
  for (const std::string& line : r.event_lines) events.append(line).push_back('\n');
  return events;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> run_files(const std::string& dir, const RunResult& r,
                                                           const nlohmann::json& config) {
  RunResult copy = r;
  return take_run_files(dir, copy, config);
}

std::vector<std::pair<std::string, std::string>> take_run_files(const std::string& dir, RunResult& r,
                                                                const nlohmann::json& config) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(dir + "/timeline.csv", std::move(r.timeline_csv));
  files.emplace_back(dir + "/events.jsonl", events_text(r));
  files.emplace_back(dir + "/summary.json", run_summary(r, config).dump(2) + "\n");
  r.timeline_csv.clear();
  r.event_lines.clear();
  r.event_bytes = 0;
  return files;
}

void write_run(const std::string& dir, const RunResult& r, const nlohmann::json& config) {
  ensure_directory(dir);
  write_files_atomic(run_files(dir, r, config));
}

}  // namespace crawlsim
