// SPDX-License-Identifier: MIT
#include "crawlsim/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <list>
#include <stdexcept>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include "crawlsim/core/counter_random.hpp"

namespace crawlsim {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>, CGAL::No_constraint_intersection_tag>;

std::vector<P2> points(const std::vector<Vec2>& ring) {
  std::vector<P2> out;
  for (const Vec2& v : ring) out.emplace_back(v.x(), v.y());
  return out;
}

bool convex_ccw(const std::vector<Vec2>& ring) {
  const auto p = points(ring);
  return CGAL::is_convex_2(p.begin(), p.end(), K()) && CGAL::orientation_2(p.begin(), p.end(), K()) == CGAL::COUNTERCLOCKWISE;
}

/// Nesting level of every finite face: 0 outside all boundaries, +1 across each constrained edge.
void mark_nesting(Cdt& cdt) {
  std::list<std::pair<Cdt::Face_handle, int>> todo{{cdt.infinite_face(), 0}};
  while (!todo.empty()) {
    auto [start, level] = todo.front();
    todo.pop_front();
    if (start->info().nesting != -1) continue;
    std::list<Cdt::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i})) {
          todo.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
  }
}

std::vector<std::vector<Vec2>> convex_parts(const ZonePolygon& z) {
  if (z.holes_W.empty() && convex_ccw(z.outer_W)) return {z.outer_W};
  Cdt cdt;
  auto constrain = [&](const std::vector<Vec2>& ring) {
    const auto p = points(ring);
    cdt.insert_constraint(p.begin(), p.end(), true);
  };
  constrain(z.outer_W);
  for (const auto& h : z.holes_W) constrain(h);
  mark_nesting(cdt);
  std::vector<std::vector<Vec2>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    std::vector<Vec2> tri;
    for (int i = 0; i < 3; ++i) tri.emplace_back(f->vertex(i)->point().x(), f->vertex(i)->point().y());
    out.push_back(tri);
  }
  return out;
}

long floor_index(double x, double size) { return static_cast<long>(std::floor(x / size)); }

/// A cell counts as meeting a window when it overlaps it by more than this fraction of its edge.
constexpr double kCellOverlapTolerance = 1e-9;
/// The zone index has about √zones buckets per axis, at most this many.
constexpr long kMaxBucketsPerAxis = 1024;
/// Smallest bucket edge [m] (zones all on one line still get a grid).
constexpr double kMinBucketEdge = 1e-6;
/// A zone meeting more buckets than this is kept in one list tested for every point instead.
constexpr long kMaxBucketsPerZone = 64;

}  // namespace

bool CellField::forbidden_cell(long i, long j) const {
  const double x0 = static_cast<double>(i) * size, x1 = static_cast<double>(i + 1) * size;
  const double y0 = static_cast<double>(j) * size, y1 = static_cast<double>(j + 1) * size;
  if (x1 >= clear_W[0].x() && x0 <= clear_W[1].x() && y1 >= clear_W[0].y() && y0 <= clear_W[1].y()) return false;
  const std::uint64_t key = mix64(mix64(seed ^ 0x7465727261696eULL) + kSplitMixGamma * static_cast<std::uint64_t>(i)) ^
                            mix64(kSplitMixGamma * (static_cast<std::uint64_t>(j) + 0x51ed27ULL));
  return unit_double(mix64(key)) < density;
}

std::string Terrain::zone_problem(const ZonePolygon& z) {
  auto ring_problem = [](const std::vector<Vec2>& ring) -> std::string {
    if (ring.size() < 3) return "fewer than 3 vertices";
    const auto p = points(ring);
    if (!CGAL::is_simple_2(p.begin(), p.end(), K())) return "not a simple polygon (edges cross or vertices repeat)";
    if (CGAL::orientation_2(p.begin(), p.end(), K()) == CGAL::COLLINEAR) return "zero area";
    return "";
  };
  if (auto e = ring_problem(z.outer_W); !e.empty()) return "outer: " + e;
  const auto outer = points(z.outer_W);
  auto edges_cross = [](const std::vector<P2>& a, const std::vector<P2>& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        if (CGAL::do_intersect(K::Segment_2(a[i], a[(i + 1) % a.size()]), K::Segment_2(b[j], b[(j + 1) % b.size()]))) return true;
    return false;
  };
  std::vector<std::vector<P2>> holes;
  for (std::size_t h = 0; h < z.holes_W.size(); ++h) {
    const std::string where = "holes/" + std::to_string(h) + ": ";
    if (auto e = ring_problem(z.holes_W[h]); !e.empty()) return where + e;
    const auto hole = points(z.holes_W[h]);
    for (const P2& v : hole)
      if (CGAL::bounded_side_2(outer.begin(), outer.end(), v, K()) != CGAL::ON_BOUNDED_SIDE)
        return where + "not strictly inside the outer boundary";
    if (edges_cross(hole, outer)) return where + "crosses the outer boundary";
    for (std::size_t g = 0; g < holes.size(); ++g)
      if (edges_cross(hole, holes[g]) || CGAL::bounded_side_2(holes[g].begin(), holes[g].end(), hole[0], K()) != CGAL::ON_UNBOUNDED_SIDE ||
          CGAL::bounded_side_2(hole.begin(), hole.end(), holes[g][0], K()) != CGAL::ON_UNBOUNDED_SIDE)
        return where + "meets hole " + std::to_string(g);
    holes.push_back(hole);
  }
  return "";
}

void Terrain::decompose() {
  build_index();
  parts_.clear();
  for (const ZonePolygon& z : zones)
    for (auto& v : convex_parts(z)) {
      Part p{std::move(v), Vec2(0, 0), Vec2(0, 0)};
      p.lo_W = p.hi_W = p.vertices_W.front();
      for (const Vec2& q : p.vertices_W) {
        p.lo_W = p.lo_W.cwiseMin(q);
        p.hi_W = p.hi_W.cwiseMax(q);
      }
      parts_.push_back(std::move(p));
    }
}

bool Terrain::in_zone(std::size_t zi, const Vec2& p_W) const {
  const ZonePolygon& z = zones[zi];
  const P2 p(p_W.x(), p_W.y());
  const auto outer = points(z.outer_W);
  if (CGAL::bounded_side_2(outer.begin(), outer.end(), p, K()) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const auto& h : z.holes_W) {
    const auto hole = points(h);
    if (CGAL::bounded_side_2(hole.begin(), hole.end(), p, K()) == CGAL::ON_BOUNDED_SIDE) return false;
  }
  return true;
}

std::pair<long, long> Terrain::ZoneIndex::bucket_of(const Vec2& p_W) const {
  const auto axis = [](double x, double lo, double edge, long n) {
    const double k = std::floor((x - lo) / edge);
    return k < 0.0 ? 0L : k >= static_cast<double>(n) ? n - 1 : static_cast<long>(k);
  };
  return {axis(p_W.x(), lo_W.x(), bucket.x(), nx), axis(p_W.y(), lo_W.y(), bucket.y(), ny)};
}

void Terrain::build_index() {
  index_ = ZoneIndex{};
  if (zones.empty()) return;
  ZoneIndex& ix = index_;
  for (const ZonePolygon& z : zones) {
    std::array<Vec2, 2> box{z.outer_W.front(), z.outer_W.front()};
    for (const Vec2& v : z.outer_W) {
      box[0] = box[0].cwiseMin(v);
      box[1] = box[1].cwiseMax(v);
    }
    ix.boxes_W.push_back(box);
  }
  Vec2 lo = ix.boxes_W.front()[0], hi = ix.boxes_W.front()[1];
  for (const auto& b : ix.boxes_W) {
    lo = lo.cwiseMin(b[0]);
    hi = hi.cwiseMax(b[1]);
  }
  const long per_axis = std::max(1L, std::min(kMaxBucketsPerAxis, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(zones.size()))))));
  ix.lo_W = lo;
  ix.nx = ix.ny = per_axis;
  ix.bucket = ((hi - lo) / static_cast<double>(per_axis)).cwiseMax(Vec2(kMinBucketEdge, kMinBucketEdge));
  ix.buckets.assign(static_cast<std::size_t>(ix.nx * ix.ny), {});
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const auto [i0, j0] = ix.bucket_of(ix.boxes_W[z][0]);
    const auto [i1, j1] = ix.bucket_of(ix.boxes_W[z][1]);
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > kMaxBucketsPerZone) {
      ix.large.push_back(static_cast<int>(z));
      continue;
    }
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) ix.buckets[static_cast<std::size_t>(j * ix.nx + i)].push_back(static_cast<int>(z));
  }
  ix.zone_count = zones.size();
}

bool Terrain::forbidden(const Vec2& p_W) const {
  if (index_.zone_count == zones.size() && !zones.empty()) {
    const auto [i, j] = index_.bucket_of(p_W);
    const auto hit = [&](int z) {
      const auto& box = index_.boxes_W[static_cast<std::size_t>(z)];
      const bool in_box = p_W.x() >= box[0].x() && p_W.x() <= box[1].x() && p_W.y() >= box[0].y() && p_W.y() <= box[1].y();
      return in_box && in_zone(static_cast<std::size_t>(z), p_W);
    };
    const auto& bucket = index_.buckets[static_cast<std::size_t>(j * index_.nx + i)];
    if (std::any_of(bucket.begin(), bucket.end(), hit) || std::any_of(index_.large.begin(), index_.large.end(), hit)) return true;
  } else {
    for (std::size_t z = 0; z < zones.size(); ++z)
      if (in_zone(z, p_W)) return true;
  }
  if (cells) {
    const long i = floor_index(p_W.x(), cells->size), j = floor_index(p_W.y(), cells->size);
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = j - 1; b <= j + 1; ++b) {
        const double s = cells->size;
        if (p_W.x() >= static_cast<double>(a) * s && p_W.x() <= static_cast<double>(a + 1) * s &&
            p_W.y() >= static_cast<double>(b) * s && p_W.y() <= static_cast<double>(b + 1) * s && cells->forbidden_cell(a, b))
          return true;
      }
  }
  return false;
}

void Terrain::parts_in_box(const Vec2& lo_W, const Vec2& hi_W, std::vector<ForbiddenPart>& out) const {
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Part& p = parts_[k];
    if (!(p.hi_W.x() >= lo_W.x() && p.lo_W.x() <= hi_W.x() && p.hi_W.y() >= lo_W.y() && p.lo_W.y() <= hi_W.y())) continue;
    ForbiddenPart f{p.vertices_W, {}, false};
    for (std::size_t e = 0; e < p.vertices_W.size(); ++e)
      f.edge_keys.push_back(-1 - static_cast<std::int64_t>(k * 64 + e));  // polygon edges: negative keys, one per edge
    out.push_back(std::move(f));
  }
  if (!cells) return;
  const double s = cells->size;
  const long i0 = floor_index(lo_W.x(), s) - 1, i1 = floor_index(hi_W.x(), s) + 1;
  const long j0 = floor_index(lo_W.y(), s) - 1, j1 = floor_index(hi_W.y(), s) + 1;
  if ((i1 - i0 + 1) * (j1 - j0 + 1) > 4000000) throw std::runtime_error("terrain: a foothold box spans more than 4e6 cells");
  for (long i = i0; i <= i1; ++i)
    for (long j = j0; j <= j1; ++j)
      if (cells->forbidden_cell(i, j)) {
        const double x0 = static_cast<double>(i) * s, x1 = static_cast<double>(i + 1) * s;
        const double y0 = static_cast<double>(j) * s, y1 = static_cast<double>(j + 1) * s;
        // key = (boundary index, axis, outward direction), non-negative: cells in one column share x-lines.
        const auto key = [](long boundary, int axis, int outward) {
          return (static_cast<std::int64_t>(boundary) + (std::int64_t{1} << 40)) * 4 + axis * 2 + outward;
        };
        out.push_back({{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)},
                       {key(j, 1, 0), key(i + 1, 0, 1), key(j + 1, 1, 1), key(i, 0, 0)},
                       true});
      }
}

std::pair<long, long> Terrain::cell_count(const Vec2& lo_W, const Vec2& hi_W) const {
  if (!cells) return {0, 0};
  const double s = cells->size, tol = kCellOverlapTolerance * s;
  const auto meets = [&](long k, double lo, double hi) {
    return static_cast<double>(k + 1) * s > lo + tol && static_cast<double>(k) * s < hi - tol;
  };
  long forbidden = 0, all = 0;
  for (long i = floor_index(lo_W.x(), s) - 1; static_cast<double>(i) * s < hi_W.x(); ++i) {
    if (!meets(i, lo_W.x(), hi_W.x())) continue;
    for (long j = floor_index(lo_W.y(), s) - 1; static_cast<double>(j) * s < hi_W.y(); ++j) {
      if (!meets(j, lo_W.y(), hi_W.y())) continue;
      ++all;
      forbidden += cells->forbidden_cell(i, j);
    }
  }
  return {forbidden, all};
}

}  // namespace crawlsim
