// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crawlsim {

/// @brief Writes a whole file atomically: into a hidden `.crawlsim-<pid>-<n>.tmp` beside it, then rename(2).
/// Readers never see a partial file; an interrupted write leaves the old file (or none).
void write_file_atomic(const std::string& path, const std::string& contents);

/// Writes several files so that a failure leaves none of them new: every file is first written
/// to its temporary beside it (all temporaries removed when one fails), then all are renamed.
/// IoError names the file and the operating system's reason.
void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files);

/// IoError unless `path` can be the name of a file to write: not empty, not a directory.
void check_writable(const std::string& path);

/// Creates a directory and its parents if missing (IoError when that is impossible); the
/// directories it creates are remembered for remove_new_empty_directories().
void ensure_directory(const std::string& path);

/// Removes the directories ensure_directory() created in this process that are still empty
/// (deepest first): a command that fails leaves no empty output folder behind.
void remove_new_empty_directories();

}  // namespace crawlsim
