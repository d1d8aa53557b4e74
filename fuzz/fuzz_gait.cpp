// SPDX-License-Identifier: MIT
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    crawlsim::gait_to_json(crawlsim::parse_gait(crawlsim::parse_json_text(text, "gait.json"), "gait.json")).dump();
  });
}
