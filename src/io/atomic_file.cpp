// SPDX-License-Identifier: MIT
#include "crawlsim/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "crawlsim/io/config_error.hpp"

namespace crawlsim {

namespace {
std::string reason() { return std::strerror(errno); }

std::string temp_of(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

/// Writes `contents` to `path`'s temporary file; IoError naming `path` on failure.
void write_temp(const std::string& path, const std::string& contents) {
  const std::string tmp = temp_of(path);
  check_writable(path);
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("cannot write " + path + ": " + reason());
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.flush();
  if (!out) {
    const std::string why = reason();
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + why);
  }
}
}  // namespace

void check_writable(const std::string& path) {
  if (path.empty()) throw IoError("cannot write a file with an empty name");
  if (std::filesystem::is_directory(path)) throw IoError("cannot write " + path + ": it is a directory");
}

void write_file_atomic(const std::string& path, const std::string& contents) { write_files_atomic({{path, contents}}); }

void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files) {
  std::size_t written = 0;
  try {
    for (; written < files.size(); ++written) write_temp(files[written].first, files[written].second);
  } catch (...) {
    for (std::size_t k = 0; k < written; ++k) std::remove(temp_of(files[k].first).c_str());
    throw;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& path = files[k].first;
    if (std::rename(temp_of(path).c_str(), path.c_str()) != 0) {
      const std::string why = reason();
      for (std::size_t m = k; m < files.size(); ++m) std::remove(temp_of(files[m].first).c_str());
      throw IoError("cannot write " + path + ": " + why);
    }
  }
}

void ensure_directory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (path.empty()) throw IoError("cannot create a directory with an empty name");
  if (ec || !std::filesystem::is_directory(path))
    throw IoError("cannot create directory " + path + ": " + (ec ? ec.message() : std::string("a file of that name exists")));
}

}  // namespace crawlsim
