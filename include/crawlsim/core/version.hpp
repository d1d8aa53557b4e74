// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The crawlsim version.

#include <string_view>

namespace crawlsim {

/// The crawlsim version, from the CMake project version.
std::string_view version();

}  // namespace crawlsim
