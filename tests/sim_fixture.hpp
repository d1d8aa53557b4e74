// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

#include "crawlsim/sim/simulator.hpp"
#include "timeline_table.hpp"

namespace crawlsim::test {

/// One run of the robot along a motion of `type` at `speed` [m/s] with gait `mode`: crab angle
/// [rad], turn radius [m] and duration [s] as given, everything else at its defaults.
inline RunResult run_motion(const RobotModel& robot, MotionType type, double speed, GaitMode mode, double crab_angle = 0.0,
                            double radius = 2.0, double duration = 25.0, SimOptions options = {}) {
  MotionSpec m;
  m.type = type;
  m.speed = speed;
  m.crab_angle = crab_angle;
  m.radius = radius;
  m.duration = duration;
  GaitParams g;
  g.mode = mode;
  return Simulator(robot, m, g, std::move(options)).run();
}

/// The kinds of run failure the tests name. Today a kind is the failure message the simulator
/// writes; with a FailureKind in src/sim these become its values and `failed_with` compares
/// the run's kind, so no test compares a message itself.
namespace failure {
inline constexpr std::string_view kFootInForbiddenZone = "foot landed in a forbidden zone";
inline constexpr std::string_view kPeriodicFootholdForbidden = "periodic gait: scheduled foothold in a forbidden zone";
inline constexpr std::string_view kStanceFootOutOfReach = "stance foot left its reachable area";
}  // namespace failure

/// True when the run failed, and for the failure kind `kind` (a `failure::` constant).
inline bool failed_with(const RunResult& r, std::string_view kind) { return !r.success && r.failure_reason == kind; }

}  // namespace crawlsim::test
