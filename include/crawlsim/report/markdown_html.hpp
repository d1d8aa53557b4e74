// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace crawlsim {

/// @brief GitHub-flavoured Markdown (with tables) to an HTML fragment, rendered by cmark-gfm.
/// Raw HTML in the input is dropped (cmark's safe mode): a report's text comes from files.
std::string markdown_to_html(const std::string& markdown);

}  // namespace crawlsim
