// SPDX-License-Identifier: MIT
#include "crawlsim/core/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace crawlsim {

namespace {
constexpr const char* kTidyFormat = "%.12g";
constexpr double kTidyUlps = 4.0;
}  // namespace

double tidy_decimal(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  const double t = std::strtod(format_double(v, kTidyFormat).c_str(), nullptr);
  const double ulp = std::nextafter(std::fabs(v), INFINITY) - std::fabs(v);
  return std::fabs(t - v) <= kTidyUlps * ulp ? t : v;
}

std::string format_double(double v, const char* printf_format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

std::string format_shortest(double v) {
  char buf[64];
  int digits = 1;
  for (; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  const double a = std::fabs(v);
  if (a >= 1.0 && a < 1e15) {  // whole-number digits in full: 10, not 1e+01
    const int whole = static_cast<int>(std::floor(std::log10(a))) + 1;
    if (whole > digits) std::snprintf(buf, sizeof buf, "%.*g", whole, v);
  }
  return buf;
}

void append_g17(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, static_cast<std::size_t>(res.ptr - buf));
}

}  // namespace crawlsim
