// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/support_pattern.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <limits>

#include "crawlsim/geometry/polygon_measure.hpp"

namespace crawlsim {

namespace {
std::vector<Vec2> hull_of(const std::vector<Vec2>& feet_W);
}  // namespace

template <class FT>
BasicConvexRegion<FT> support_pattern(const std::vector<Vec2>& feet_W, double safety_margin) {
  std::vector<BasicPoint<FT>> hull;
  for (const Vec2& h : hull_of(feet_W)) hull.push_back(point_of<FT>(h));
  return BasicConvexRegion<FT>::from_ccw_points(hull).eroded(safety_margin);
}

bool supports(const std::vector<Vec2>& feet_W, const Vec2& p_W, double safety_margin) {
  if (safety_margin > 0.0) {
    try {
      return support_pattern<filtered::FT>(feet_W, safety_margin).contains(point_of<filtered::FT>(p_W));
    } catch (const UncertainDecision&) {
      return support_pattern<exact::FT>(feet_W, safety_margin).contains(point_of<exact::FT>(p_W));
    }
  }
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  const Epick::Point_2 p(p_W.x(), p_W.y());
  const std::size_t n = feet_W.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Epick::Point_2 a(feet_W[i].x(), feet_W[i].y()), b(feet_W[j].x(), feet_W[j].y()),
            c(feet_W[k].x(), feet_W[k].y());
        const auto t = CGAL::orientation(a, b, c);
        if (t == CGAL::COLLINEAR) continue;
        if (CGAL::orientation(a, b, p) != -t && CGAL::orientation(b, c, p) != -t && CGAL::orientation(c, a, p) != -t)
          return true;
      }
  return false;
}

namespace {
/// Convex hull (counter-clockwise) of the feet, selected with exact predicates on the doubles
/// (exact for double input: the hull's vertices are input points).
std::vector<Vec2> hull_of(const std::vector<Vec2>& feet_W) {
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Epick::Point_2> pts, hull;
  for (const Vec2& f : feet_W) pts.emplace_back(f.x(), f.y());
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull), Epick());
  std::vector<Vec2> out;
  for (const auto& h : hull) out.emplace_back(h.x(), h.y());
  return out;
}
}  // namespace

std::vector<Vec2> support_hull(const std::vector<Vec2>& feet_W) { return hull_of(feet_W); }

double hull_margin(const std::vector<Vec2>& hull, const Vec2& p_W) {
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  return convex_inner_distance(hull, p_W);
}

double support_margin(const std::vector<Vec2>& feet_W, const Vec2& p_W) { return hull_margin(hull_of(feet_W), p_W); }

double hull_longitudinal_margin(const std::vector<Vec2>& hull, const Vec2& p_W, const Vec2& u) {
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  const auto [lo, hi] = convex_line_interval(hull, p_W, u);
  return std::min(hi, -lo);
}

double longitudinal_stability_margin(const std::vector<Vec2>& feet_W, const Vec2& p_W, const Vec2& u) {
  return hull_longitudinal_margin(hull_of(feet_W), p_W, u);
}

template <class FT>
std::optional<std::pair<BasicLine<FT>, BasicLine<FT>>> lift_wedge(const BasicPoint<FT>& c, const BasicPoint<FT>& a,
                                                                  const BasicPoint<FT>& b) {
  const BasicVector<FT> u = c - a;
  const BasicVector<FT> w = c - b;
  const int turn = orientation(u, w);
  if (turn == 0) return std::nullopt;
  if (turn > 0) return std::make_pair(BasicLine<FT>(c, u), BasicLine<FT>(c, -w));
  return std::make_pair(BasicLine<FT>(c, w), BasicLine<FT>(c, -u));
}

template <class FT>
std::vector<Eigen::Vector3d> settled_unit_lines(const BasicConvexRegion<FT>& region) {
  std::vector<Eigen::Vector3d> out;
  if (region.empty()) return out;
  for (const BasicLine<FT>& l : region.edge_lines()) {
    const double a = settle(l.a()), b = settle(l.b()), c = settle(l.c());
    const double n = std::hypot(a, b);
    out.emplace_back(a / n, b / n, c / n);
  }
  return out;
}

double signed_inner_distance(const std::vector<Eigen::Vector3d>& unit_lines, const Vec2& p) {
  if (unit_lines.empty()) return -std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& l : unit_lines) best = std::min(best, l.x() * p.x() + l.y() * p.y() + l.z());
  return best;
}

#define CRAWLSIM_INSTANTIATE(FT)                                                                                   \
  template BasicConvexRegion<FT> support_pattern(const std::vector<Vec2>&, double);                                \
  template std::optional<std::pair<BasicLine<FT>, BasicLine<FT>>> lift_wedge(                                      \
      const BasicPoint<FT>&, const BasicPoint<FT>&, const BasicPoint<FT>&);                                        \
  template std::vector<Eigen::Vector3d> settled_unit_lines(const BasicConvexRegion<FT>&);
CRAWLSIM_INSTANTIATE(exact::FT)
CRAWLSIM_INSTANTIATE(filtered::FT)
#undef CRAWLSIM_INSTANTIATE

}  // namespace crawlsim
