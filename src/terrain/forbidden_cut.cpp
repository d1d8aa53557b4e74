// SPDX-License-Identifier: MIT
#include "crawlsim/terrain/forbidden_cut.hpp"

#include <algorithm>
#include <cstdint>

#include "crawlsim/geometry/exact.hpp"

namespace crawlsim {

namespace {
/// Zones are looked up this far [m] beyond the clearance, so that one at exactly the clearance
/// is found despite rounding.
constexpr double kZoneLookupSlack = 1e-6;

double approx(const exact::FT& x) { return exact::to_double(x); }
double approx(const filtered::FT& x) { return x.mid(); }

template <class FT>
std::pair<Vec2, Vec2> box_of(const BasicConvexRegion<FT>& r) {
  Vec2 lo(approx(r.vertices().front().x()), approx(r.vertices().front().y())), hi = lo;
  for (const auto& v : r.vertices()) {
    const Vec2 p(approx(v.x()), approx(v.y()));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

template <class FT>
BasicLine<FT> opposite(const BasicLine<FT>& l) {
  return BasicLine<FT>(-l.a(), -l.b(), -l.c());
}

bool overlap(const std::pair<Vec2, Vec2>& a, const Vec2& lo, const Vec2& hi) {
  return a.second.x() >= lo.x() && a.first.x() <= hi.x() && a.second.y() >= lo.y() && a.first.y() <= hi.y();
}

/// The half-planes outside part `p` dilated by ε (positive side = outside), one per edge.
template <class FT>
std::vector<BasicLine<FT>> outside_lines(const ForbiddenPart& p, double clearance) {
  std::vector<BasicLine<FT>> out;
  const std::size_t n = p.vertices_W.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = p.vertices_W[k];
    const Vec2& b = p.vertices_W[(k + 1) % n];
    BasicLine<FT> inside;
    if (p.axis_aligned && a.y() == b.y()) inside = BasicLine<FT>(FT(0), FT(a.x() < b.x() ? 1 : -1), FT(a.x() < b.x() ? -a.y() : a.y()));
    else if (p.axis_aligned) inside = BasicLine<FT>(FT(a.y() < b.y() ? -1 : 1), FT(0), FT(a.y() < b.y() ? a.x() : -a.x()));
    else inside = BasicLine<FT>(point_of<FT>(a), point_of<FT>(b));
    out.push_back(shifted_inward(opposite(inside), clearance));
  }
  return out;
}

/// A piece, its bounding box (approximate) and the part edges it was cut by: key and whether it
/// lies outside (true) or inside.
template <class FT>
struct Cutting {
  BasicConvexRegion<FT> region;
  std::vector<std::pair<std::int64_t, bool>> sides;
  std::pair<Vec2, Vec2> box;

  const std::pair<std::int64_t, bool>* side_of(std::int64_t key) const {
    for (const auto& s : sides)
      if (s.first == key) return &s;
    return nullptr;
  }
};

}  // namespace

template <class FT>
std::vector<BasicConvexRegion<FT>> cut_forbidden(const std::vector<BasicConvexRegion<FT>>& pieces, const Terrain& terrain,
                                                 double min_piece_area) {
  const double reach = terrain.clearance + kZoneLookupSlack;
  const Vec2 pad(reach, reach);
  std::vector<BasicConvexRegion<FT>> out;
  std::vector<ForbiddenPart> parts;
  for (const auto& piece : pieces) {
    const auto box = box_of(piece);
    parts.clear();
    terrain.parts_in_box(box.first - pad, box.second + pad, parts);
    std::vector<Cutting<FT>> work{{piece, {}, box}}, next;
    for (const ForbiddenPart& part : parts) {
      Vec2 lo = part.vertices_W.front(), hi = lo;
      for (const Vec2& v : part.vertices_W) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const auto outside = outside_lines<FT>(part, terrain.clearance);
      next.clear();
      for (Cutting<FT>& w : work) {
        if (!overlap(w.box, lo - pad, hi + pad)) {
          next.push_back(std::move(w));
          continue;
        }
        Cutting<FT> rest = std::move(w);
        for (std::size_t k = 0; k < outside.size() && !rest.region.empty(); ++k) {
          const std::int64_t key = part.edge_keys[k];
          if (const auto* known = rest.side_of(key)) {
            if (known->second) {
              rest.box = box_of(rest.region);
              next.push_back(std::move(rest));
              break;
            }
            continue;
          }
          Cutting<FT> o{rest.region.clipped(outside[k]), rest.sides, {}};
          if (!o.region.empty() && !(o.region.measure() < FT(min_piece_area))) {
            o.sides.emplace_back(key, true);
            o.box = box_of(o.region);
            next.push_back(std::move(o));
          }
          rest.region = rest.region.clipped(opposite(outside[k]));
          rest.sides.emplace_back(key, false);
        }
      }
      std::swap(work, next);
      if (work.empty()) break;
    }
    for (Cutting<FT>& w : work) out.push_back(std::move(w.region));
  }
  return out;
}

template std::vector<BasicConvexRegion<exact::FT>> cut_forbidden(const std::vector<BasicConvexRegion<exact::FT>>&, const Terrain&,
                                                                 double);
template std::vector<BasicConvexRegion<filtered::FT>> cut_forbidden(const std::vector<BasicConvexRegion<filtered::FT>>&,
                                                                    const Terrain&, double);

}  // namespace crawlsim
