// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace crawlsim {

/// printf-style formatting of one double, e.g. format_double(v, "%.17g") (round-trip exact) or
/// "%.2f" for figures. Deterministic: the C locale's decimal point.
std::string format_double(double v, const char* printf_format);
/// The shortest "%.Ng" (N = 1…17) that reads back as exactly v: 0.3 prints as 0.3, π as
/// 3.141592653589793 (a value copied from a CSV into a command line is the same double).
std::string format_shortest(double v);
/// Appends v as "%.17g" prints it (the same bytes), with std::to_chars: no locale, no
/// allocation beyond the string's growth (timeline.csv's cells).
void append_g17(std::string& out, double v);

}  // namespace crawlsim
