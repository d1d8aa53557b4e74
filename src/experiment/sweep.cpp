// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep.hpp"

#include <optional>

#include <cmath>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/sim/simulator.hpp"

namespace crawlsim {

namespace {
/// The directions of motion [rad] the sweep's runs start in: its crab angles, or forward (turns).
std::vector<double> start_directions(const SweepSpec& spec) {
  return spec.motion == MotionType::Crab ? spec.params : std::vector<double>{0.0};
}
}  // namespace

std::vector<std::shared_ptr<const Terrain>> sweep_terrains(const SweepSpec& spec, const RobotModel& robot) {
  const TerrainSweep& ts = spec.terrain;
  if (!ts.any()) return {nullptr};
  std::vector<std::shared_ptr<const Terrain>> out;
  if (ts.generated())
    if (const std::string problem = cell_size_problem(robot, ts.cell); !problem.empty()) throw UsageError("terrain cells: " + problem);
  if (!ts.generated()) {
    auto cfg = parse_terrain(ts.file_source, ts.file);
    check_terrain_for_robot(cfg.terrain, robot, ts.file, start_directions(spec));
    out.push_back(std::make_shared<const Terrain>(std::move(cfg.terrain)));
    return out;
  }
  for (double density : ts.densities)
    for (int k = 0; k < ts.seeds; ++k) {
      Terrain t;
      t.clearance = ts.clearance;
      t.cells = CellField{ts.cell, density, ts.seed + static_cast<std::uint64_t>(k), start_clear_box(robot, ts.cell)};
      out.push_back(std::make_shared<const Terrain>(std::move(t)));
    }
  return out;
}

std::vector<StartStance> sweep_stances(const SweepSpec& spec, const RobotModel& robot,
                                       const std::vector<std::shared_ptr<const Terrain>>& terrains,
                                       const StanceProgress& progress) {
  const Terrain* file_terrain = spec.terrain.generated() ? nullptr : terrains.front().get();
  std::vector<StartStance> stances = start_stances(robot, spec.starts, file_terrain, progress);
  if (file_terrain && robot.start_com_offset_motion)
    for (const StartStance& st : stances)
      try {
        check_terrain_for_robot(*file_terrain, with_stance(robot, st), spec.terrain.file,
                                start_directions(spec));
      } catch (const ConfigError& e) {
        throw UsageError("start " + std::to_string(st.start) + ": " + e.what());
      }
  return stances;
}

RunRecord execute_run(const RobotModel& robot, const SweepSpec& spec, const RunSpec& run,
                      const std::vector<StartStance>& stances, const std::vector<std::shared_ptr<const Terrain>>& terrains,
                      KernelKind kernel) {
  MotionSpec m;
  m.type = spec.motion;
  m.speed = run.speed;
  m.duration = spec.duration;
  m.direction = run.direction;
  if (spec.motion == MotionType::Crab) m.crab_angle = run.param;
  else m.radius = run.param;
  GaitParams g = spec.gait;
  g.mode = run.gait;
  SimOptions o;
  o.record = false;
  o.kernel = kernel;
  o.terrain = terrains.at(static_cast<std::size_t>(run.terrain));
  std::optional<RobotModel> staged;
  if (run.start != 0) staged = with_stance(robot, stances.at(static_cast<std::size_t>(run.start)));
  const RunResult r = Simulator(staged ? *staged : robot, m, g, o).run();
  RunRecord rec;
  rec.id = run.id;
  rec.success = r.success;
  rec.end_time = r.end_time;
  rec.reason = r.failure_reason;
  rec.leg = r.failure_leg ? std::string(leg_name(*r.failure_leg)) : std::string();
  rec.transfers = r.transfers;
  rec.distance = r.distance;
  rec.min_margin = std::isfinite(r.min_margin) ? r.min_margin : 0.0;
  if (r.actuators) rec.actuators = r.actuators->envelope(envelope_joint_names(robot));
  rec.kernel = kernel_name(kernel);
  rec.kernel_decisions = r.kernel.decisions;
  rec.kernel_fallbacks = r.kernel.fallbacks;
  return rec;
}

}  // namespace crawlsim
