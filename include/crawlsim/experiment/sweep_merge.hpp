// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Joining the shard folders of one sweep into the files of an unsharded sweep.

#include <string>
#include <vector>

namespace crawlsim {

/// Joins shard folders into `out_dir` with the files an unsharded sweep writes. UsageError when a
/// folder holds a shard of another sweep (naming the sweep-spec.json members that differ), a
/// shard is missing or given twice, or a run is missing.
void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir, const std::string& command_line);

}  // namespace crawlsim
