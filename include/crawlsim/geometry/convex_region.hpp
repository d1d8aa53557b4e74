// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "crawlsim/geometry/exact.hpp"

namespace crawlsim {

/// @brief A closed, bounded, convex polygon over the number type FT (exact rationals or
/// certified intervals, geometry/exact.hpp), stored as its vertices (counter-clockwise)
/// together with the supporting line of each edge.
///
/// Clipping keeps construction depth at one: a new vertex is always the intersection of two
/// stored lines, and lines come from input data (docs/model.md). A region of zero area is
/// empty: foothold areas are inner approximations, so dropping measure-zero sets is sound.
template <class FT>
class BasicConvexRegion {
 public:
  using Point = BasicPoint<FT>;
  using Vector = BasicVector<FT>;
  using Line = BasicLine<FT>;
  /// Vertex and line storage without a heap allocation for up to 12 edges (most pieces).
  using Vertices = boost::container::small_vector<Point, 12>;
  using Lines = boost::container::small_vector<Line, 12>;

  BasicConvexRegion() = default;
  /// From the vertices of a convex polygon, counter-clockwise.
  static BasicConvexRegion from_ccw_points(const std::vector<Point>& points);
  /// As from_ccw_points, for points known by construction to be a convex counter-clockwise
  /// polygon of positive area (no orientation check).
  static BasicConvexRegion from_convex_ccw_unchecked(const std::vector<Point>& points);

  /// The polygon whose edge i lies on lines[i] (counter-clockwise order of a convex polygon's
  /// edges, each moved parallel to itself), when every edge keeps a positive length; nothing
  /// when one vanishes or cannot be decided (then clip instead). No vertex is tested against a
  /// line it was built from, so coinciding or nearly parallel translates stay decidable.
  static std::optional<BasicConvexRegion> from_edge_lines(const std::vector<Line>& lines);

  bool empty() const { return vertices_.size() < 3; }
  const Vertices& vertices() const { return vertices_; }
  /// Edge i runs from vertex i to vertex i+1; its interior is on the line's positive (left) side.
  const Lines& edge_lines() const { return lines_; }

  /// The part on the closed positive (left) side of `keep_left`.
  BasicConvexRegion clipped(const Line& keep_left) const;
  BasicConvexRegion intersected(const BasicConvexRegion& other) const;
  BasicConvexRegion translated(const Vector& offset) const;
  /// Every edge moved inward by at least `margin` [m] (Minkowski erosion by a disk, inner side).
  BasicConvexRegion eroded(double margin) const;

  bool contains(const Point& p) const;  ///< closed region
  FT measure() const;                   ///< area [m²], in FT (for decisions)
  Point vertex_mean() const;            ///< average of the vertices, in FT
  double area() const;                  ///< settled area, for reports and coverage checks
  Vec2 centroid() const;                ///< settled vertex average

 private:
  Vertices vertices_;
  Lines lines_;
};

using ConvexRegion = BasicConvexRegion<exact::FT>;

/// Half-plane moved inward (towards its positive side) by at least `margin` [m]: by margin
/// times an upper bound of |(a, b)| from 20-bit settled coefficients.
template <class FT>
BasicLine<FT> shifted_inward(const BasicLine<FT>& line, double margin);

}  // namespace crawlsim
