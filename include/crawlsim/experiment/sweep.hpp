// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief A sweep's terrains and start stances, and one of its runs executed (with the parts of a sweep it includes: grid, spec, records, tables).

#include <memory>
#include <vector>

#include "crawlsim/experiment/grid.hpp"
#include "crawlsim/experiment/run_record.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/experiment/sweep_spec.hpp"
#include "crawlsim/experiment/sweep_tables.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// The terrains of a sweep in RunSpec::terrain order (one null pointer when the sweep has none).
/// ConfigError/UsageError when a terrain file is invalid or a start stands on forbidden ground.
std::vector<std::shared_ptr<const Terrain>> sweep_terrains(const SweepSpec& spec, const RobotModel& robot);

/// The stances of the sweep's starts on its `terrains` (sweep_terrains): on a terrain file, feet
/// on forbidden ground are redrawn; generated terrains keep the start area free.
std::vector<StartStance> sweep_stances(const SweepSpec& spec, const RobotModel& robot,
                                       const std::vector<std::shared_ptr<const Terrain>>& terrains,
                                       const StanceProgress& progress = {});

/// Runs one simulation (no timeline) from stances[run.start] (start_stances of the spec) on
/// terrains[run.terrain] and returns its record.
RunRecord execute_run(const RobotModel& robot, const SweepSpec& spec, const RunSpec& run,
                      const std::vector<StartStance>& stances, const std::vector<std::shared_ptr<const Terrain>>& terrains,
                      KernelKind kernel = KernelKind::Filtered);

}  // namespace crawlsim
