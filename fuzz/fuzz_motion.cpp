// SPDX-License-Identifier: MIT
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    crawlsim::motion_to_json(crawlsim::parse_motion(crawlsim::parse_json_text(text, "motion.json"), "motion.json")).dump();
  });
}
