// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace crawlsim {

/// The crawlsim version, from the CMake project version.
std::string_view version();

}  // namespace crawlsim
