// SPDX-License-Identifier: MIT
#include "crawlsim/gait/path_frame.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/geometry/support_pattern.hpp"

namespace crawlsim {

namespace {
constexpr double kMinStep = 1e-4;
constexpr double kRotationSlack = 1e-12;
constexpr double kKmUpperSlack = 2e-9;
/// The exit distance σ [m] is bisected to this width.
constexpr double kExitResolution = 1e-15;
/// The bisected exit [m] is moved this far to the side asked for, so that an upper bound lies
/// past the true exit and a lower bound before it despite the doubles' rounding.
constexpr double kExitBracketSlack = 1e-9;

template <class FT>
BasicConvexRegion<FT> polygon_of(const std::vector<Vec2>& pts) {
  std::vector<BasicPoint<FT>> p;
  p.reserve(pts.size());
  for (const Vec2& v : pts) p.push_back(point_of<FT>(v));
  return BasicConvexRegion<FT>::from_ccw_points(p);
}
}  // namespace

template <class FT>
BodyAreas<FT>::BodyAreas(const RobotModel& robot) {
  for (LegId leg : kAllLegs) body[leg] = polygon_of<FT>(robot.leg(leg).area.vertices_B());
}

template <class FT>
BasicPathFrame<FT>::BasicPathFrame(const RobotModel& robot, const MotionProfile& motion, double s0, double arc_step,
                                   const BodyAreas<FT>* areas)
    : robot_(robot), motion_(motion), s0_(s0), arc_step_(arc_step), straight_(motion.straight()) {
  com0_ = point_of<FT>(motion.com_W(s0));
  u_ = vector_of<FT>(motion.tangent_W(s0));
  for (LegId leg : kAllLegs) {
    const auto& area = robot.leg(leg).area;
    double rho = 0.0;
    for (const Vec2& v : area.vertices_B()) rho = std::max(rho, (v - robot.com_B).norm());
    reach_radius_[leg] = rho;
    if (straight_) {
      const Region body = areas ? areas->body[leg] : polygon_of<FT>(area.vertices_B());
      area0_[leg] = body.translated(com0_ - point_of<FT>(robot.com_B));
    }
  }
}

template <class FT>
BasicPoint<FT> BasicPathFrame<FT>::com_at(const FT& sigma) const {
  if (straight_) return com0_ + u_ * sigma;
  return point_of<FT>(motion_.com_W(s0_ + settle(sigma)));
}

template <class FT>
Vec2 BasicPathFrame<FT>::com_at_double(double sigma) const {
  return motion_.com_W(s0_ + sigma);
}

template <class FT>
BasicConvexRegion<FT> BasicPathFrame<FT>::area_at(LegId leg, const FT& sigma) const {
  if (straight_) return area0_[leg].translated(u_ * sigma);
  const Pose2 pose = motion_.body_pose(s0_ + settle(sigma));
  const FT c(std::cos(pose.yaw)), s(std::sin(pose.yaw));
  const Point o = point_of<FT>(pose.origin_W);
  std::vector<Point> pts;
  for (const Vec2& v : robot_.leg(leg).area.vertices_B()) {
    const FT x(v.x()), y(v.y());
    pts.emplace_back(o.x() + c * x - s * y, o.y() + s * x + c * y);
  }
  return Region::from_ccw_points(pts).eroded(kRotationSlack);
}

template <class FT>
BasicConvexRegion<FT> BasicPathFrame<FT>::area_over(LegId leg, const FT& sigma1, const FT& sigma2) const {
  if (straight_) {
    const FT lo = min_of(sigma1, sigma2), hi = max_of(sigma1, sigma2);
    const Region& a0 = area0_[leg];
    std::vector<BasicLine<FT>> lines;
    for (const BasicLine<FT>& l : a0.edge_lines()) {
      const FT k = l.a() * u_.x() + l.b() * u_.y();
      lines.emplace_back(l.a(), l.b(), l.c() - (k > 0 ? hi : lo) * k);
    }
    if (auto r = Region::from_edge_lines(lines)) return *r;
    Region r = a0.translated(u_ * lo);
    for (const BasicLine<FT>& l : a0.edge_lines()) {
      if (r.empty()) break;
      const FT k = l.a() * u_.x() + l.b() * u_.y();
      if (k > 0) r = r.clipped(BasicLine<FT>(l.a(), l.b(), l.c() - hi * k));
    }
    return r;
  }
  const double a = settle(sigma1), b = settle(sigma2);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / arc_step_)));
  const double delta = (b - a) / n;
  Region r = area_at(leg, sigma1);
  for (int k = 1; k < n && !r.empty(); ++k) r = r.intersected(area_at(leg, FT(a + delta * k)));
  if (!(b > a) || r.empty()) return r;
  const double slack =
      0.5 * delta * (1.0 + reach_radius_[leg] * std::abs(motion_.yaw_rate_per_length()));
  return r.intersected(area_at(leg, sigma2)).eroded(slack);
}

template <class FT>
double BasicPathFrame<FT>::bracket_exit(const std::function<double(double)>& inside, double from, double lipschitz,
                                        bool upper) const {
  double g = inside(from);
  if (g < 0.0) return from;
  double lo = from, hi = from;
  bool found = false;
  double s = from;
  while (s <= from + kKmHorizon) {
    const double step = std::max(g / lipschitz, kMinStep);
    lo = s;
    s += step;
    g = inside(s);
    if (g < 0.0) {
      hi = s;
      found = true;
      break;
    }
  }
  if (!found) return from + kKmHorizon;
  for (int i = 0; i < 60 && hi - lo > kExitResolution; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) < 0.0 ? hi : lo) = mid;
  }
  return upper ? hi + kExitBracketSlack : std::max(from, lo - kExitBracketSlack);
}

template <class FT>
FT BasicPathFrame<FT>::km(LegId leg, const Point& p, const FT& sigma_from, bool upper) const {
  if (straight_) {
    const Region& a0 = area0_[leg];
    bool any = false;
    FT best = 0;
    for (const BasicLine<FT>& l : a0.edge_lines()) {
      const FT k = l.a() * u_.x() + l.b() * u_.y();
      if (!(k > 0)) continue;
      const FT v = l.value(p) / k;
      best = any ? min_of(best, v) : v;
      any = true;
    }
    return any ? best : FT(kKmHorizon);
  }
  return FT(km_double(leg, settle(p), settle(sigma_from)) + (upper ? kKmUpperSlack : 0.0));
}

template <class FT>
std::pair<FT, FT> BasicPathFrame<FT>::km_bounds(LegId leg, const Point& p) const {
  if (straight_) {
    const FT k = km(leg, p);
    return {k, k};
  }
  const double k = km_double(leg, settle(p), 0.0);
  return {FT(k), FT(k + kKmUpperSlack)};
}

template <class FT>
double BasicPathFrame<FT>::km_double(LegId leg, const Vec2& p, double sigma_from) const {
  if (straight_) {
    const Pose2 pose = motion_.body_pose(s0_);
    const Vec2 u = pose.to_body(pose.origin_W + motion_.tangent_W(s0_));
    const Vec2 q = pose.to_body(p);
    const auto& v = robot_.leg(leg).area.vertices_B();
    double best = kKmHorizon;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 e = v[(i + 1) % v.size()] - v[i];
      const Vec2 inward(-e.y(), e.x());
      const double k = inward.dot(u);
      if (!(k > 0.0)) continue;
      best = std::min(best, inward.dot(q - v[i]) / k);
    }
    return best;
  }
  const auto& area = robot_.leg(leg).area;
  const double lipschitz = 1.0 + std::abs(motion_.yaw_rate_per_length()) * ((p - com_at_double(0.0)).norm() + kKmHorizon);
  return bracket_exit([&](double s) { return area.inner_distance_B(motion_.body_pose(s0_ + s).to_body(p)); },
                      sigma_from, lipschitz, false);
}

template <class FT>
FT BasicPathFrame<FT>::exit_distance(const Region& region, bool upper) const {
  if (!region.contains(com0_)) return 0;
  if (straight_) {
    bool any = false;
    FT best = 0;
    for (const BasicLine<FT>& l : region.edge_lines()) {
      const FT k = l.a() * u_.x() + l.b() * u_.y();
      if (!(k < 0)) continue;
      const FT v = l.value(com0_) / (-k);
      best = any ? min_of(best, v) : v;
      any = true;
    }
    return any ? best : FT(kKmHorizon);
  }
  const auto lines = settled_unit_lines(region);
  return FT(bracket_exit([&](double s) { return signed_inner_distance(lines, com_at_double(s)); }, 0.0, 1.0, upper));
}

template struct BodyAreas<exact::FT>;
template struct BodyAreas<filtered::FT>;
template class BasicPathFrame<exact::FT>;
template class BasicPathFrame<filtered::FT>;

}  // namespace crawlsim
