// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace crawlsim {

/// @brief Bad input: names the file, the JSON pointer inside it and what is wrong.
/// The CLI maps it to exit code 2 (docs/cli.md).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string pointer, std::string problem);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string pointer_;
  std::string problem_;
};

/// @brief Bad command-line usage (unknown option, bad value); exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace crawlsim
