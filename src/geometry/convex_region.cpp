// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/convex_region.hpp"

#include <cmath>

namespace crawlsim {

using exact::FT;
using exact::Line;
using exact::Point;

ConvexRegion ConvexRegion::from_ccw_points(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  if (n < 3) return ConvexRegion();
  FT twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = points[i];
    const Point& b = points[(i + 1) % n];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (!(twice_area > 0)) return ConvexRegion();
  return from_convex_ccw_unchecked(points);
}

ConvexRegion ConvexRegion::from_convex_ccw_unchecked(const std::vector<Point>& points) {
  ConvexRegion r;
  const std::size_t n = points.size();
  if (n < 3) return r;
  r.vertices_ = points;
  r.lines_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) r.lines_.emplace_back(points[i], points[(i + 1) % n]);
  return r;
}

ConvexRegion ConvexRegion::clipped(const Line& keep) const {
  if (empty()) return *this;
  const std::size_t n = vertices_.size();
  std::vector<CGAL::Oriented_side> side(n);
  bool all_in = true, all_out = true;
  for (std::size_t i = 0; i < n; ++i) {
    side[i] = keep.oriented_side(vertices_[i]);
    all_in = all_in && side[i] != CGAL::ON_NEGATIVE_SIDE;
    all_out = all_out && side[i] != CGAL::ON_POSITIVE_SIDE;
  }
  if (all_in) return *this;
  if (all_out) return ConvexRegion();
  ConvexRegion out;
  out.vertices_.reserve(n + 1);
  out.lines_.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const bool in_i = side[i] != CGAL::ON_NEGATIVE_SIDE;
    if (in_i) {
      out.vertices_.push_back(vertices_[i]);
      if (side[j] == CGAL::ON_NEGATIVE_SIDE && side[i] == CGAL::ON_POSITIVE_SIDE) {
        out.lines_.push_back(lines_[i]);
        out.vertices_.push_back(exact::intersect(lines_[i], keep));
        out.lines_.push_back(keep);
      } else if (side[j] == CGAL::ON_NEGATIVE_SIDE) {
        out.lines_.push_back(keep);
      } else {
        out.lines_.push_back(lines_[i]);
      }
    } else if (side[j] == CGAL::ON_POSITIVE_SIDE) {
      out.vertices_.push_back(exact::intersect(lines_[i], keep));
      out.lines_.push_back(lines_[i]);
    }
  }
  if (out.vertices_.size() < 3) return ConvexRegion();
  return out;
}

ConvexRegion ConvexRegion::intersected(const ConvexRegion& other) const {
  ConvexRegion r = *this;
  for (const Line& l : other.lines_) {
    if (r.empty()) break;
    r = r.clipped(l);
  }
  return r;
}

ConvexRegion ConvexRegion::translated(const exact::Vector& d) const {
  ConvexRegion r;
  r.vertices_.reserve(vertices_.size());
  r.lines_.reserve(lines_.size());
  for (const Point& p : vertices_) r.vertices_.push_back(p + d);
  for (const Line& l : lines_) r.lines_.emplace_back(l.a(), l.b(), l.c() - l.a() * d.x() - l.b() * d.y());
  return r;
}

Line shifted_inward(const Line& l, double margin) {
  if (margin <= 0.0) return l;
  const double norm = std::hypot(exact::to_double(l.a()), exact::to_double(l.b()));
  const FT shift = exact::upper_bound(norm * margin, 1e-9);
  return Line(l.a(), l.b(), l.c() - shift);
}

ConvexRegion ConvexRegion::eroded(double margin) const {
  if (margin <= 0.0 || empty()) return *this;
  ConvexRegion r = *this;
  for (const Line& l : lines_) {
    if (r.empty()) break;
    r = r.clipped(shifted_inward(l, margin));
  }
  return r;
}

bool ConvexRegion::contains(const Point& p) const {
  if (empty()) return false;
  for (const Line& l : lines_)
    if (l.oriented_side(p) == CGAL::ON_NEGATIVE_SIDE) return false;
  return true;
}

double ConvexRegion::area() const {
  double a = 0.0;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = exact::to_double(vertices_[i]);
    const Vec2 q = exact::to_double(vertices_[(i + 1) % n]);
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

Vec2 ConvexRegion::centroid() const {
  Vec2 c(0.0, 0.0);
  for (const Point& p : vertices_) c += exact::to_double(p);
  return vertices_.empty() ? c : Vec2(c / static_cast<double>(vertices_.size()));
}

}  // namespace crawlsim
