// SPDX-License-Identifier: MIT
// The URDF importer's contract (crawlsim robot --from-urdf FILE --height 0.4): any bytes either
// are refused with a ConfigError (or IoError, UsageError), or give a robot config that, written
// as text and read back, parse_robot accepts and whose areas' points are all reachable (the
// check of crawlsim robot --check). Anything else aborts, so libFuzzer records the input.
#include <cstdio>
#include <cstdlib>

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_import.hpp"
#include "crawlsim/robot/area_check.hpp"
#include "fuzz_common.hpp"

namespace {

constexpr double kGridStep = 0.02;  ///< [m]

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_urdf: the import broke its contract: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    crawlsim::UrdfImportOptions options;
    options.height_m = 0.4;
    // the derivation's own sampling coarser than the CLI's (a 0.5-s import takes a minute under
    // ASan): the same code paths, a fifth of the rays and ray steps, a dense check of 1/25 of
    // the leg's reach (2 cm on the mammal)
    options.area.ray_step = 1.0 / 50.0;
    options.area.rays = 36;
    options.area.check_step = 1.0 / 25.0;
    const crawlsim::UrdfImport imported = crawlsim::import_urdf_text(text, "fuzz.urdf", options);
    // Accepted: from here on every exception is a broken contract, not a refusal.
    try {
      const crawlsim::RobotConfig robot =
          crawlsim::parse_robot(crawlsim::parse_json_text(imported.robot.dump(2) + "\n", "robot.json"), "robot.json");
      // parse_robot has checked every vertex (read_kinematics); the grid inside, coarser than
      // robot --check's 4 mm so that an accepted input costs seconds, not minutes, under ASan.
      if (!crawlsim::check_robot_areas(robot.model, kGridStep).all_reachable) broken("a point of an area is out of its leg's reach");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_urdf: %s\n", e.what());
      broken("the written robot does not load");
    }
  });
}
