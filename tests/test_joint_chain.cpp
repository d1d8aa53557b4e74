// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <random>

#include "chain_fixture.hpp"
#include "crawlsim/robot/chain_reach.hpp"
#include "crawlsim/robot/joint_chain.hpp"
#include "crawlsim/robot/reachable_area.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"

using namespace crawlsim;

namespace {

JointVector random_inside(const JointChainLeg& leg, std::mt19937& rng) {
  JointVector q(3);
  for (int k = 0; k < 3; ++k) q[k] = std::uniform_real_distribution<double>(leg.limits(k).x(), leg.limits(k).y())(rng);
  return q;
}

std::vector<std::pair<const char*, JointChainParams>> layouts() {
  return {{"fig2b", test::fig2b_chain()}, {"mammal", test::mammal_chain()}, {"skewed", test::skewed_chain()}};
}

}  // namespace

TEST_CASE("the Fig. 2b chain's forward kinematics are the three-dof leg's, turned by the mount yaw", "[chain]") {
  const JointChainLeg chain(test::fig2b_chain());
  ThreeDofLegParams p;
  p.coxa = 0.05, p.femur = 0.30, p.tibia = 0.35, p.height = 0.30, p.mount_yaw = 0.5 * M_PI;
  const ThreeDofLeg fig2b(p);
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const JointVector q = random_inside(chain, rng);
    const Eigen::Vector3d f = fig2b.forward(q);
    const Eigen::Vector3d turned(-f.y(), f.x(), f.z());  // R(90°) of the leg frame into B
    REQUIRE((chain.forward(q) - turned).norm() < 1e-12);
  }
  CHECK(chain.pivot_height() == 0.30);
}

TEST_CASE("as_three_dof reads the Fig. 2b layout back, and no other", "[chain]") {
  const auto p = as_three_dof(test::fig2b_chain());
  REQUIRE(p);
  CHECK(p->coxa == Approx(0.05).margin(1e-15));
  CHECK(p->femur == Approx(0.30).margin(1e-15));
  CHECK(p->tibia == Approx(0.35).margin(1e-15));
  CHECK(p->mount_yaw == Approx(0.5 * M_PI).margin(1e-15));
  CHECK(p->knee_limits.y() == Approx(2.4).margin(1e-15));
  CHECK_FALSE(as_three_dof(test::mammal_chain()));
  CHECK_FALSE(as_three_dof(test::skewed_chain()));
  JointChainParams flipped = test::fig2b_chain();
  flipped.joints[1].axis = {0.0, -1.0, 0.0};  // hip pitch positive upward: limits mirror
  const auto f = as_three_dof(flipped);
  REQUIRE(f);
  CHECK(f->hip_pitch_limits.x() == Approx(-1.2));
  CHECK(f->hip_pitch_limits.y() == Approx(0.5));
}

TEST_CASE("inverse kinematics of random configurations inside the limits meet the foot within 1e-9 m", "[chain]") {
  for (const auto& [name, params] : layouts()) {
    INFO(name);
    const JointChainLeg leg(params);
    std::mt19937 rng(11);
    int found_own_branch = 0;
    for (int i = 0; i < 100; ++i) {
      const JointVector q = random_inside(leg, rng);
      const Eigen::Vector3d foot = leg.forward(q);
      const auto all = leg.inverse_all(foot);
      REQUIRE_FALSE(all.empty());
      for (const JointVector& s : all) {
        CHECK((leg.forward(s) - foot).norm() < 1e-9);
        for (bool out : leg.outside_limits(s)) CHECK_FALSE(out);
      }
      const auto chosen = leg.inverse(foot);
      INFO("q " << q.transpose());
      REQUIRE(chosen);
      CHECK((leg.forward(*chosen) - foot).norm() < 1e-9);
      for (const JointVector& s : all) found_own_branch += (s - q).cwiseAbs().maxCoeff() < 1e-6;
    }
    CHECK(found_own_branch >= 95);  // near-singular configurations may merge branches
  }
}

TEST_CASE("the chain's Jacobian matches central differences of its forward kinematics", "[chain]") {
  for (const auto& [name, params] : layouts()) {
    INFO(name);
    const JointChainLeg leg(params);
    std::mt19937 rng(3);
    for (int i = 0; i < 50; ++i) {
      const JointVector q = random_inside(leg, rng);
      const FootJacobian j = leg.jacobian(q);
      const double h = 1e-6;
      for (int k = 0; k < 3; ++k) {
        JointVector a = q, b = q;
        a[k] += h, b[k] -= h;
        const Eigen::Vector3d d = (leg.forward(a) - leg.forward(b)) / (2.0 * h);
        CHECK((j.col(k) - d).norm() < 1e-8);
      }
    }
  }
}

TEST_CASE("a point out of every branch's reach has no inverse", "[chain]") {
  const JointChainLeg leg(test::mammal_chain());
  CHECK_FALSE(leg.inverse(Eigen::Vector3d(0.0, 0.0, -0.9)));
  CHECK_FALSE(leg.inverse_ignoring_limits(Eigen::Vector3d(0.0, 0.0, -0.9)));
  const auto q = leg.inverse_ignoring_limits(Eigen::Vector3d(0.0, 0.08, -0.499));  // knee nearly straight: beyond its −0.4 limit
  REQUIRE(q);
  CHECK(leg.limit_excess(*q).maxCoeff() > 0.0);
}

TEST_CASE("the Fig. 2b chain's area is the three-dof leg's polygon", "[chain][area][heavy]") {
  const ChainArea a = derive_chain_area(test::fig2b_chain(), {});
  REQUIRE(a.from_fig2b);
  ThreeDofLegParams p;
  p.coxa = 0.05, p.femur = 0.30, p.tibia = 0.35, p.height = 0.30, p.mount_yaw = 0.5 * M_PI;
  p.hip_yaw_limits = {-0.6, 0.6}, p.hip_pitch_limits = {-0.5, 1.2}, p.knee_limits = {0.0, 2.4};
  std::vector<Vec2> expected = ThreeDofLeg(p).inner_polygon_relative_B();
  for (Vec2& v : expected) v += Vec2(0.5, 0.25);
  const std::vector<Vec2> want = ReachableArea(expected).vertices_B();
  REQUIRE(a.vertices_B.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) CHECK((a.vertices_B[i] - want[i]).norm() < 1e-12);
}

namespace {
/// Every one of `n` seeded random points of the polygon (rejection from its bounding box) and
/// every vertex is reached inside the limits by the full branch search at every height.
void require_reachable_everywhere(const JointChainLeg& leg, const std::vector<Vec2>& poly, const std::vector<double>& heights, int n) {
  const ReachableArea area(poly);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vec2& v : poly) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
  std::mt19937 rng(2024);
  std::vector<Vec2> pts(poly);
  while (static_cast<int>(pts.size()) < n + static_cast<int>(poly.size())) {
    const Vec2 p(std::uniform_real_distribution<double>(x0, x1)(rng), std::uniform_real_distribution<double>(y0, y1)(rng));
    if (area.contains_B(p)) pts.push_back(p);
  }
  for (const Vec2& p : pts)
    for (double h : heights) {
      INFO("point " << p.transpose() << " height " << h);
      REQUIRE(leg.inverse(leg.ground_foot_L(p, h)));
    }
}
}  // namespace

TEST_CASE("an area derived from kinematics is reachable at every point an independent sampling tries", "[chain][area][heavy]") {
  for (const auto& [name, params] : layouts()) {
    INFO(name);
    const ChainArea a = derive_chain_area(params, {});
    REQUIRE(a.vertices_B.size() >= 3);
    CHECK(ReachableArea(a.vertices_B).area() > 0.01);
    require_reachable_everywhere(JointChainLeg(params), a.vertices_B, {params.base_height}, 3000);
  }
}

TEST_CASE("an area derived over a height range is reachable at heights between the sampled ones", "[chain][area][heavy]") {
  ChainAreaParams settings;
  settings.height_range = Eigen::Vector2d(0.36, 0.42);
  const JointChainParams chain = test::mammal_chain();
  const ChainArea range = derive_chain_area(chain, settings);
  const ChainArea single = derive_chain_area(chain, {});
  REQUIRE(range.vertices_B.size() >= 3);
  CHECK_FALSE(range.from_fig2b);
  CHECK(ReachableArea(range.vertices_B).area() < ReachableArea(single.vertices_B).area());
  require_reachable_everywhere(JointChainLeg(chain), range.vertices_B, {0.36, 0.37, 0.385, 0.40, 0.41, 0.42}, 1000);
}

namespace {
/// The mammal chain's mirror image in B's x–z plane (a right leg of a left one).
JointChainParams mirrored(JointChainParams c) {
  for (ChainJoint& j : c.joints) {
    j.origin_xyz.y() = -j.origin_xyz.y();
    j.axis = Eigen::Vector3d(-j.axis.x(), j.axis.y(), -j.axis.z());  // M·R(a, q)·M = R(−M·a, q) for M = diag(1, −1, 1)
  }
  c.foot.y() = -c.foot.y();
  return c;
}
}  // namespace

TEST_CASE("a leg's mirror image gets the mirror image of its area", "[chain][area][heavy]") {
  JointChainParams left = test::mammal_chain();
  left.joints[0].limits = {-0.2, 0.6};
  const ChainArea a = derive_chain_area(left, {});
  const ChainArea b = derive_chain_area(mirrored(left), {});
  REQUIRE(a.vertices_B.size() == b.vertices_B.size());
  std::vector<Vec2> want;
  for (const Vec2& v : a.vertices_B) want.emplace_back(v.x(), -v.y());
  for (const Vec2& v : b.vertices_B) {
    const double nearest = std::min_element(want.begin(), want.end(), [&](const Vec2& p, const Vec2& q) {
                             return (p - v).norm() < (q - v).norm();
                           })->operator-(v).norm();
    CHECK(nearest < 1e-9);
  }
}

TEST_CASE("an area derived from kinematics scales with the leg: twice the lengths, four times the area", "[chain][area][heavy]") {
  JointChainParams big = test::mammal_chain();
  for (ChainJoint& j : big.joints) j.origin_xyz *= 2.0;
  big.foot *= 2.0;
  big.base_height *= 2.0;
  const double small_area = ReachableArea(derive_chain_area(test::mammal_chain(), {}).vertices_B).area();
  const ChainArea a = derive_chain_area(big, {});
  REQUIRE(a.vertices_B.size() >= 3);
  CHECK(ReachableArea(a.vertices_B).area() == Approx(4.0 * small_area).epsilon(1e-6));
}
