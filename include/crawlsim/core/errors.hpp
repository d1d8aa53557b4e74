// SPDX-License-Identifier: MIT
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace crawlsim {

/// @brief Bad input: names the file, where inside it (a JSON pointer such as `/legs/0/pivot`, or
/// `line 3` / `line 3, column speed_mps` for line-based files) and what is wrong. Exit code 2.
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

/// @brief Bad command-line usage (unknown option, bad value, conflicting flags); exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief A file or folder that cannot be created or written (permissions, disk full); exit code 2.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Process exit codes (docs/outputs.md), the one place they are defined.
namespace exit_code {
inline constexpr int kOk = 0;        ///< done
inline constexpr int kFailed = 1;    ///< the simulation failed / no foothold found
inline constexpr int kBadInput = 2;  ///< config, I/O or usage error: the user can fix it
inline constexpr int kInternal = 3;  ///< a bug in crawlsim
}  // namespace exit_code

/// @brief The error taxonomy: every exception crawlsim can raise falls into one of these.
enum class ErrorKind { Config, Io, Usage, Internal };

/// Classifies an exception (a std::filesystem error is I/O; anything not a ConfigError, IoError,
/// UsageError or filesystem error is internal).
ErrorKind classify(const std::exception& e);
/// The exit code of an error kind: Config, Io and Usage give 2, Internal gives 3.
int exit_code_of(ErrorKind kind);
/// The one-line label printed before the message ("error" or "internal error").
const char* error_label(ErrorKind kind);

}  // namespace crawlsim
