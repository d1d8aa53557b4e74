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
/// As run_files(), moving the timeline and events texts out of `r` instead of copying them
/// (a 25-s run's timeline is a megabyte); the rest of `r` stays as it was.
std::vector<std::pair<std::string, std::string>> take_run_files(const std::string& dir, RunResult& r,
                                                                const nlohmann::json& config);

}  // namespace crawlsim
