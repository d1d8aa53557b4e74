// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>

#include "crawlsim/core/errors.hpp"

namespace crawlsim::fuzz {

/// @brief Runs one fuzz input through `read`: a ConfigError, IoError or UsageError is the
/// expected refusal of bad input (exit 2); any other exception is an internal error (exit 3)
/// and aborts, so libFuzzer records the input as a crash.
template <typename Read>
int run_one(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const std::exception& e) {
    if (classify(e) == ErrorKind::Internal) std::abort();
  }
  return 0;
}

/// Writes `text` to a per-process scratch file under $TMPDIR and returns its path.
std::string scratch_file(const std::string& name, const std::string& text);

}  // namespace crawlsim::fuzz
