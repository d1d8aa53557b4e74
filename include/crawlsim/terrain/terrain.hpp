// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief A forbidden zone given as a polygon in the world frame W [m]: a simple outer boundary
/// (convex or not) and simple holes inside it (allowed ground within the zone). Closed: its
/// boundary is forbidden too.
struct ZonePolygon {
  std::vector<Vec2> outer_W;
  std::vector<std::vector<Vec2>> holes_W;
};

/// @brief Random forbidden cells (docs/model.md, "Terrain"): the square cell
/// [i·size, (i+1)·size] × [j·size, (j+1)·size] is forbidden when the counter-based random number
/// of (seed, i, j) is below `density`, unless it meets the `clear` box (the start area).
/// Defined on the whole plane, so a terrain never ends; `crawlsim terrain` writes a window of it.
struct CellField {
  double size = 0.1;      ///< cell edge [m]
  double density = 0.0;   ///< probability that a cell is forbidden (0 ... 0.9)
  std::uint64_t seed = 0;
  std::array<Vec2, 2> clear_W{Vec2(0, 0), Vec2(0, 0)};  ///< min and max corner of the kept-free box

  bool forbidden_cell(long i, long j) const;
};

/// @brief One closed convex part of the forbidden ground, counter-clockwise in W. A cell's edges
/// are axis-parallel lines given exactly (`axis_aligned`), and every edge has a key naming its
/// supporting line: two parts whose edges share a key share that line exactly (cells in one
/// column), which lets the cut skip a test that could only tie.
struct ForbiddenPart {
  std::vector<Vec2> vertices_W;
  std::vector<std::int64_t> edge_keys;
  bool axis_aligned = false;
};

/// @brief The ground the robot walks on: everything is allowed except the forbidden zones
/// (polygons and/or random cells). The gait generator removes them from its foothold areas,
/// keeping `clearance` [m] from every zone (docs/model.md, "Terrain").
class Terrain {
 public:
  std::string name;
  std::vector<ZonePolygon> zones;
  std::optional<CellField> cells;
  double clearance = 1e-3;  ///< footholds stay at least this far from forbidden ground [m]

  bool empty() const { return zones.empty() && !cells; }
  /// Exact test "p lies in a closed forbidden zone" (polygons by CGAL's exact bounded_side on
  /// the outer boundary and the holes; cells by comparisons of doubles).
  bool forbidden(const Vec2& p_W) const;
  /// Closed convex parts (counter-clockwise vertices, W) whose union is the forbidden set
  /// within the box [lo, hi]: every forbidden point of the box is in one of them.
  void parts_in_box(const Vec2& lo_W, const Vec2& hi_W, std::vector<ForbiddenPart>& out) const;
  /// The number of forbidden cells and of all cells that overlap the box (the cells a drawing of
  /// the box shows, partly or wholly; reports).
  std::pair<long, long> cell_count(const Vec2& lo_W, const Vec2& hi_W) const;

  /// Why a zone cannot be used (empty when it can): a ring with fewer than 3 vertices, not
  /// simple or of zero area; a hole not strictly inside the outer boundary or meeting another.
  static std::string zone_problem(const ZonePolygon& zone);
  /// Prepares the convex decomposition of the polygon zones (CGAL constrained triangulation
  /// for non-convex zones and zones with holes) and the zones' bucket index that forbidden()
  /// uses (without it, forbidden() tests every zone). Called by the readers.
  void decompose();

 private:
  struct Part {
    std::vector<Vec2> vertices_W;
    Vec2 lo_W, hi_W;  ///< bounding box
  };
  /// @brief Grid buckets over the zones' bounding boxes: bucket (i, j) lists the zones whose box
  /// meets it, so a point is tested against the zones of its bucket only (same answers).
  struct ZoneIndex {
    std::size_t zone_count = 0;  ///< zones indexed (0: none; forbidden() then tests all zones)
    Vec2 lo_W{0, 0};
    Vec2 bucket{1, 1};  ///< bucket edges [m]
    long nx = 0, ny = 0;
    std::vector<std::array<Vec2, 2>> boxes_W;  ///< per zone: min and max corner
    std::vector<std::vector<int>> buckets;     ///< row-major, nx × ny
    std::vector<int> large;                    ///< zones meeting too many buckets: tested for every point
    /// The bucket (i, j) of a point, clamped to the grid (monotone in each coordinate).
    std::pair<long, long> bucket_of(const Vec2& p_W) const;
  };
  bool in_zone(std::size_t z, const Vec2& p_W) const;
  void build_index();
  std::vector<Part> parts_;
  ZoneIndex index_;
};

}  // namespace crawlsim
