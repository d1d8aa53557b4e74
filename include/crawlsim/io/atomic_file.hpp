// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace crawlsim {

/// @brief Writes a whole file atomically: into `path.tmp.<pid>` beside it, then rename(2).
/// Readers never see a partial file; an interrupted write leaves the old file (or none).
void write_file_atomic(const std::string& path, const std::string& contents);

/// Creates a directory and its parents if missing (IoError when that is impossible).
void ensure_directory(const std::string& path);

}  // namespace crawlsim
