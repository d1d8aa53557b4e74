// SPDX-License-Identifier: MIT
#include "crawlsim/core/format.hpp"

#include <cstdio>
#include <cstdlib>

namespace crawlsim {

std::string format_double(double v, const char* printf_format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

std::string format_shortest(double v) {
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace crawlsim
