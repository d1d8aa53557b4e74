// SPDX-License-Identifier: MIT
#include "crawlsim/gait/foothold_selector.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace crawlsim {

namespace {

template <class FT>
struct Candidate {
  using Point = BasicPoint<FT>;
  Point p;
  FT km;
  std::size_t piece;
};

template <class FT>
bool lex_less(const BasicPoint<FT>& a, const BasicPoint<FT>& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

template <class FT>
std::vector<BasicLine<FT>> switch_lines(const BasicStepContext<FT>& c) {
  using Line = BasicLine<FT>;
  std::vector<Line> exits;
  const BasicConvexRegion<FT> area = c.frame->area_at(c.lt, 0);
  const BasicVector<FT> u = c.frame->com_at(1) - c.frame->com_at(0);
  std::vector<std::pair<Line, FT>> exit_edges;
  for (const Line& l : area.edge_lines()) {
    const FT k = l.a() * u.x() + l.b() * u.y();
    if (k > 0) exit_edges.emplace_back(l, k);
  }
  for (std::size_t i = 0; i < exit_edges.size(); ++i)
    for (std::size_t j = i + 1; j < exit_edges.size(); ++j) {
      const auto& [l1, k1] = exit_edges[i];
      const auto& [l2, k2] = exit_edges[j];
      exits.emplace_back(l1.a() * k2 - l2.a() * k1, l1.b() * k2 - l2.b() * k1, l1.c() * k2 - l2.c() * k1);
    }
  return exits;
}

template <class FT>
BasicPoint<FT> nearest_on_segment(const BasicPoint<FT>& a, const BasicPoint<FT>& b, const BasicPoint<FT>& q) {
  const BasicVector<FT> d = b - a;
  const FT len2 = d.squared_length();
  if (len2 == 0) return a;
  FT t = ((q - a) * d) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return a + d * t;
}

/// An edge along which a switch line's value changes by at most this is not crossed with it: it
/// runs along the line (the switch lines and the side-clearance cut are parallel to the motion),
/// so KM along it is linear to within this; its ends are candidates anyway. A decision both
/// kernels make the same way (the filtered one certainly, or it falls back), unlike an exact zero.
constexpr double kFlatEdge = 1e-12;

/// Squared distances [m²] closer than this count as equal: the first such candidate wins (far
/// above the filtered kernel's error radii, ~1e-12 m², so that it decides).
constexpr double kNearTie2 = 1e-9;

/// A foothold that rounds to a point outside its piece is moved these fractions of the way to
/// the piece's vertex mean, the smallest first, until it rounds to a point inside.
constexpr std::array<double, 3> kSettleSteps{1e-9, 1e-6, 1e-3};

/// The first of the points whose squared distance to q is within kNearTie2 of the smallest.
template <class FT>
std::optional<std::size_t> first_nearest(const std::vector<BasicPoint<FT>>& pts, const BasicPoint<FT>& q) {
  if (pts.empty()) return std::nullopt;
  std::vector<FT> d2;
  d2.reserve(pts.size());
  for (const auto& p : pts) d2.push_back((p - q).squared_length());
  FT lowest = d2.front();
  for (const FT& x : d2) lowest = min_of(lowest, x);
  const FT limit = lowest + FT(kNearTie2);
  for (std::size_t i = 0; i < d2.size(); ++i)
    if (d2[i] <= limit) return i;
  return std::nullopt;
}

template <class FT>
std::optional<BasicPoint<FT>> nearest_in_region(const BasicConvexRegion<FT>& r, const BasicPoint<FT>& q) {
  if (r.empty()) return std::nullopt;
  if (r.contains(q)) return q;
  const auto& v = r.vertices();
  std::vector<BasicPoint<FT>> pts;
  for (std::size_t i = 0; i < v.size(); ++i) pts.push_back(nearest_on_segment(v[i], v[(i + 1) % v.size()], q));
  const auto k = first_nearest(pts, q);
  return k ? std::optional<BasicPoint<FT>>(pts[*k]) : std::nullopt;
}

template <class FT>
std::optional<BasicPoint<FT>> nearest_in_superlevel(const BasicStepContext<FT>& c, const BasicConvexRegion<FT>& piece,
                                                    const FT& floor_km, const BasicPoint<FT>& q) {
  const BasicConvexRegion<FT> area = c.frame->area_at(c.lt, 0);
  const BasicVector<FT> u = c.frame->com_at(1) - c.frame->com_at(0);
  BasicConvexRegion<FT> r = piece;
  for (const BasicLine<FT>& l : area.edge_lines()) {
    const FT k = l.a() * u.x() + l.b() * u.y();
    if (k > 0) r = r.clipped(BasicLine<FT>(l.a(), l.b(), l.c() - floor_km * k));
    if (r.empty()) return std::nullopt;
  }
  return nearest_in_region(r, q);
}

template <class FT>
std::optional<BasicPoint<FT>> nearest_candidate(const std::vector<Candidate<FT>>& cands, std::size_t piece,
                                                const FT& floor_km, const BasicPoint<FT>& q) {
  std::vector<BasicPoint<FT>> pts;
  for (const Candidate<FT>& cd : cands)
    if (cd.piece == piece && !(cd.km < floor_km)) pts.push_back(cd.p);
  const auto k = first_nearest(pts, q);
  return k ? std::optional<BasicPoint<FT>>(pts[*k]) : std::nullopt;
}

template <class FT>
std::optional<Vec2> settled_inside(const BasicConvexRegion<FT>& piece, const BasicPoint<FT>& p) {
  const Vec2 d = settle(p);
  if (piece.contains(point_of<FT>(d))) return d;
  const BasicVector<FT> to_centre = piece.vertex_mean() - p;
  for (double lambda : kSettleSteps) {
    const Vec2 q = settle(p + to_centre * FT(lambda));
    if (piece.contains(point_of<FT>(q))) return q;
  }
  return std::nullopt;
}

}  // namespace

template <class FT>
std::optional<BasicSelectedFoothold<FT>> select_foothold(const BasicStepContext<FT>& c,
                                                         const std::vector<BasicConvexRegion<FT>>& pieces,
                                                         const Vec2& nominal_W, TieBreak rule, double tolerance) {
  using Point = BasicPoint<FT>;
  using Line = BasicLine<FT>;
  using Cand = Candidate<FT>;
  const std::vector<Line> cuts = c.frame->straight() ? switch_lines(c) : std::vector<Line>{};
  std::vector<Cand> cands;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const BasicConvexRegion<FT>& piece = pieces[k];
    if (piece.empty()) continue;
    std::vector<Point> pts(piece.vertices().begin(), piece.vertices().end());
    const std::size_t n = piece.vertices().size();
    for (const Line& cut : cuts)
      for (std::size_t i = 0; i < n; ++i) {
        const Point& a = piece.vertices()[i];
        const Point& b = piece.vertices()[(i + 1) % n];
        const FT d0 = cut.value(a), den = d0 - cut.value(b);
        if (!(den > FT(kFlatEdge) || den < FT(-kFlatEdge))) continue;
        pts.push_back(a + (b - a) * max_of(FT(0), min_of(FT(1), d0 / den)));
      }
    for (const Point& p : pts) cands.push_back({p, FT(0), k});
  }
  if (cands.empty()) return std::nullopt;
  for (Cand& cd : cands) cd.km = c.frame->km(c.lt, cd.p, c.td_min);
  FT best = cands.front().km;
  for (const Cand& cd : cands) best = max_of(best, cd.km);
  const FT floor_km = best - FT(tolerance);
  std::optional<Cand> chosen;
  if (rule == TieBreak::Lexicographic) {
    for (const Cand& cd : cands)
      if (cd.km == best && (!chosen || lex_less(cd.p, chosen->p))) chosen = cd;
  } else {
    const Point q = point_of<FT>(nominal_W);
    std::vector<Point> nearest;
    std::vector<std::size_t> piece_of;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const auto p = c.frame->straight() ? nearest_in_superlevel(c, pieces[k], floor_km, q)
                                         : nearest_candidate(cands, k, floor_km, q);
      if (!p) continue;
      nearest.push_back(*p);
      piece_of.push_back(k);
    }
    if (const auto i = first_nearest(nearest, q)) chosen = Cand{nearest[*i], best, piece_of[*i]};
  }
  if (!chosen) return std::nullopt;
  const auto rounded = settled_inside(pieces[chosen->piece], chosen->p);
  if (!rounded) return std::nullopt;
  BasicSelectedFoothold<FT> out;
  out.point = point_of<FT>(*rounded);
  out.point_W = *rounded;
  out.km = c.frame->km(c.lt, out.point, c.td_min);
  out.piece = chosen->piece;
  return out;
}

template std::optional<BasicSelectedFoothold<exact::FT>> select_foothold(
    const BasicStepContext<exact::FT>&, const std::vector<BasicConvexRegion<exact::FT>>&, const Vec2&, TieBreak, double);
template std::optional<BasicSelectedFoothold<filtered::FT>> select_foothold(
    const BasicStepContext<filtered::FT>&, const std::vector<BasicConvexRegion<filtered::FT>>&, const Vec2&, TieBreak,
    double);

}  // namespace crawlsim
