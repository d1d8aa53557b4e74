// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    const crawlsim::SweepSpec spec =
        crawlsim::SweepSpec::from_json(crawlsim::parse_json_text(text, "sweep-spec.json"), "sweep-spec.json");
    crawlsim::enumerate_runs(spec);
    spec.to_json().dump();
  });
}
