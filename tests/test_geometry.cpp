// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <random>

#include "crawlsim/geometry/inscribed_disk.hpp"
#include "crawlsim/geometry/support_pattern.hpp"

using namespace crawlsim;
using exact::FT;
using exact::Point;

namespace {
/// CGAL's own orientation predicate, an independent check of the project's geometry.
CGAL::Orientation cgal_orientation(const exact::Point& a, const exact::Point& b, const exact::Point& c) {
  using P = exact::Kernel::Point_2;
  return CGAL::orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(c.x(), c.y()));
}

ConvexRegion box(double x0, double y0, double x1, double y1) {
  return ConvexRegion::from_ccw_points({Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)});
}
}  // namespace

TEST_CASE("an inscribed disk has every vertex exactly inside the circle and most of its area", "[geometry]") {
  const Point centre(0.3, -0.2);
  const FT r2 = FT(0.25) * FT(0.25);
  for (int n : {12, 16, 32}) {
    const ConvexRegion d = inscribed_disk(centre, r2, n);
    REQUIRE(d.vertices().size() == static_cast<std::size_t>(n));
    for (const Point& v : d.vertices()) CHECK((v - centre).squared_length() <= r2);
    // vertices at (1 - 2^-18) of the radius (20-bit settled radius, then proven inside)
    const double shrink = (1.0 - std::ldexp(1.0, -18)) * (1.0 - std::ldexp(1.0, -18));
    CHECK(d.area() == Approx(inscribed_polygon_area_ratio(n) * 3.14159265358979323846 * 0.25 * 0.25 * shrink).epsilon(1e-6));
  }
  CHECK(inscribed_polygon_area_ratio(16) > 0.97);
  CHECK(inscribed_disk(centre, FT(-1), 16).empty());
}

TEST_CASE("clipping a unit square by a half-plane keeps the exact part", "[geometry]") {
  const ConvexRegion sq = box(0, 0, 1, 1);
  // keep x + y <= 1 : the line through (1,0) and (0,1), left side of (1,0)->(0,1)
  const ConvexRegion tri = sq.clipped(exact::Line(Point(1, 0), Point(0, 1)));
  CHECK(tri.area() == Approx(0.5));
  CHECK(tri.contains(Point(FT(1) / FT(2), FT(1) / FT(2))));
  CHECK_FALSE(tri.contains(Point(FT(1) / FT(2) + FT(1) / FT(1000000), FT(1) / FT(2))));
  CHECK(sq.intersected(box(0.5, 0.5, 2, 2)).area() == Approx(0.25));
  CHECK(sq.intersected(box(2, 2, 3, 3)).empty());
}

TEST_CASE("the lift wedge is exactly {P : c in triangle(P, a, b)} (brute force)", "[geometry]") {
  const Point a(-0.5, 0.55), b(0.5, -0.55), c(0.05, 0.1);
  const auto w = lift_wedge(c, a, b);
  REQUIRE(w);
  const ConvexRegion region = box(-3, -3, 3, 3).clipped(w->first).clipped(w->second);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  int in = 0;
  for (int i = 0; i < 4000; ++i) {
    const Point p(U(rng), U(rng));
    const auto o1 = cgal_orientation(p, a, c), o2 = cgal_orientation(a, b, c), o3 = cgal_orientation(b, p, c);
    const auto turn = cgal_orientation(p, a, b);
    const bool inside = turn != CGAL::COLLINEAR && o1 != -turn && o2 != -turn && o3 != -turn;
    CHECK(region.contains(p) == inside);
    in += inside;
  }
  CHECK(in > 100);
}

TEST_CASE("an eroded support pattern keeps the margin from every edge", "[geometry]") {
  const ConvexRegion sp = support_pattern<exact::FT>({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, 0.1);
  CHECK(sp.area() == Approx((1 - 2 * 0.1) * (1 - 2 * 0.1)).epsilon(1e-6));
  const ConvexRegion tri = support_pattern<exact::FT>({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, 0.05);
  for (const Point& v : tri.vertices()) {
    const Vec2 p = exact::to_double(v);
    CHECK(p.x() >= 0.05 - 1e-12);
    CHECK(p.y() >= 0.05 - 1e-12);
    CHECK((1 - p.x() - p.y()) / std::sqrt(2.0) >= 0.05 - 1e-12);
  }
}
