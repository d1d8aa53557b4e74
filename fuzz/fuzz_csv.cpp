// SPDX-License-Identifier: MIT
// max_velocity.csv and success_rate.csv through the report's readers, and any CSV through the generic table.
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/report/report.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    const crawlsim::CsvTable t = crawlsim::CsvTable::parse(text, "table.csv");
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.has_column("t")) t.number_or_empty(r, t.column("t"));
    const std::string path = crawlsim::fuzz::scratch_file("max_velocity.csv", text);
    try {
      crawlsim::read_max_velocity(path);
    } catch (const crawlsim::ConfigError&) {
    }
    crawlsim::read_success_rate(path);
  });
}
