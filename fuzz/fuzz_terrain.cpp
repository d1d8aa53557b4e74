// SPDX-License-Identifier: MIT
// terrain.json through its reader, then the robot check, point tests and the S1 cut of one piece.
#include "crawlsim/geometry/exact.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/terrain/forbidden_cut.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    using namespace crawlsim;
    const TerrainConfig t = parse_terrain(parse_json_text(text, "terrain.json"), "terrain.json");
    const RobotConfig robot = default_robot();
    check_terrain_for_robot(t.terrain, robot.model, "terrain.json");
    for (double x : {-1.0, 0.0, 0.55, 2.0})
      for (double y : {-0.6, 0.0, 0.55}) t.terrain.forbidden(Vec2(x, y));
    using Region = BasicConvexRegion<filtered::FT>;
    const Region piece = Region::from_ccw_points({point_of<filtered::FT>(Vec2(0.3, 0.4)), point_of<filtered::FT>(Vec2(0.8, 0.4)),
                                                  point_of<filtered::FT>(Vec2(0.8, 0.7)), point_of<filtered::FT>(Vec2(0.3, 0.7))});
    try {
      cut_forbidden(std::vector<Region>{piece}, t.terrain, 1e-6);
    } catch (const UncertainDecision&) {
    }
  });
}
