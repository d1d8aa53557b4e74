// SPDX-License-Identifier: MIT
#include "crawlsim/gait/periodic_gait.hpp"

#include <cmath>
#include <limits>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/geometry/polygon_measure.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

namespace {
/// The stroke stays this far inside both ends of the chord [m], so rounding of the double
/// foot positions cannot put a foot outside its area at the instant the gait lifts it.
constexpr double kEdgeGuard = 1e-12;
/// An instant within this many periods after a lift is that lift's (not the next period's): the
/// schedule's t / period rounds.
constexpr double kLiftPhaseSlack = 1e-12;
}  // namespace

double chord_through(const std::vector<Vec2>& poly, const Vec2& p, const Vec2& u, Vec2* front) {
  const auto [lo, hi] = convex_line_interval(poly, p, u);
  if (front) *front = p + hi * u;
  return std::max(0.0, hi - lo);
}

double PeriodicGait::top_speed(double c, double vf, double h) { return c * vf / (4.0 * c + 6.0 * h); }

PeriodicGait::PeriodicGait(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params)
    : motion_(motion) {
  const double alpha = motion.crab_angle_B(0.0);
  const Vec2 u_B = unit_direction(alpha);
  chord_ = std::numeric_limits<double>::infinity();
  for (LegId leg : kAllLegs) {
    const auto& area = robot.leg(leg).area;
    Vec2 front;
    chord_ = std::min(chord_, chord_through(area.vertices_B(), area.centroid_B(), u_B, &front) - 2.0 * kEdgeGuard);
    front_B_[leg] = front - kEdgeGuard * u_B;
  }
  const double v = motion.speed(), vf = robot.transfer.foot_speed, h = robot.transfer.clearance;
  beta_ = params.duty_factor ? *params.duty_factor : chord_ * (vf - v) / (2.0 * h * v + chord_ * vf);
  const double denom = vf * (1.0 - beta_) - v;
  if (!(denom > 0.0)) {
    feasible_ = false;
    why_ = "no period: the foot cannot make a stride in the transfer time (v >= v_f (1 - beta))";
    period_ = std::numeric_limits<double>::infinity();
    return;
  }
  period_ = 2.0 * h / denom;
  stride_ = v * period_;
  const GaitGenerator gen(robot, motion, params);
  const auto seq = gen.wave_sequence(0.0);
  phase_[seq[0]] = 0.0;                                  // FL
  phase_[seq[2]] = 0.5;                                  // FR
  phase_[seq[3]] = std::fmod(beta_, 1.0);                // RL
  phase_[seq[1]] = std::fmod(beta_ - 0.5 + 1.0, 1.0);    // RR
}

double PeriodicGait::next_lift(LegId leg, double t) const {
  const double lift_phase = touchdown_phase(leg) + beta_;
  const double k = std::ceil((t / period_ - lift_phase) - kLiftPhaseSlack);
  return (lift_phase + k) * period_;
}

Vec2 PeriodicGait::foothold_at(LegId leg, double t) const {
  return motion_.body_pose(motion_.path_length(t)).to_world(front_B_[leg]);
}

PerLeg<Vec2> PeriodicGait::initial_feet() const {
  PerLeg<Vec2> feet;
  for (LegId leg : kAllLegs) {
    const double since = std::fmod(1.0 - touchdown_phase(leg), 1.0) * period_;
    feet[leg] = foothold_at(leg, -since);
  }
  return feet;
}

}  // namespace crawlsim
