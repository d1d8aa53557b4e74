// SPDX-License-Identifier: MIT
#include "crawlsim/gait/foothold_selector.hpp"

#include <algorithm>
#include <limits>

namespace crawlsim {

using exact::FT;
using exact::Line;
using exact::Point;

namespace {

struct Candidate {
  Point p;
  FT km;
  std::size_t piece;
};

bool lex_less(const Point& a, const Point& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

std::vector<Line> switch_lines(const StepContext& c) {
  std::vector<Line> exits;
  const ConvexRegion area = c.frame->area_at(c.lt, 0);
  const exact::Vector u = c.frame->com_at(1) - c.frame->com_at(0);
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

Point nearest_on_segment(const Point& a, const Point& b, const Point& q) {
  const exact::Vector d = b - a;
  const FT len2 = d.squared_length();
  if (len2 == 0) return a;
  FT t = ((q - a) * d) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return a + d * t;
}

std::optional<Point> nearest_in_region(const ConvexRegion& r, const Point& q) {
  if (r.empty()) return std::nullopt;
  if (r.contains(q)) return q;
  const auto& v = r.vertices();
  std::optional<Point> best;
  FT best_d2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point p = nearest_on_segment(v[i], v[(i + 1) % v.size()], q);
    const FT d2 = (p - q).squared_length();
    if (!best || d2 < best_d2 || (d2 == best_d2 && lex_less(p, *best))) {
      best = p;
      best_d2 = d2;
    }
  }
  return best;
}

std::optional<Point> nearest_in_superlevel(const StepContext& c, const ConvexRegion& piece, const FT& floor_km,
                                           const Point& q) {
  const ConvexRegion area = c.frame->area_at(c.lt, 0);
  const exact::Vector u = c.frame->com_at(1) - c.frame->com_at(0);
  ConvexRegion r = piece;
  for (const Line& l : area.edge_lines()) {
    const FT k = l.a() * u.x() + l.b() * u.y();
    if (k > 0) r = r.clipped(Line(l.a(), l.b(), l.c() - floor_km * k));
    if (r.empty()) return std::nullopt;
  }
  return nearest_in_region(r, q);
}

std::optional<Point> nearest_candidate(const std::vector<Candidate>& cands, std::size_t piece, const FT& floor_km,
                                       const Point& q) {
  std::optional<Point> best;
  FT best_d2 = 0;
  for (const Candidate& cd : cands) {
    if (cd.piece != piece || cd.km < floor_km) continue;
    const FT d2 = (cd.p - q).squared_length();
    if (!best || d2 < best_d2 || (d2 == best_d2 && lex_less(cd.p, *best))) {
      best = cd.p;
      best_d2 = d2;
    }
  }
  return best;
}

std::optional<Vec2> representable_inside(const ConvexRegion& piece, const Point& p) {
  const Vec2 d = exact::to_double(p);
  if (piece.contains(exact::to_exact(d))) return d;
  const Vec2 centre = piece.centroid();
  for (double lambda : {1e-12, 1e-9, 1e-6, 1e-3}) {
    const Vec2 q = (1.0 - lambda) * d + lambda * centre;
    if (piece.contains(exact::to_exact(q))) return q;
  }
  return std::nullopt;
}

}  // namespace

std::optional<SelectedFoothold> select_foothold(const StepContext& c, const std::vector<ConvexRegion>& pieces,
                                                const Vec2& nominal_W, TieBreak rule, double tolerance) {
  const std::vector<Line> cuts = c.frame->straight() ? switch_lines(c) : std::vector<Line>{};
  std::vector<Candidate> cands;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const ConvexRegion& piece = pieces[k];
    if (piece.empty()) continue;
    std::vector<Point> pts = piece.vertices();
    const std::size_t n = piece.vertices().size();
    for (const Line& cut : cuts)
      for (std::size_t i = 0; i < n; ++i) {
        const auto s1 = cut.oriented_side(piece.vertices()[i]);
        const auto s2 = cut.oriented_side(piece.vertices()[(i + 1) % n]);
        if (s1 != CGAL::ON_ORIENTED_BOUNDARY && s2 != CGAL::ON_ORIENTED_BOUNDARY && s1 != s2)
          pts.push_back(exact::intersect(piece.edge_lines()[i], cut));
      }
    for (const Point& p : pts) cands.push_back({p, FT(0), k});
  }
  if (cands.empty()) return std::nullopt;
  std::vector<double> approx(cands.size());
  double approx_best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cands.size(); ++i) {
    approx[i] = c.frame->km_double(c.lt, exact::to_double(cands[i].p), exact::to_double(c.td_min));
    approx_best = std::max(approx_best, approx[i]);
  }
  std::vector<Candidate> near;
  for (std::size_t i = 0; i < cands.size(); ++i)
    if (approx[i] >= approx_best - tolerance - 1e-9) near.push_back(cands[i]);
  cands.swap(near);
  for (Candidate& cd : cands) cd.km = c.frame->km(c.lt, cd.p, c.td_min);
  FT best = cands.front().km;
  for (const Candidate& cd : cands)
    if (cd.km > best) best = cd.km;
  const FT floor_km = best - FT(tolerance);
  std::optional<Candidate> chosen;
  if (rule == TieBreak::Lexicographic) {
    for (const Candidate& cd : cands)
      if (cd.km == best && (!chosen || lex_less(cd.p, chosen->p))) chosen = cd;
  } else {
    const Point q = exact::to_exact(nominal_W);
    FT best_d2 = 0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const auto p = c.frame->straight() ? nearest_in_superlevel(c, pieces[k], floor_km, q)
                                         : nearest_candidate(cands, k, floor_km, q);
      if (!p) continue;
      const FT d2 = (*p - q).squared_length();
      if (!chosen || d2 < best_d2 || (d2 == best_d2 && lex_less(*p, chosen->p))) {
        chosen = Candidate{*p, best, k};
        best_d2 = d2;
      }
    }
  }
  if (!chosen) return std::nullopt;
  const auto rounded = representable_inside(pieces[chosen->piece], chosen->p);
  if (!rounded) return std::nullopt;
  SelectedFoothold out;
  out.point = exact::to_exact(*rounded);
  out.point_W = *rounded;
  out.km = c.frame->km(c.lt, out.point, c.td_min);
  out.piece = chosen->piece;
  return out;
}

}  // namespace crawlsim
