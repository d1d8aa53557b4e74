// SPDX-License-Identifier: MIT
#include "crawlsim/terrain/forbidden_cut.hpp"

#include <algorithm>

#include "crawlsim/geometry/exact.hpp"

namespace crawlsim {

namespace {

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

}  // namespace

template <class FT>
std::vector<BasicConvexRegion<FT>> cut_forbidden(const std::vector<BasicConvexRegion<FT>>& pieces, const Terrain& terrain,
                                                 double min_piece_area) {
  using Region = BasicConvexRegion<FT>;
  const double reach = terrain.clearance + 1e-6;
  const Vec2 pad(reach, reach);
  std::vector<Region> out;
  std::vector<std::vector<Vec2>> parts;
  for (const Region& piece : pieces) {
    const auto box = box_of(piece);
    parts.clear();
    terrain.parts_in_box(box.first - pad, box.second + pad, parts);
    std::vector<Region> work{piece}, next;
    for (const auto& part : parts) {
      Vec2 lo = part.front(), hi = lo;
      for (const Vec2& v : part) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      std::vector<BasicLine<FT>> outside;
      for (std::size_t k = 0; k < part.size(); ++k)
        outside.push_back(shifted_inward(opposite(BasicLine<FT>(point_of<FT>(part[k]), point_of<FT>(part[(k + 1) % part.size()]))),
                                         terrain.clearance));
      next.clear();
      for (const Region& r : work) {
        if (!overlap(box_of(r), lo - pad, hi + pad)) {
          next.push_back(r);
          continue;
        }
        Region rest = r;
        for (const BasicLine<FT>& l : outside) {
          Region o = rest.clipped(l);
          if (!o.empty() && !(o.measure() < FT(min_piece_area))) next.push_back(std::move(o));
          rest = rest.clipped(opposite(l));
          if (rest.empty()) break;
        }
      }
      std::swap(work, next);
      if (work.empty()) break;
    }
    for (Region& r : work) out.push_back(std::move(r));
  }
  return out;
}

template std::vector<BasicConvexRegion<exact::FT>> cut_forbidden(const std::vector<BasicConvexRegion<exact::FT>>&, const Terrain&,
                                                                 double);
template std::vector<BasicConvexRegion<filtered::FT>> cut_forbidden(const std::vector<BasicConvexRegion<filtered::FT>>&,
                                                                    const Terrain&, double);

}  // namespace crawlsim
