// SPDX-License-Identifier: MIT
#include <cmath>

#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/motion/motion_reference.hpp"
#include "fuzz_common.hpp"

namespace {

/// Samples the reference built from an accepted file: every sample must be finite.
void sample(const crawlsim::CommandSpec& spec) {
  const auto ref = crawlsim::make_reference(spec, crawlsim::Vec2(0.0, 0.0), 0.0);
  const double end = std::isfinite(ref->end_time()) ? ref->end_time() : 10.0;
  for (int k = 0; k <= 16; ++k) {
    const crawlsim::ReferenceSample s = ref->at(end * k / 16.0);
    if (!s.com_W.allFinite() || !s.v_W.allFinite() || !s.a_W.allFinite() || !std::isfinite(s.yaw)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') sample(crawlsim::parse_command(crawlsim::parse_json_text(text, "c.json"), "c.json"));
    else sample(crawlsim::parse_command_stream(text, "c.csv"));
  });
}
