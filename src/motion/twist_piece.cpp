// SPDX-License-Identifier: MIT
#include "crawlsim/motion/twist_piece.hpp"

#include <algorithm>
#include <cmath>

namespace crawlsim {

namespace {

constexpr double kSincSeriesBelow = 1e-8;  // |y| below which sin(y)/y = 1 − y²/6 to the last bit

double sinc(double y) { return std::abs(y) < kSincSeriesBelow ? 1.0 - y * y / 6.0 : std::sin(y) / y; }

Vec2 rotate(double yaw, const Vec2& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }

}  // namespace

double TrapezoidLaw::duration() const {
  if (ramp <= 0.0) return length;
  const double peak = std::min(1.0, std::sqrt(length / ramp));
  return 2.0 * peak * ramp + (length / peak - peak * ramp);
}

TrapezoidLaw::Point TrapezoidLaw::at(double tau) const {
  const double end = duration();
  tau = std::clamp(tau, 0.0, end);
  if (ramp <= 0.0) return {tau, 1.0, 0.0};
  const double peak = std::min(1.0, std::sqrt(length / ramp));
  const double rise = peak * ramp;
  if (tau < rise) return {tau * tau / (2.0 * ramp), tau / ramp, 1.0 / ramp};
  const double u = end - tau;
  if (u < rise) return {length - u * u / (2.0 * ramp), u / ramp, -1.0 / ramp};
  return {peak * rise / 2.0 + peak * (tau - rise), peak, 0.0};
}

ReferenceSample TwistPiece::pose_at(double sigma) const {
  ReferenceSample r;
  r.yaw = start_yaw + omega * sigma;
  if (!body_frame) {
    r.com_W = start_com_W + v * sigma;
    return r;
  }
  const double half = omega * sigma / 2.0;
  const double along = sigma * sinc(2.0 * half);
  const double across = sigma * std::sin(half) * sinc(half);
  r.com_W = start_com_W + rotate(start_yaw, along * v + across * perp(v));
  return r;
}

ReferenceSample TwistPiece::at(double t) const {
  const TrapezoidLaw::Point p = law.at(t - t0);
  ReferenceSample r = pose_at(p.sigma);
  const Vec2 dp = body_frame ? rotate(r.yaw, v) : v;
  const Vec2 ddp = body_frame ? Vec2(omega * perp(dp)) : Vec2(0.0, 0.0);
  r.v_W = p.rate * dp;
  r.yaw_rate = p.rate * omega;
  r.a_W = p.rate_dot * dp + p.rate * p.rate * ddp;
  r.yaw_acc = p.rate_dot * omega;
  return r;
}

}  // namespace crawlsim
