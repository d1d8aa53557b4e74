// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Markdown for the report: cmark-gfm rendering and escaping of texts from files.

#include <string>

namespace crawlsim {

/// GitHub-flavoured Markdown (with tables) to an HTML fragment, rendered by cmark-gfm.
/// Raw HTML in the input is dropped (cmark's safe mode): a report's text comes from files.
std::string markdown_to_html(const std::string& markdown);

/// `raw` as one Markdown code span that no backtick, line break or (with `in_table`, in a table
/// cell) pipe inside it can end early; texts longer than 4096 bytes are cut (at a UTF-8 boundary).
std::string md_code(const std::string& raw, bool in_table = false);
/// `raw` as plain Markdown text on one line: punctuation that would start markup is escaped.
std::string md_text(const std::string& raw);

}  // namespace crawlsim
