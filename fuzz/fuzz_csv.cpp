// SPDX-License-Identifier: MIT
// max_velocity.csv and success_rate.csv through the report's readers, timeline.csv through its
// record's reader, and any CSV through the generic table. What a record reads it writes so
// that it reads back the same (max_velocity.csv's "%.10g" may round two rows into one: refused).
#include <cstdlib>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/experiment/max_velocity_record.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/report/report.hpp"
#include "fuzz_common.hpp"

namespace {

std::string timeline_text(const crawlsim::RunTimeline& timeline) {
  std::string out = crawlsim::timeline_header() + "\n";
  for (const crawlsim::TimelineSample& s : timeline.samples) {
    crawlsim::append_timeline_row(out, s.row);
    out += '\n';
  }
  return out;
}

void timeline_round_trip(const std::string& text) {
  const std::string once = timeline_text(crawlsim::read_timeline(text, "timeline.csv"));
  std::string twice;
  try {
    twice = timeline_text(crawlsim::read_timeline(once, "timeline.csv"));
  } catch (const crawlsim::ConfigError&) {
    std::abort();  // the rows written are read back, every double exact
  }
  if (twice != once) std::abort();
}

void max_velocity_round_trip(const std::string& text) {
  const std::string once = crawlsim::max_velocity_text(crawlsim::parse_max_velocity(text, "max_velocity.csv"));
  crawlsim::MaxVelocityTable back;
  try {
    back = crawlsim::parse_max_velocity(once, "max_velocity.csv");
  } catch (const crawlsim::ConfigError&) {
    return;
  }
  if (crawlsim::max_velocity_text(back) != once) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    const crawlsim::CsvTable t = crawlsim::CsvTable::parse(text, "table.csv");
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.has_column("t")) t.number_or_empty(r, t.column("t"));
    try {
      timeline_round_trip(text);
    } catch (const crawlsim::ConfigError&) {
    }
    try {
      max_velocity_round_trip(text);
    } catch (const crawlsim::ConfigError&) {
    }
    const std::string path = crawlsim::fuzz::scratch_file("max_velocity.csv", text);
    try {
      crawlsim::read_max_velocity(path);
    } catch (const crawlsim::ConfigError&) {
    }
    crawlsim::read_success_rate(path);
  });
}
