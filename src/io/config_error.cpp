// SPDX-License-Identifier: MIT
#include "crawlsim/io/config_error.hpp"

namespace crawlsim {

namespace {
std::string compose(const std::string& file, const std::string& pointer, const std::string& problem) {
  return file + ": " + (pointer.empty() ? std::string("(document)") : pointer) + ": " + problem;
}
}  // namespace

ConfigError::ConfigError(std::string file, std::string pointer, std::string problem)
    : std::runtime_error(compose(file, pointer, problem)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      problem_(std::move(problem)) {}

}  // namespace crawlsim
