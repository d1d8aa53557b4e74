// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/motion/moving_mass.hpp"
#include "crawlsim/sim/simulator.hpp"

using namespace crawlsim;

namespace {

/// A straight reference at constant velocity v_W from `start`, at full speed from t = 0.
class ConstantTwist final : public MotionReference {
 public:
  ConstantTwist(const Vec2& start, const Vec2& v_W, double yaw_rate = 0.0) : start_(start), v_(v_W), w_(yaw_rate) {}
  ReferenceSample at(double t) const override {
    ReferenceSample r;
    r.com_W = start_ + t * v_;
    r.v_W = v_;
    r.yaw = w_ * t;
    r.yaw_rate = w_;
    return r;
  }
  double end_time() const override { return std::numeric_limits<double>::infinity(); }

 private:
  Vec2 start_, v_;
  double w_;
};

/// m·v' = f − c·v by classical Runge–Kutta with n steps (an integrator written apart from the closed form).
std::pair<double, double> rk4(double m, double c, double f, double x, double v, double t, int n) {
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    const auto acc = [&](double vv) { return (f - c * vv) / m; };
    const double k1v = acc(v), k1x = v;
    const double k2v = acc(v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
    const double k3v = acc(v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
    const double k4v = acc(v + h * k3v), k4x = v + h * k3v;
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {x, v};
}

}  // namespace

TEST_CASE("the moving mass under a constant force follows the closed form", "[motion][mass]") {
  // No drag: x = x0 + v0·t + F·t²/(2m), v = v0 + F·t/m.
  const MovingMass free(4.0, 0.5, 0.0, 0.0);
  BodyState b;
  b.com_W = Eigen::Vector3d(1.0, -2.0, 0.3);
  b.v_com_W = Eigen::Vector3d(0.2, 0.1, 0.0);
  const BodyState after = free.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.25}, 3.0);
  CHECK(after.com_W.x() == Approx(1.0 + 0.2 * 3.0 + 2.0 * 9.0 / 8.0).epsilon(1e-14));
  CHECK(after.com_W.y() == Approx(-2.0 + 0.1 * 3.0 - 1.0 * 9.0 / 8.0).epsilon(1e-14));
  CHECK(after.com_W.z() == 0.3);
  CHECK(after.v_com_W.x() == Approx(0.2 + 2.0 * 3.0 / 4.0).epsilon(1e-14));
  CHECK(after.yaw == Approx(0.25 * 9.0 / (2.0 * 0.5)).epsilon(1e-14));
  CHECK(after.a_com_W.x() == Approx(0.5).epsilon(1e-14));
  // With drag the velocity approaches F/c as e^(−c·t/m): checked against Runge–Kutta.
  const MovingMass damped(4.0, 0.5, 3.0, 0.2);
  for (double t : {0.001, 0.5, 2.0, 10.0}) {
    const BodyState d = damped.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.25}, t);
    const auto [x, v] = rk4(4.0, 3.0, 2.0, 1.0, 0.2, t, 20000);
    CHECK(d.com_W.x() == Approx(x).epsilon(1e-10));
    CHECK(d.v_com_W.x() == Approx(v).epsilon(1e-10));
    const auto [psi, w] = rk4(0.5, 0.2, 0.25, 0.0, 0.0, t, 20000);
    CHECK(d.yaw == Approx(psi).margin(1e-10));
    CHECK(d.yaw_rate == Approx(w).margin(1e-10));
  }
  CHECK(damped.after(b, PlanarWrench{Vec2(2.0, -1.0), 0.0}, 200.0).v_com_W.x() == Approx(2.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("the impedance controller's force stays within its limit, and tracks when not cut", "[motion][controller]") {
  const MovingMass body(10.0, 1.0, 0.0, 0.0);
  ImpedanceParams p;
  p.max_acceleration_mps2 = 0.5;
  const ImpedanceController c(p, body);
  BodyState b;
  ReferenceSample far;
  far.com_W = Vec2(100.0, 0.0);
  const ControlOutput cut = c.command(far, b);
  CHECK(cut.force_limited);
  CHECK(cut.wrench.force_W.norm() == Approx(10.0 * 0.5));
  CHECK(cut.wrench.force_W.y() == 0.0);
  // Small error: F = K·e with K = m·ω² (ω = 4 rad/s), no cut.
  ReferenceSample near;
  near.com_W = Vec2(0.001, 0.0);
  const ControlOutput spring = c.command(near, b);
  CHECK_FALSE(spring.force_limited);
  CHECK(spring.wrench.force_W.x() == Approx(10.0 * 16.0 * 0.001));
  // Yaw error wraps: a reference at +179° seen from −179° is 2° away, not 358°.
  BodyState turned;
  turned.yaw = -179.0 * kPi / 180.0;
  ReferenceSample yaw_ref;
  yaw_ref.yaw = 179.0 * kPi / 180.0;
  CHECK(c.command(yaw_ref, turned).wrench.torque < 0.0);
}

TEST_CASE("a commanded body starts at rest, accelerates within the bound and settles on its reference", "[motion][commanded]") {
  const RobotModel robot = default_robot().model;
  const ConstantTwist ref(robot.com_B, Vec2(0.3, 0.0));
  CommandedMotion m(robot, ref);
  BodyState b = m.advance_to(0.0);
  CHECK(b.v_com_W.norm() == 0.0);
  CHECK(m.pose_at(0.0).origin_W.norm() == 0.0);
  CHECK(m.start_crab_angle_B() == 0.0);
  const double a_max = robot.controller.max_acceleration_mps2;
  double t = 0.0, distance = 0.0, last_x = m.com_at(0.0).x();
  while (t < 8.0) {
    const double next = m.horizon();
    for (int i = 1; i <= 4; ++i) {  // within a period the body moves in closed form
      const double ti = t + (next - t) * i / 4.0;
      CHECK(Vec2(m.state_at(ti).a_com_W.x(), m.state_at(ti).a_com_W.y()).norm() <= a_max * (1.0 + 1e-12));
    }
    b = m.advance_to(next);
    distance += m.com_at(next).x() - last_x;  // a straight walk forward: the path length is Δx
    last_x = m.com_at(next).x();
    t = next;
  }
  CHECK(m.distance_at(t) == Approx(distance).epsilon(1e-9));
  CHECK(b.v_com_W.x() == Approx(0.3).margin(1e-3));
  CHECK(std::abs(b.com_W.x() - ref.at(t).com_W.x()) < 1e-3);
  CHECK(m.limited_periods() > 0);  // 0.3 m/s at once needs more than 1 m/s² at first
  CHECK_THROWS_AS(m.advance_to(m.horizon() + 1.0), std::logic_error);
}

TEST_CASE("a commanded run from rest walks: the gait follows whatever velocity the moving mass has", "[sim][commanded]") {
  const RobotModel robot = default_robot().model;
  const ConstantTwist forward(robot.com_B, Vec2(0.3, 0.0));
  CommandedMotion source(robot, forward);
  GaitParams g;
  const RunResult r = Simulator(robot, source, 20.0, g).run();
  INFO(r.failure_reason << " at " << r.end_time);
  CHECK(r.success);
  CHECK(r.distance == Approx(0.3 * 20.0).margin(0.3));
  CHECK(r.transfers > 8);
}
