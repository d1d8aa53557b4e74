// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Number formatting for outputs: printf-style, shortest round-trip, and "%.17g" by std::to_chars.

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
/// v with its rounding noise removed: the number of v's 12-significant-digit spelling when that
/// is within 4 ulps of v (0.29999999999999993 → 0.3, 0.13999999999999999 → 0.14), else v itself
/// (0.42426406871192834 = 0.3·√2 stays).
double tidy_decimal(double v);

}  // namespace crawlsim
