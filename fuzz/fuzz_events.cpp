// SPDX-License-Identifier: MIT
// events.jsonl through its record's reader (every event it reads writes a line that reads back
// as the same line) and through explain's reader (decision by number and by time) in a run
// folder whose summary.json is valid.
#include <cstdlib>
#include <fstream>

#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/motion_config.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/report/explain.hpp"
#include "fuzz_common.hpp"

namespace {
std::string run_folder() {
  static const std::string dir = [] {
    const nlohmann::json summary{
        {"config",
         {{"robot", crawlsim::parse_json_text(crawlsim::embedded_default_robot_json(), "robot")},
          {"motion", crawlsim::motion_to_json(crawlsim::MotionSpec{})},
          {"gait", crawlsim::gait_to_json(crawlsim::GaitParams{})}}}};
    const std::string path = crawlsim::fuzz::scratch_file("summary.json", summary.dump());
    return path.substr(0, path.rfind('/'));
  }();
  return dir;
}

void round_trip(const std::string& text) {
  crawlsim::for_each_event(text, "events.jsonl", [](const crawlsim::RunEvent& e, const std::string&) {
    const std::string once = crawlsim::event_line(e);
    std::string twice;
    try {
      crawlsim::for_each_event(once, "events.jsonl", [&](const crawlsim::RunEvent& back, const std::string&) {
        twice = crawlsim::event_line(back);
        return true;
      });
    } catch (const crawlsim::ConfigError&) {
      std::abort();  // a line event_line wrote is read back
    }
    if (twice != once) std::abort();
    return true;
  });
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    try {
      round_trip(text);
    } catch (const crawlsim::ConfigError&) {
    }
    const std::string dir = run_folder();
    crawlsim::fuzz::scratch_file("events.jsonl", text);
    try {
      crawlsim::explain_input_from_run(dir, 2, std::nullopt);
    } catch (const crawlsim::ConfigError&) {
    } catch (const crawlsim::UsageError&) {
    }
    crawlsim::explain_input_from_run(dir, std::nullopt, 1.0);
  });
}
