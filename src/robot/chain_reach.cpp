// SPDX-License-Identifier: MIT
#include "crawlsim/robot/chain_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/robot/reachable_area.hpp"

namespace crawlsim {

namespace {

using Polygon = std::vector<Vec2>;

/// Choices between candidates compare lengths in this unit of the leg's reach (areas: its square).
constexpr double kLengthQuantum = 1e-9;
constexpr double kAreaQuantum = 1e-12;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Keeps the part of the convex ccw polygon where (x − p)·n ≤ 0.
Polygon clipped(const Polygon& poly, const Vec2& p, const Vec2& n) {
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double da = (a - p).dot(n), db = (b - p).dot(n);
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Polygon convex_hull(Polygon pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance of p inside the convex ccw polygon (positive inside).
double depth(const Polygon& poly, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    d = std::min(d, cross(e, p - poly[i]) / e.norm());
  }
  return d;
}

/// Orders candidates by a score quantised to `quantum` (larger first), then by the smaller |angle|
/// of the point seen from c, then the larger angle: a robot's left and right legs, mirror images,
/// then choose mirror-image points although their scores differ in the last bits.
struct Pick {
  double quantum;
  Vec2 c;
  std::optional<Vec2> point;
  double score = 0.0, abs_angle = 0.0, angle = 0.0;
  void offer(double value, const Vec2& p, const Vec2& at) {
    const double q = std::round(value / quantum);
    const double a = std::atan2(p.y() - c.y(), p.x() - c.x());
    if (!point || q > score || (q == score && (std::abs(a) < abs_angle || (std::abs(a) == abs_angle && a > angle))))
      point = at, score = q, abs_angle = std::abs(a), angle = a;
  }
};

Polygon simplified(Polygon poly, const Vec2& c, double reach, std::size_t max_vertices) {
  while (poly.size() > std::max<std::size_t>(3, max_vertices)) {
    Pick pick{kAreaQuantum * reach * reach, c, {}};
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[(i + poly.size() - 1) % poly.size()];
      const Vec2& b = poly[(i + 1) % poly.size()];
      pick.offer(-0.5 * cross(poly[i] - a, b - a), poly[i], Vec2(static_cast<double>(i), 0.0));
    }
    poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(pick.point->x()));
  }
  return poly;
}

/// Reachability with a warm start: Newton from `warm` first, the full branch search otherwise.
struct Reacher {
  const JointChainLeg& leg;
  const std::vector<double>& heights;
  std::vector<JointVector> warm;
  bool full = true;  ///< false: Newton from the warm start only (a miss shrinks an inner set, safely)
  bool quick = false;  ///< the 8-seed search instead of the 27-seed one
  bool operator()(const Vec2& p) {
    if ((p - leg.pivot_B()).norm() > leg.reach_bound()) return false;
    warm.resize(heights.size(), JointVector());
    for (std::size_t k = 0; k < heights.size(); ++k) {
      const Eigen::Vector3d target = leg.ground_foot_L(p, heights[k]);
      std::optional<JointVector> q;
      if (warm[k].size() == 3) q = leg.inverse_from(target, warm[k]);
      if (!q && (full || warm[k].size() != 3)) q = quick ? leg.inverse_quick(target) : leg.inverse(target);
      if (!q && full && !quick) {
        const auto near = leg.inverse_ignoring_limits(target);
        if (near && leg.limit_excess(*near).maxCoeff() <= kJointLimitSlack) q = near;
      }
      if (!q) return false;
      warm[k] = *q;
    }
    return true;
  }
};

std::optional<Vec2> deepest_reachable(const JointChainLeg& leg, const std::vector<double>& heights) {
  const int n = 31;
  const double r = leg.reach_bound();
  Reacher reach{leg, heights, {}, true, true};
  std::vector<Vec2> in, out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec2 p = leg.pivot_B() + Vec2(-r + 2.0 * r * i / (n - 1), -r + 2.0 * r * j / (n - 1));
      (reach(p) ? in : out).push_back(p);
    }
  std::vector<double> depth2;
  double best_d = -1.0;
  for (const Vec2& p : in) {
    double d = std::numeric_limits<double>::infinity();
    for (const Vec2& o : out) d = std::min(d, (o - p).squaredNorm());
    depth2.push_back(d);
    best_d = std::max(best_d, d);
  }
  if (in.empty()) return std::nullopt;
  Vec2 mean(0.0, 0.0);
  int ties = 0;
  std::optional<Vec2> first;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (depth2[i] >= best_d * (1.0 - 1e-9)) {
      mean += in[i], ++ties;
      if (!first) first = in[i];
    }
  mean /= ties;
  if (reach(mean)) return mean;
  return first;
}

/// The star-shaped inner set around c: in sector k (between rays k and k + 1) the chord at the
/// smaller of the two rays' reach, m_k.
struct Star {
  Vec2 c;
  std::vector<double> m;
  double sector() const { return 2.0 * kPi / static_cast<double>(m.size()); }
  Polygon polygon() const {
    Polygon pts;
    for (std::size_t k = 0; k < m.size(); ++k)
      for (int end = 0; end < 2; ++end) {
        const double a = sector() * (static_cast<double>(k) + end);
        pts.push_back(c + Vec2(std::cos(a), std::sin(a)) * m[k]);
      }
    return pts;
  }
  /// Its boundary's distance from c in the direction of `w`.
  double radius_towards(const Vec2& w) const {
    double phi = std::atan2(w.y() - c.y(), w.x() - c.x());
    if (phi < 0.0) phi += 2.0 * kPi;
    const std::size_t k = std::min(m.size() - 1, static_cast<std::size_t>(phi / sector()));
    const double mid = sector() * (static_cast<double>(k) + 0.5);
    return m[k] * std::cos(0.5 * sector()) / std::cos(phi - mid);
  }
};

Star star(const JointChainLeg& leg, const std::vector<double>& heights, const Vec2& c, const ChainAreaParams& params) {
  const double step = params.ray_step * leg.reach_bound();
  std::vector<double> radii;
  for (int k = 0; k < params.rays; ++k) {
    const double a = 2.0 * kPi * k / params.rays;
    const Vec2 u(std::cos(a), std::sin(a));
    Reacher reach{leg, heights, {}, false};
    double t = 0.0;
    const auto next = [&] {
      const Vec2 p = c + u * (t + step);
      if (reach(p)) return true;
      reach.full = true;
      const bool ok = reach(p);
      reach.full = false;
      return ok;
    };
    while (t < 2.0 * leg.reach_bound() && next()) t += step;
    double hi = t + step;
    for (int b = 0; b < 12; ++b) {
      const double mid = 0.5 * (t + hi);
      (reach(c + u * mid) ? t : hi) = mid;
    }
    radii.push_back(t);
  }
  Star out{c, {}};
  for (std::size_t k = 0; k < radii.size(); ++k) out.m.push_back(std::min(radii[k], radii[(k + 1) % radii.size()]));
  return out;
}

/// The star's convex hull, cut by the line of one star chord at a time (the one a hull vertex
/// crosses, or whose end lies inside the hull, farthest), until no hull vertex lies outside the
/// star and no star vertex inside the hull: then the hull lies in the star. Each chord cuts once.
Polygon convex_inside(const Star& star, double reach) {
  const Polygon s = star.polygon();
  const Vec2& c = star.c;
  const double half = 0.5 * star.sector(), tol = kLengthQuantum * reach;
  const auto mid = [&](std::size_t j) {
    const double a = star.sector() * (static_cast<double>(j) + 0.5);
    return Vec2(std::cos(a), std::sin(a));
  };
  const auto beyond = [&](const Vec2& w, std::size_t j) { return (w - c).dot(mid(j)) - star.m[j] * std::cos(half); };
  std::vector<bool> used(star.m.size(), false);
  Polygon k = convex_hull(s);
  for (std::size_t it = 0; it <= star.m.size() && k.size() >= 3; ++it) {
    Pick pick{tol, c, {}};
    for (std::size_t i = 0; i < s.size(); ++i)
      if (const double d = depth(k, s[i]); d > tol && !used[i / 2]) pick.offer(d, s[i], Vec2(static_cast<double>(i / 2), 0.0));
    for (const Vec2& w : k) {
      double phi = std::atan2(w.y() - c.y(), w.x() - c.x());
      if (phi < 0.0) phi += 2.0 * kPi;
      const double f = phi / star.sector();
      const auto n = static_cast<long>(star.m.size());
      for (long j : {static_cast<long>(std::floor(f - 1e-9)), static_cast<long>(std::floor(f + 1e-9))}) {
        const auto sector = static_cast<std::size_t>(((j % n) + n) % n);
        if (const double d = beyond(w, sector); d > tol && !used[sector]) pick.offer(d, w, Vec2(static_cast<double>(sector), 0.0));
      }
    }
    if (!pick.point) return k;
    const auto j = static_cast<std::size_t>(pick.point->x());
    used[j] = true;
    k = clipped(k, c + mid(j) * (star.m[j] * std::cos(half)), mid(j));
  }
  return {};
}

}  // namespace

bool chain_reaches(const JointChainLeg& leg, const Vec2& foot_B, const std::vector<double>& heights) {
  Reacher reach{leg, heights, {}};
  return reach(foot_B);
}

std::vector<double> area_heights(const JointChainParams& chain, const ChainAreaParams& params) {
  if (!params.height_range) return {chain.base_height};
  std::vector<double> h;
  const int n = std::max(2, params.range_heights);
  for (int i = 0; i < n; ++i)
    h.push_back(params.height_range->x() + (params.height_range->y() - params.height_range->x()) * i / (n - 1));
  return h;
}

AreaCheck check_chain_area(const JointChainLeg& leg, const std::vector<Vec2>& vertices_B, const std::vector<double>& heights,
                           double step_m, const Vec2& anchor_B) {
  AreaCheck out;
  Reacher reach{leg, heights, {}};
  const auto test = [&](const Vec2& p) {
    ++out.checked;
    if (reach(p)) return true;
    if (!out.unreachable_B) out.unreachable_B = p;
    out.all_unreachable_B.push_back(p);
    return out.all_unreachable_B.size() < kChainAreaCheckFailures;
  };
  for (std::size_t i = 0; i < vertices_B.size(); ++i) {
    const Vec2 a = vertices_B[i], b = vertices_B[(i + 1) % vertices_B.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int k = 0; k < n; ++k)
      if (!test(a + (b - a) * (static_cast<double>(k) / n))) return out;
  }
  double x0 = vertices_B[0].x(), x1 = x0, y0 = vertices_B[0].y(), y1 = y0;
  for (const Vec2& v : vertices_B) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
  const long i0 = static_cast<long>(std::ceil((x0 - anchor_B.x()) / step_m)), i1 = static_cast<long>(std::floor((x1 - anchor_B.x()) / step_m));
  const long j0 = static_cast<long>(std::ceil((y0 - anchor_B.y()) / step_m)), j1 = static_cast<long>(std::floor((y1 - anchor_B.y()) / step_m));
  for (long i = i0; i <= i1; ++i)
    for (long j = j0; j <= j1; ++j) {
      const Vec2 p = anchor_B + Vec2(static_cast<double>(i) * step_m, static_cast<double>(j) * step_m);
      if (depth(vertices_B, p) >= 0.0 && !test(p)) return out;
    }
  return out;
}

ChainArea derive_chain_area(const JointChainParams& chain, const ChainAreaParams& params) {
  const JointChainLeg leg(chain);
  const std::vector<double> heights = area_heights(chain, params);
  ChainArea out;
  if (!params.height_range)
    if (const auto fig2b = as_three_dof(chain)) {
      Polygon poly = ThreeDofLeg(*fig2b).inner_polygon_relative_B();
      for (Vec2& v : poly) v += leg.pivot_B();
      const double step = params.check_step * leg.reach_bound();
      const AreaCheck check = poly.size() >= 3 ? check_chain_area(leg, poly, heights, step, leg.pivot_B()) : AreaCheck{};
      if (poly.size() >= 3 && !check.unreachable_B) {
        out.vertices_B = ReachableArea(poly).vertices_B();
        out.centre_B = ReachableArea(poly).centroid_B();
        out.checked_points = check.checked;
        out.from_fig2b = true;
        return out;
      }
    }
  const auto c = deepest_reachable(leg, heights);
  if (!c) {
    out.failure = "no ground point is in reach inside the joint limits";
    return out;
  }
  out.centre_B = *c;
  const double reach = leg.reach_bound(), step = params.check_step * reach;
  const auto max_vertices = static_cast<std::size_t>(params.max_vertices);
  Polygon k = convex_inside(star(leg, heights, *c, params), reach);
  if (k.size() < 3) {
    out.failure = "the convex cuts of the leg's star-shaped reach did not converge";
    return out;
  }
  k = simplified(k, *c, reach, max_vertices);
  for (int round = 0; round <= kChainAreaCutRounds && k.size() >= 3; ++round) {
    const AreaCheck check = check_chain_area(leg, k, heights, step, *c);
    if (!check.unreachable_B) {
      out.vertices_B = k;
      out.checked_points = check.checked;
      return out;
    }
    for (const Vec2& u : check.all_unreachable_B) {
      const Vec2 n = (u - *c).normalized();
      k = clipped(k, u - n * step, n);
      if (k.size() < 3) break;
    }
    k = simplified(k, *c, reach, max_vertices);
    ++out.cuts;
  }
  out.failure = "points of the derived polygon stayed out of reach after " + std::to_string(kChainAreaCutRounds) + " rounds of cuts";
  return out;
}

}  // namespace crawlsim
