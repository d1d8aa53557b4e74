// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/convex_region.hpp"

#include <cmath>

namespace crawlsim {

namespace {
/// An inward shift of an edge is rounded up by this relative amount, so an erosion never erodes
/// less than asked.
constexpr double kShiftRoundUp = 1e-9;
}  // namespace

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::from_ccw_points(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  if (n < 3) return BasicConvexRegion();
  FT twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = points[i];
    const Point& b = points[(i + 1) % n];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (!(twice_area > 0)) return BasicConvexRegion();
  return from_convex_ccw_unchecked(points);
}

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::from_convex_ccw_unchecked(const std::vector<Point>& points) {
  BasicConvexRegion r;
  const std::size_t n = points.size();
  if (n < 3) return r;
  r.vertices_.assign(points.begin(), points.end());
  r.lines_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) r.lines_.emplace_back(points[i], points[(i + 1) % n]);
  return r;
}

template <class FT>
std::optional<BasicConvexRegion<FT>> BasicConvexRegion<FT>::from_edge_lines(const std::vector<Line>& lines) {
  const std::size_t n = lines.size();
  if (n < 3) return std::nullopt;
  try {
    for (std::size_t i = 0; i < n; ++i) {
      const Line& p = lines[(i + n - 1) % n];
      const Line& q = lines[i];
      if (!(p.a() * q.b() - q.a() * p.b() > 0)) return std::nullopt;
    }
    BasicConvexRegion r;
    r.lines_.assign(lines.begin(), lines.end());
    r.vertices_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) r.vertices_.push_back(intersect(lines[(i + n - 1) % n], lines[i]));
    for (std::size_t i = 0; i < n; ++i) {
      const Vector along(lines[i].b(), -lines[i].a());
      if (!((r.vertices_[(i + 1) % n] - r.vertices_[i]) * along > 0)) return std::nullopt;
    }
    return r;
  } catch (const UncertainDecision&) {
    return std::nullopt;
  }
}

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::clipped(const Line& keep) const {
  if (empty()) return *this;
  const std::size_t n = vertices_.size();
  boost::container::small_vector<int, 16> side(n);
  bool all_in = true, all_out = true;
  for (std::size_t i = 0; i < n; ++i) {
    side[i] = keep.side(vertices_[i]);
    all_in = all_in && side[i] >= 0;
    all_out = all_out && side[i] <= 0;
  }
  if (all_in) return *this;
  if (all_out) return BasicConvexRegion();
  BasicConvexRegion out;
  out.vertices_.reserve(n + 1);
  out.lines_.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (side[i] >= 0) {
      out.vertices_.push_back(vertices_[i]);
      if (side[j] < 0 && side[i] > 0) {
        out.lines_.push_back(lines_[i]);
        out.vertices_.push_back(intersect(lines_[i], keep));
        out.lines_.push_back(keep);
      } else if (side[j] < 0) {
        out.lines_.push_back(keep);
      } else {
        out.lines_.push_back(lines_[i]);
      }
    } else if (side[j] > 0) {
      out.vertices_.push_back(intersect(lines_[i], keep));
      out.lines_.push_back(lines_[i]);
    }
  }
  if (out.vertices_.size() < 3) return BasicConvexRegion();
  return out;
}

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::intersected(const BasicConvexRegion& other) const {
  BasicConvexRegion r = *this;
  for (const Line& l : other.lines_) {
    if (r.empty()) break;
    r = r.clipped(l);
  }
  return r;
}

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::translated(const Vector& d) const {
  BasicConvexRegion r;
  r.vertices_.reserve(vertices_.size());
  r.lines_.reserve(lines_.size());
  for (const Point& p : vertices_) r.vertices_.push_back(p + d);
  for (const Line& l : lines_) r.lines_.emplace_back(l.a(), l.b(), l.c() - l.a() * d.x() - l.b() * d.y());
  return r;
}

template <class FT>
BasicLine<FT> shifted_inward(const BasicLine<FT>& l, double margin) {
  if (margin <= 0.0) return l;
  const auto above = [](double v) { return std::abs(v) * (1.0 + 0x1p-19) + 0x1p-40; };  // |x| ≤ this
  const double norm = std::hypot(above(settle(l.a(), 20)), above(settle(l.b(), 20)));
  const FT shift = upper_bound<FT>(norm * margin, kShiftRoundUp);
  return BasicLine<FT>(l.a(), l.b(), l.c() - shift);
}

template <class FT>
BasicConvexRegion<FT> BasicConvexRegion<FT>::eroded(double margin) const {
  if (margin <= 0.0 || empty()) return *this;
  BasicConvexRegion r = *this;
  for (const Line& l : lines_) {
    if (r.empty()) break;
    r = r.clipped(shifted_inward(l, margin));
  }
  return r;
}

template <class FT>
bool BasicConvexRegion<FT>::contains(const Point& p) const {
  if (empty()) return false;
  for (const Line& l : lines_)
    if (l.side(p) < 0) return false;
  return true;
}

template <class FT>
FT BasicConvexRegion<FT>::measure() const {
  FT a = 0;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = vertices_[i];
    const Point& q = vertices_[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / FT(2);
}

template <class FT>
typename BasicConvexRegion<FT>::Point BasicConvexRegion<FT>::vertex_mean() const {
  FT x = 0, y = 0;
  for (const Point& p : vertices_) {
    x += p.x();
    y += p.y();
  }
  if (vertices_.empty()) return Point(x, y);
  const FT n(static_cast<int>(vertices_.size()));
  return Point(x / n, y / n);
}

template <class FT>
double BasicConvexRegion<FT>::area() const {
  return empty() ? 0.0 : settle(measure());
}

template <class FT>
Vec2 BasicConvexRegion<FT>::centroid() const {
  return settle(vertex_mean());
}

template class BasicConvexRegion<exact::FT>;
template class BasicConvexRegion<filtered::FT>;
template BasicLine<exact::FT> shifted_inward(const BasicLine<exact::FT>&, double);
template BasicLine<filtered::FT> shifted_inward(const BasicLine<filtered::FT>&, double);

}  // namespace crawlsim
