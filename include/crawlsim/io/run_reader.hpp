// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief A run's records read back: timeline.csv and events.jsonl parsed by the io layer's
/// readers (CsvTable, JSON Lines) and handed, cell by cell and field by field, to the readers
/// of their records (sim/timeline_record.hpp, sim/run_events.hpp) through checked views.

#include <functional>
#include <string>

#include "crawlsim/sim/run_events.hpp"
#include "crawlsim/sim/timeline_record.hpp"

namespace crawlsim {

/// timeline.csv's text (`file` names it in messages): its samples (read_timeline of
/// sim/timeline_record.hpp). ConfigError naming `file:line` and the column for a malformed
/// cell, and for an empty file or one with no samples.
RunTimeline read_timeline(const std::string& text, const std::string& file);

/// events.jsonl's text, one typed event at a time (read_event of sim/run_events.hpp; blank
/// lines skipped): `visit` gets each event and its `file:line` until it returns false, so that
/// only one parsed line is held at a time. ConfigError naming `file:line` and the field's JSON
/// pointer for a malformed line.
void for_each_event(const std::string& text, const std::string& file,
                    const std::function<bool(const RunEvent& event, const std::string& where)>& visit);

}  // namespace crawlsim
