// SPDX-License-Identifier: MIT
#include "crawlsim/core/format.hpp"

#include <cstdio>

namespace crawlsim {

std::string format_double(double v, const char* printf_format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

}  // namespace crawlsim
