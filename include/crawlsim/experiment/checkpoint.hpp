// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "crawlsim/experiment/run_record.hpp"

namespace crawlsim {

/// @brief What read_checkpoint() found besides the records it returns.
struct CheckpointScan {
  int bad_lines = 0;   ///< complete lines (ending in a newline) that are not finished runs of the sweep
  bool torn_last = false;  ///< the file ends in a line without its newline that is not a run: what SIGKILL leaves
};

/// Reads the valid records of a checkpoint that belong to the sweep with this fingerprint (a
/// torn or foreign line, or one of another sweep, is skipped). With `scan`, counts the skipped
/// lines: every bad complete line, and apart from them a torn last line (no newline at its end).
std::vector<RunRecord> read_checkpoint(const std::string& path, const std::string& fingerprint, CheckpointScan* scan = nullptr);

/// Appends one line to the open checkpoint `fd` in writes that SIGINT/SIGTERM do not interrupt,
/// so a stopped worker never leaves half a line.
void append_checkpoint_line(int fd, const std::string& line);

}  // namespace crawlsim
