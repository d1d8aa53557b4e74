// SPDX-License-Identifier: MIT
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    crawlsim::parse_robot(crawlsim::parse_json_text(text, "robot.json"), "robot.json");
  });
}
