// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

/// @brief The summary of a run as written to summary.json (docs/outputs.md); `config` is
/// echoed verbatim.
nlohmann::json run_summary(const RunResult& r, const nlohmann::json& config);

/// @brief Writes DIR/timeline.csv, DIR/events.jsonl and DIR/summary.json, each atomically
/// (temporary file + rename), so an interrupted write leaves no partial file.
void write_run(const std::string& dir, const RunResult& r, const nlohmann::json& config);
/// The three files write_run() writes, as (path, contents) in that order, for a caller that
/// writes them in one set with others (simulate --svg: the run and its drawings, all or none).
std::vector<std::pair<std::string, std::string>> run_files(const std::string& dir, const RunResult& r,
                                                           const nlohmann::json& config);

}  // namespace crawlsim
