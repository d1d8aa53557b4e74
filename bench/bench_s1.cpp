// SPDX-License-Identifier: MIT
// Prints, for both number kernels, the S1 decision time (median, 99th percentile over the
// decisions of real runs), the wall time of one 25-s run and the exact-fallback rate, for a few
// motions on the default robot (docs/performance.md).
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
  std::printf("%-26s %-8s %8s %11s %9s %9s %10s %9s\n", "case", "kernel", "S1 calls", "median[us]", "p99[us]",
              "run[ms]", "fallbacks", "outcome");
  for (const Case& c : cases) {
    for (KernelKind kernel : {KernelKind::Filtered, KernelKind::Exact}) {
      MotionSpec m;
      m.type = c.type;
      m.speed = c.speed;
      m.crab_angle = c.angle;
      m.radius = c.radius;
      GaitParams g;
      g.mode = c.mode;
      SimOptions o;
      o.record = false;
      o.kernel = kernel;
      RunResult timed = Simulator(robot, m, g, [&] { SimOptions t = o; t.time_decisions = true; return t; }()).run();
      const auto t0 = std::chrono::steady_clock::now();
      const RunResult r = Simulator(robot, m, g, o).run();
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::vector<double> us = timed.decision_us;
      std::sort(us.begin(), us.end());
      const double med = us.empty() ? 0.0 : us[us.size() / 2];
      const double p99 = us.empty() ? 0.0 : us[std::min(us.size() - 1, us.size() * 99 / 100)];
      const double rate = r.kernel.decisions ? 100.0 * r.kernel.fallbacks / r.kernel.decisions : 0.0;
      std::printf("%-26s %-8s %8zu %11.1f %9.1f %9.1f %9.2f%% %9s\n", c.name, kernel_name(kernel).c_str(), us.size(), med,
                  p99, ms, rate, r.success ? "success" : "failure");
    }
  }
}
