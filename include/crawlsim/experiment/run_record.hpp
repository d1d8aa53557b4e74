// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/statics/actuator_peaks.hpp"

namespace crawlsim {

/// @brief The outcome of one run, as stored in the checkpoint and runs.csv.
struct RunRecord {
  long id = 0;
  bool success = false;
  double end_time = 0.0;
  std::string reason;
  std::string leg;
  int transfers = 0;
  double distance = 0.0;
  double min_margin = 0.0;
  std::optional<ActuatorEnvelope> actuators;  ///< when the robot has a body mass
  std::string kernel;         ///< the number kernel that computed it ("" in old checkpoints)
  long kernel_decisions = 0;  ///< its decisions and exact fallbacks (checkpoint only, not results)
  long kernel_fallbacks = 0;
  std::string spec;  ///< spec_fingerprint() of the sweep that ran it (checkpoint only)

  nlohmann::json to_json() const;
  static std::optional<RunRecord> from_line(const std::string& line);
};

/// Per kernel over the records: {"filtered": {"runs", "decisions", "fallbacks"}, ...} (provenance).
nlohmann::json kernel_summary(const std::vector<RunRecord>& records);

}  // namespace crawlsim
