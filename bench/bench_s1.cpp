// SPDX-License-Identifier: MIT
// Prints the S1 decision time (median, 99th percentile over the decisions of real runs) and
// the wall time of one 25-s run, for a few motions on the default robot.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

int main() {
  const RobotModel robot = default_robot().model;
  struct Case { const char* name; MotionType type; double speed, angle, radius; GaitMode mode; };
  const Case cases[] = {{"crab 0deg wave 0.5 m/s", MotionType::Crab, 0.5, 0.0, 2.0, GaitMode::Wave},
                        {"crab 0deg wave 0.3 m/s", MotionType::Crab, 0.3, 0.0, 2.0, GaitMode::Wave},
                        {"crab 45deg wave 0.1 m/s", MotionType::Crab, 0.1, 0.7853981633974483, 2.0, GaitMode::Wave},
                        {"crab 0deg random 0.1 m/s", MotionType::Crab, 0.1, 0.0, 2.0, GaitMode::Random},
                        {"turn r=1 wave 0.1 m/s", MotionType::Turn, 0.1, 0.0, 1.0, GaitMode::Wave}};
  std::printf("%-28s %9s %12s %12s %12s %10s\n", "case", "S1 calls", "median [us]", "p99 [us]", "run [ms]", "outcome");
  for (const Case& c : cases) {
    MotionSpec m;
    m.type = c.type;
    m.speed = c.speed;
    m.crab_angle = c.angle;
    m.radius = c.radius;
    GaitParams g;
    g.mode = c.mode;
    SimOptions o;
    o.record = false;
    o.time_decisions = true;
    const auto t0 = std::chrono::steady_clock::now();
    RunResult r = Simulator(robot, m, g, o).run();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> us = r.decision_us;
    std::sort(us.begin(), us.end());
    const double med = us.empty() ? 0.0 : us[us.size() / 2];
    const double p99 = us.empty() ? 0.0 : us[std::min(us.size() - 1, us.size() * 99 / 100)];
    std::printf("%-28s %9zu %12.1f %12.1f %12.1f %10s\n", c.name, us.size(), med, p99, ms,
                r.success ? "success" : "failure");
  }
}
