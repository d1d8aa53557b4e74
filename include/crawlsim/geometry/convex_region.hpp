// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "crawlsim/geometry/exact.hpp"

namespace crawlsim {

/// @brief A closed, bounded, convex polygon over exact rationals, stored as its vertices
/// (counter-clockwise) together with the supporting line of each edge.
///
/// Clipping keeps construction depth at one: a new vertex is always the intersection of two
/// stored lines, and lines come from input data (docs/model.md). A region of zero area is
/// empty: foothold areas are inner approximations, so dropping measure-zero sets is sound.
class ConvexRegion {
 public:
  ConvexRegion() = default;
  /// From the vertices of a convex polygon, counter-clockwise.
  static ConvexRegion from_ccw_points(const std::vector<exact::Point>& points);
  /// As from_ccw_points, for points known by construction to be a convex counter-clockwise
  /// polygon of positive area (no orientation check).
  static ConvexRegion from_convex_ccw_unchecked(const std::vector<exact::Point>& points);

  bool empty() const { return vertices_.size() < 3; }
  const std::vector<exact::Point>& vertices() const { return vertices_; }
  /// Edge i runs from vertex i to vertex i+1; its interior is on the line's positive (left) side.
  const std::vector<exact::Line>& edge_lines() const { return lines_; }

  /// The part on the closed positive (left) side of `keep_left`.
  ConvexRegion clipped(const exact::Line& keep_left) const;
  ConvexRegion intersected(const ConvexRegion& other) const;
  ConvexRegion translated(const exact::Vector& offset) const;
  /// Every edge moved inward by at least `margin` [m] (Minkowski erosion by a disk, inner side).
  ConvexRegion eroded(double margin) const;

  bool contains(const exact::Point& p) const;  ///< closed region, exact
  double area() const;                          ///< double, for reports and coverage checks
  Vec2 centroid() const;                        ///< double, vertex average

 private:
  std::vector<exact::Point> vertices_;
  std::vector<exact::Line> lines_;
};

/// Half-plane moved inward (towards its positive side) by at least `margin` [m].
exact::Line shifted_inward(const exact::Line& line, double margin);

}  // namespace crawlsim
