// SPDX-License-Identifier: MIT
#include "crawlsim/motion/motion_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "crawlsim/core/direction.hpp"
#include "crawlsim/motion/twist_piece.hpp"

namespace crawlsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ReferenceSample rest_at(const Vec2& com_W, double yaw) {
  ReferenceSample r;
  r.com_W = com_W;
  r.yaw = yaw;
  return r;
}

class PiecewiseReference final : public MotionReference {
 public:
  PiecewiseReference(std::vector<TwistPiece> pieces, ReferenceSample start, double end_time)
      : pieces_(std::move(pieces)), start_(start), end_time_(end_time) {
    for (const TwistPiece& p : pieces_)
      rests_.push_back(std::isfinite(p.law.duration()) ? p.pose_at(p.law.length) : ReferenceSample{});
  }

  ReferenceSample at(double t) const override {
    t = std::max(t, 0.0);
    const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                     [](double time, const TwistPiece& p) { return time < p.t0; });
    if (it == pieces_.begin()) return start_;
    const std::size_t k = static_cast<std::size_t>(it - pieces_.begin()) - 1;
    if (t >= pieces_[k].end_time()) return rests_[k];
    return pieces_[k].at(t);
  }

  double end_time() const override { return end_time_; }

 private:
  std::vector<TwistPiece> pieces_;
  std::vector<ReferenceSample> rests_;
  ReferenceSample start_;
  double end_time_;
};

double ramp_time(double speed, double omega, const RampLimits& ramp) {
  return std::max(speed / ramp.accel, std::abs(omega) / ramp.yaw_accel);
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

std::unique_ptr<MotionReference> segments_reference(const SegmentsCommand& cmd, const ReferenceSample& start) {
  std::vector<TwistPiece> pieces;
  ReferenceSample pose = start;
  double t = 0.0;
  for (const CommandSegment& s : cmd.segments) {
    TwistPiece p;
    p.t0 = t;
    p.start_com_W = pose.com_W;
    p.start_yaw = pose.yaw;
    p.v = s.speed * unit_direction(s.crab_angle);
    p.omega = s.yaw_rate;
    p.law = TrapezoidLaw{s.duration, ramp_time(s.speed, s.yaw_rate, cmd.ramp)};
    pose = p.pose_at(s.duration);
    t = p.end_time() + s.stop;
    pieces.push_back(p);
  }
  const double end = pieces.empty() ? 0.0 : pieces.back().end_time();
  return std::make_unique<PiecewiseReference>(std::move(pieces), start, end);
}

std::unique_ptr<MotionReference> path_reference(const PathCommand& cmd, const ReferenceSample& start) {
  std::vector<TwistPiece> pieces;
  Vec2 com_W = start.com_W;
  double yaw = start.yaw;
  double t = 0.0;
  for (std::size_t i = 0; i < cmd.waypoints_W.size(); ++i) {
    const Vec2 d = cmd.waypoints_W[i] - com_W;
    const double turn = cmd.headings.empty() ? 0.0 : wrap_angle(cmd.headings[i] - yaw);
    const double speed = cmd.leg_speeds.empty() ? cmd.speed : cmd.leg_speeds[i];
    const double length = std::max(d.norm() / speed, std::abs(turn) / cmd.turn_rate);
    if (length > 0.0) {
      TwistPiece p;
      p.t0 = t;
      p.start_com_W = com_W;
      p.start_yaw = yaw;
      p.v = d / length;
      p.omega = turn / length;
      p.body_frame = false;
      p.law = TrapezoidLaw{length, ramp_time(p.v.norm(), p.omega, cmd.ramp)};
      t = p.end_time();
      pieces.push_back(p);
    }
    com_W = cmd.waypoints_W[i];
    yaw += turn;
  }
  return std::make_unique<PiecewiseReference>(std::move(pieces), start, t);
}

std::unique_ptr<MotionReference> stream_reference(const StreamCommand& cmd, const ReferenceSample& start) {
  std::vector<TwistPiece> pieces;
  ReferenceSample pose = start;
  double end = 0.0;
  for (std::size_t i = 0; i < cmd.rows.size(); ++i) {
    const StreamCommandRow& row = cmd.rows[i];
    TwistPiece p;
    p.t0 = row.t;
    p.start_com_W = pose.com_W;
    p.start_yaw = pose.yaw;
    p.v = row.v_B;
    p.omega = row.omega;
    p.law = TrapezoidLaw{i + 1 < cmd.rows.size() ? cmd.rows[i + 1].t - row.t : kInf, 0.0};
    if (i + 1 < cmd.rows.size()) pose = p.pose_at(p.law.length);
    const bool moving = row.v_B.x() != 0.0 || row.v_B.y() != 0.0 || row.omega != 0.0;
    if (moving) end = i + 1 < cmd.rows.size() ? cmd.rows[i + 1].t : kInf;
    pieces.push_back(p);
  }
  return std::make_unique<PiecewiseReference>(std::move(pieces), start, end);
}

}  // namespace

std::unique_ptr<MotionReference> make_reference(const CommandSpec& spec, const Vec2& start_com_W, double start_yaw) {
  const ReferenceSample start = rest_at(start_com_W, start_yaw);
  if (const auto* s = std::get_if<SegmentsCommand>(&spec.kind)) return segments_reference(*s, start);
  if (const auto* p = std::get_if<PathCommand>(&spec.kind)) return path_reference(*p, start);
  return stream_reference(std::get<StreamCommand>(spec.kind), start);
}

}  // namespace crawlsim
