// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief A leg's reachable area (paper Sec. 2, Fig. 2a/5): the convex set of foot positions in
/// the x–y plane of the body frame B reachable at walking height, as a counter-clockwise
/// polygon [m]. Convexity is required by the foothold search (docs/model.md): for a convex
/// area moving on a straight line, "in reach over [s1, s2]" is the intersection of two translates.
class ReachableArea {
 public:
  ReachableArea() = default;
  /// `vertices_B` must be a simple convex polygon of positive area; clockwise input is reversed.
  explicit ReachableArea(std::vector<Vec2> vertices_B);

  const std::vector<Vec2>& vertices_B() const { return vertices_B_; }
  Vec2 centroid_B() const;
  double area() const;
  /// Width of the area's projection on the unit direction `dir_B` [m] (l_step of eq. 2–5).
  double extent_along(const Vec2& dir_B) const;
  /// Largest and smallest projection of a vertex on `dir_B` [m].
  double max_along(const Vec2& dir_B) const;
  double min_along(const Vec2& dir_B) const;
  /// Exact containment (closed) of a body-frame point: a double filter decides when the point
  /// is more than 1e-12 m from the boundary, exact rational arithmetic otherwise.
  bool contains_B(const Vec2& p_B) const;
  /// Signed distance to the boundary, positive inside (double).
  double inner_distance_B(const Vec2& p_B) const;

 private:
  std::vector<Vec2> vertices_B_;
};

}  // namespace crawlsim
