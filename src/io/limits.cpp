// SPDX-License-Identifier: MIT
#include "crawlsim/io/limits.hpp"

#include "crawlsim/core/format.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"

#include <cmath>

namespace crawlsim::limits {

Vec2 world_point(const JsonNode& n) {
  const Vec2 p = n.as_vec2();
  for (std::size_t i = 0; i < 2; ++i)
    if (std::abs(p[static_cast<Eigen::Index>(i)]) > kMaxWorldCoordinate)
      n.at(i).fail("coordinate must be " + range_text(-kMaxWorldCoordinate, kMaxWorldCoordinate) + " m");
  return p;
}

std::string range_text(double lo, double hi) {
  const auto text = [](double x) {  // seeds up to 2^53 - 1 print whole
    return format_double(x, std::abs(x) > 1e15 && x == std::floor(x) ? "%.0f" : "%.6g");
  };
  return "between " + text(lo) + " and " + text(hi);
}

void check_run_work(const MotionSpec& motion, const GaitParams& gait, double sample_period, const std::string& where) {
  const double samples = motion.duration / sample_period;
  if (!(samples <= kMaxSamples))
    throw UsageError(where + ": duration / sample period = " + format_double(samples, "%.3g") +
                     " timeline rows, more than " + format_double(kMaxSamples, "%.0f") +
                     " (shorten the run or sample less often)");
  const double ticks = motion.duration / gait.control_period;
  if (!(ticks <= kMaxTicks))
    throw UsageError(where + ": duration / control period = " + format_double(ticks, "%.3g") + " control ticks, more than " +
                     format_double(kMaxTicks, "%.0f") + " (shorten the run or lengthen the control period)");
}

}  // namespace crawlsim::limits
