// SPDX-License-Identifier: MIT
#include "crawlsim/core/errors.hpp"

#include <filesystem>

namespace crawlsim {

namespace {
std::string compose(const std::string& file, const std::string& pointer, const std::string& problem) {
  return file + ": " + (pointer.empty() ? std::string() : pointer + ": ") + problem;
}
}  // namespace

ConfigError::ConfigError(std::string file, std::string pointer, std::string problem)
    : std::runtime_error(compose(file, pointer, problem)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      problem_(std::move(problem)) {}

ErrorKind classify(const std::exception& e) {
  if (dynamic_cast<const ConfigError*>(&e)) return ErrorKind::Config;
  if (dynamic_cast<const IoError*>(&e)) return ErrorKind::Io;
  if (dynamic_cast<const std::filesystem::filesystem_error*>(&e)) return ErrorKind::Io;
  if (dynamic_cast<const UsageError*>(&e)) return ErrorKind::Usage;
  return ErrorKind::Internal;
}

int exit_code_of(ErrorKind kind) { return kind == ErrorKind::Internal ? exit_code::kInternal : exit_code::kBadInput; }

const char* error_label(ErrorKind kind) { return kind == ErrorKind::Internal ? "internal error" : "error"; }

}  // namespace crawlsim
