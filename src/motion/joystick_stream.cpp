// SPDX-License-Identifier: MIT
#include "crawlsim/motion/joystick_stream.hpp"

#include <cmath>

#include "crawlsim/core/counter_random.hpp"

namespace crawlsim {

namespace {

double draw(std::uint64_t seed, std::uint64_t k, std::uint64_t j) {
  return unit_double(mix64(mix64(seed ^ 0x636f6d6d616e64ULL) + kSplitMixGamma * (4 * k + j + 1)));
}

double toward_zero(double v, double per_unit) { return std::trunc(v * per_unit) / per_unit; }

}  // namespace

StreamCommand joystick_stream(const JoystickStreamParams& p) {
  StreamCommand stream;
  double t = 0.0;
  for (std::uint64_t k = 0; t < p.duration; ++k) {
    const double speed = p.max_speed * draw(p.seed, k, 1);
    const double heading = 2.0 * kPi * draw(p.seed, k, 2) - kPi;
    StreamCommandRow row;
    row.t = t;
    row.v_B = Vec2(toward_zero(speed * std::cos(heading), 1e4), toward_zero(speed * std::sin(heading), 1e4));
    row.omega = toward_zero(p.max_yaw_rate * (2.0 * draw(p.seed, k, 3) - 1.0), 1e4);
    stream.rows.push_back(row);
    t = std::round((t + p.min_hold + (p.max_hold - p.min_hold) * draw(p.seed, k, 0)) * 1000.0) / 1000.0;
  }
  StreamCommandRow rest;
  rest.t = p.duration;
  stream.rows.push_back(rest);
  return stream;
}

}  // namespace crawlsim
