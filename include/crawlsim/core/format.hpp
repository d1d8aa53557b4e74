// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace crawlsim {

/// printf-style formatting of one double, e.g. format_double(v, "%.17g") (round-trip exact) or
/// "%.2f" for figures. Deterministic: the C locale's decimal point.
std::string format_double(double v, const char* printf_format);

}  // namespace crawlsim
