// SPDX-License-Identifier: MIT
#include "crawlsim/report/markdown_html.hpp"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm-extension_api.h>
#include <cmark-gfm.h>

namespace crawlsim {

namespace {

constexpr std::size_t kMaxReportText = 4096;

std::string one_line(std::string text) {
  if (text.size() > kMaxReportText) {
    std::size_t cut = kMaxReportText;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "…";
  }
  for (char& ch : text)
    if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
  return text;
}

}  // namespace

std::string md_code(const std::string& raw, bool in_table) {
  std::string text = one_line(raw);
  std::size_t run = 0, longest = 0;
  for (char ch : text) longest = std::max(longest, run = ch == '`' ? run + 1 : 0);
  if (in_table) {
    std::string escaped;
    for (char ch : text) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
    text = escaped;
  }
  const std::string fence(longest + 1, '`');
  const bool pad = !text.empty() && (text.front() == '`' || text.back() == '`');
  return fence + (pad ? " " : "") + text + (pad ? " " : "") + fence;
}

std::string md_text(const std::string& raw) {
  std::string out;
  for (char ch : one_line(raw)) {
    if (std::string("\\`*_[]<>|#!").find(ch) != std::string::npos) out += '\\';
    out += ch;
  }
  return out;
}

std::string markdown_to_html(const std::string& markdown) {
  cmark_gfm_core_extensions_ensure_registered();
  std::unique_ptr<cmark_parser, decltype(&cmark_parser_free)> parser(cmark_parser_new(CMARK_OPT_DEFAULT), cmark_parser_free);
  cmark_syntax_extension* table = cmark_find_syntax_extension("table");
  if (!parser || !table || !cmark_parser_attach_syntax_extension(parser.get(), table))
    throw std::runtime_error("cmark-gfm: cannot set up the table extension");
  cmark_parser_feed(parser.get(), markdown.data(), markdown.size());
  std::unique_ptr<cmark_node, decltype(&cmark_node_free)> doc(cmark_parser_finish(parser.get()), cmark_node_free);
  if (!doc) throw std::runtime_error("cmark-gfm: cannot parse the report");
  char* html = cmark_render_html(doc.get(), CMARK_OPT_DEFAULT, cmark_parser_get_syntax_extensions(parser.get()));
  if (!html) throw std::runtime_error("cmark-gfm: cannot render the report");
  std::string out(html);
  cmark_get_default_mem_allocator()->free(html);
  return out;
}

}  // namespace crawlsim
