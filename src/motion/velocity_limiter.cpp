// SPDX-License-Identifier: MIT
#include "crawlsim/motion/velocity_limiter.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

std::string where(double crab_angle, double curvature) {
  return "crab angle " + format_double(normalized_degrees(crab_angle * 180.0 / kPi), "%.6g") + " deg, curvature " +
         format_double(curvature, "%.6g") + " 1/m";
}

void check_time(const CommandSpec& spec, const std::string& pointer, double time, double max_time) {
  if (!(time <= max_time))
    throw ConfigError(spec.file, pointer,
                      "slowed to the envelope it takes " + format_double(time, "%.6g") + " s at full twist, more than " +
                          format_shortest(max_time) + " s");
}

int clamp_segments(SegmentsCommand& cmd, const CommandSpec& spec, const EnvelopeTable& envelope, double max_time) {
  int clamps = 0;
  for (std::size_t i = 0; i < cmd.segments.size(); ++i) {
    CommandSegment& s = cmd.segments[i];
    if (!(s.speed > 0.0)) continue;
    const double curvature = s.yaw_rate / s.speed;
    const double limit = envelope.speed_at(s.crab_angle, curvature);
    if (s.speed <= limit) continue;
    const std::string pointer = "/segments/" + std::to_string(i);
    if (!(limit > 0.0))
      throw ConfigError(spec.file, pointer,
                        "the envelope of the " + envelope.gait + " gait allows no speed at " + where(s.crab_angle, curvature) +
                            ": the segment cannot be walked");
    const double factor = limit / s.speed;
    s.duration /= factor;
    check_time(spec, pointer, s.duration, max_time);
    s.yaw_rate *= factor;
    s.speed = limit;
    ++clamps;
  }
  return clamps;
}

int clamp_path(PathCommand& cmd, const CommandSpec& spec, const EnvelopeTable& envelope, const Vec2& start_com_W,
               double start_yaw, double max_time) {
  std::vector<double> speeds(cmd.waypoints_W.size(), cmd.speed);
  int clamps = 0;
  Vec2 com_W = start_com_W;
  double yaw = start_yaw;
  for (std::size_t i = 0; i < cmd.waypoints_W.size(); ++i) {
    const Vec2 d = cmd.waypoints_W[i] - com_W;
    const double turn = cmd.headings.empty() ? 0.0 : wrap_angle(cmd.headings[i] - yaw);
    const double length = d.norm();
    if (length > 0.0) {
      const double leg_speed = length / std::max(length / cmd.speed, std::abs(turn) / cmd.turn_rate);
      const double heading = std::atan2(d.y(), d.x());
      const double limit = envelope.min_speed_between(heading - yaw, heading - yaw - turn, 0.0);
      if (leg_speed > limit) {
        const std::string pointer = "/waypoints/" + std::to_string(i);
        if (!(limit > 0.0))
          throw ConfigError(spec.file, pointer,
                            "the envelope of the " + envelope.gait + " gait allows no speed on the leg to this waypoint (" +
                                where(heading - yaw, 0.0) + "): the path cannot be walked");
        check_time(spec, pointer, length / limit, max_time);
        speeds[i] = limit;
        ++clamps;
      }
    }
    com_W = cmd.waypoints_W[i];
    yaw += turn;
  }
  if (clamps > 0) cmd.leg_speeds = std::move(speeds);
  return clamps;
}

}  // namespace

BodyTwist clamp_twist(const BodyTwist& twist, const EnvelopeTable& envelope) {
  const double speed = twist.v_B.norm();
  if (!(speed > 0.0)) return twist;
  const double limit = envelope.speed_at(std::atan2(twist.v_B.y(), twist.v_B.x()), twist.omega / speed);
  if (speed <= limit) return twist;
  double factor = std::max(limit, 0.0) / speed;
  while ((twist.v_B * factor).norm() > limit) factor = std::nextafter(factor, 0.0);
  return BodyTwist{twist.v_B * factor, twist.omega * factor};
}

ClampedCommand clamp_command(const CommandSpec& spec, const EnvelopeTable& envelope, const Vec2& start_com_W,
                             double start_yaw, double max_time) {
  ClampedCommand out{spec, 0};
  if (auto* s = std::get_if<SegmentsCommand>(&out.spec.kind)) {
    out.clamps = clamp_segments(*s, spec, envelope, max_time);
  } else if (auto* p = std::get_if<PathCommand>(&out.spec.kind)) {
    out.clamps = clamp_path(*p, spec, envelope, start_com_W, start_yaw, max_time);
  } else {
    for (StreamCommandRow& row : std::get<StreamCommand>(out.spec.kind).rows) {
      const BodyTwist clamped = clamp_twist(BodyTwist{row.v_B, row.omega}, envelope);
      if (clamped.v_B == row.v_B && clamped.omega == row.omega) continue;
      row.v_B = clamped.v_B;
      row.omega = clamped.omega;
      ++out.clamps;
    }
  }
  return out;
}

}  // namespace crawlsim
