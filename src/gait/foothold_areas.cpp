// SPDX-License-Identifier: MIT
#include "crawlsim/gait/foothold_areas.hpp"

#include <cmath>
#include <optional>
#include <tuple>

#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/geometry/inscribed_disk.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/angle.hpp"

namespace crawlsim {

template <class FT>
BasicStepContext<FT> BasicStepContext<FT>::make(const BasicPathFrame<FT>& frame, LegId lt,
                                                const PerLeg<Vec2>& feet_W) {
  BasicStepContext c;
  c.frame = &frame;
  c.lt = lt;
  const RobotModel& r = frame.robot();
  c.safety_margin = r.safety_margin;
  bool first = true;
  for (LegId leg : kAllLegs) {
    c.feet[leg] = point_of<FT>(feet_W[leg]);
    std::tie(c.km[leg], c.km_upper[leg]) = frame.km_bounds(leg, c.feet[leg]);
    if (leg == lt) continue;
    c.km_min = first ? c.km[leg] : min_of(c.km_min, c.km[leg]);
    c.km_min_upper = first ? c.km_upper[leg] : min_of(c.km_min_upper, c.km_upper[leg]);
    first = false;
  }
  c.foot_per_td = FT(r.transfer.foot_speed) / FT(frame.motion().speed());
  c.two_clearance = FT(2) * FT(r.transfer.clearance);
  c.td_min = c.two_clearance / c.foot_per_td;
  return c;
}

template <class FT>
BasicConvexRegion<FT> area_D(const BasicStepContext<FT>& c, const PerLeg<Vec2>& feet_W, int n, FT& td_d,
                             FT& exit_sp) {
  std::vector<Vec2> support;
  for (LegId leg : kAllLegs)
    if (leg != c.lt) support.push_back(feet_W[leg]);
  exit_sp = c.frame->exit_distance(support_pattern<FT>(support, c.safety_margin));
  td_d = min_of(exit_sp, c.km_min);
  const FT r = c.foot_travel(td_d);
  if (!(r > 0)) return BasicConvexRegion<FT>();
  return inscribed_disk(c.feet[c.lt], r * r, n);
}

template <class FT>
BasicConvexRegion<FT> area_O(const BasicStepContext<FT>& c, const FT& td, bool relaxed) {
  return c.frame->area_over(c.lt, c.td_min, area_O_end(c, td, relaxed));
}

std::array<LegId, 2> remaining_pair(LegId lt, LegId nlt) {
  std::array<LegId, 2> out{LegId::LF, LegId::LF};
  int k = 0;
  for (LegId leg : kAllLegs)
    if (leg != lt && leg != nlt) out[static_cast<std::size_t>(k++)] = leg;
  return out;
}

template <class FT>
std::vector<LiftInstant<FT>> lift_instants(const BasicStepContext<FT>& c, LegId nlt, int samples) {
  const auto pair = remaining_pair(c.lt, nlt);
  FT hi = c.km[nlt];
  for (LegId leg : pair) hi = min_of(hi, c.km[leg]);
  hi = hi - c.td_min;
  const FT lo = c.td_min;
  std::vector<LiftInstant<FT>> out;
  if (hi < lo) return out;
  if (samples <= 1 || hi == lo) return {{lo, FT(0)}};
  const FT span = hi - lo;
  for (int i = 0; i < samples; ++i) {
    const FT step = span * FT(i) / FT(samples - 1);
    out.push_back({lo + step, c.foot_per_td * step});
  }
  return out;
}

namespace {
/// The octagon of critical points circumscribes the margin's circle enlarged by this fraction,
/// so that rounding of its vertices cannot cut into the circle.
constexpr double kCriticalRadiusInflation = 1e-9;

template <class FT>
std::vector<BasicPoint<FT>> critical_points(const BasicPoint<FT>& com, double margin) {
  if (margin <= 0.0) return {com};
  const double r = margin / std::cos(kPi / 8.0) * (1.0 + kCriticalRadiusInflation);
  std::vector<BasicPoint<FT>> pts;
  for (int k = 0; k < 8; ++k) {
    const double phi = kPi * k / 4.0;
    pts.emplace_back(com.x() + FT(r * std::cos(phi)), com.y() + FT(r * std::sin(phi)));
  }
  return pts;
}
}  // namespace

template <class FT>
BasicConvexRegion<FT> abc_piece(const BasicStepContext<FT>& c, LegId nlt, const LiftInstant<FT>& lift, int lookahead,
                                const BasicConvexRegion<FT>* od, int disk_vertices, double arc_step,
                                BasicPieceTrace<FT>* trace, const BasicConvexRegion<FT>* window,
                                const std::pair<FT, FT>* o_span) {
  using Region = BasicConvexRegion<FT>;
  using Point = BasicPoint<FT>;
  const FT& s_lift = lift.s;
  const FT& r = lift.travel;
  if (!(r > 0) && !trace) return Region();
  const FT c_end = s_lift + c.td_min * FT(lookahead);
  const Region area_c = o_span && c.frame->straight()
                            ? c.frame->area_over(c.lt, min_of(s_lift, o_span->first), max_of(c_end, o_span->second))
                            : c.frame->area_over(c.lt, s_lift, c_end);
  if (trace) {
    trace->nlt = nlt;
    trace->s_lift = s_lift;
    trace->area_a = trace->area_b = *window;
    if (r > 0) trace->landed = inscribed_disk(c.feet[c.lt], r * r, disk_vertices);
    trace->area_c = o_span ? c.frame->area_over(c.lt, s_lift, c_end) : area_c;
  }
  const auto pair = remaining_pair(c.lt, nlt);
  const Point& fa = c.feet[pair[0]];
  const Point& fb = c.feet[pair[1]];
  std::vector<FT> sigmas{s_lift, s_lift + c.td_min};
  if (!c.frame->straight()) {
    const int n = std::max(1, static_cast<int>(std::ceil(settle(c.td_min) / arc_step)));
    for (int k = 1; k < n; ++k) sigmas.push_back(s_lift + c.td_min * FT(k) / FT(n));
  }
  Region piece = r > 0 ? (od ? od->intersected(area_c) : area_c) : Region();
  for (std::size_t i = 0; i < sigmas.size(); ++i) {
    for (const Point& q : critical_points(c.frame->com_at(sigmas[i]), c.safety_margin)) {
      const auto wedge = lift_wedge(q, fa, fb);
      if (!wedge) {
        piece = Region();
        if (trace) (i == 0 ? trace->area_b : trace->area_a) = Region();
        continue;
      }
      if (trace) {
        Region& shown = i == 0 ? trace->area_b : trace->area_a;
        shown = shown.clipped(wedge->first).clipped(wedge->second);
      }
      if (!piece.empty()) piece = piece.clipped(wedge->first).clipped(wedge->second);
    }
    if (piece.empty() && !trace) return piece;
  }
  if (trace) trace->area_b = trace->area_b.intersected(trace->landed);
  if (piece.empty()) return piece;
  return clip_to_disk(piece, c.feet[c.lt], r * r, disk_vertices);
}

template <class FT>
std::optional<std::vector<BasicLine<FT>>> next_lift_wedges(const BasicStepContext<FT>& c, LegId nlt, LegId nlt2,
                                                           const FT& s_lift, double fraction,
                                                           const Vec2& nlt_line_B) {
  using Region = BasicConvexRegion<FT>;
  using Point = BasicPoint<FT>;
  LegId other = LegId::LF;
  for (LegId leg : kAllLegs)
    if (leg != c.lt && leg != nlt && leg != nlt2) other = leg;
  FT s2 = min_of(c.km[nlt2], c.km[other]) - c.td_min;
  if (s2 < s_lift + c.td_min) return std::nullopt;
  s2 = s_lift + c.td_min + (s2 - (s_lift + c.td_min)) * FT(fraction);
  const Region reach = c.frame->area_at(nlt, s_lift);
  const BasicVector<FT> u = c.frame->com_at(s_lift + 1) - c.frame->com_at(s_lift);
  const Point nominal = point_of<FT>(c.frame->motion().body_pose(c.frame->s0() + settle(s_lift))
                                         .to_world(nlt_line_B));
  std::optional<FT> t_exit;
  for (const BasicLine<FT>& l : reach.edge_lines()) {
    if (l.side(nominal) < 0) continue;
    const FT k = l.a() * u.x() + l.b() * u.y();
    if (!(k < 0)) continue;
    const FT t = -l.value(nominal) / k;
    t_exit = t_exit ? min_of(*t_exit, t) : t;
  }
  if (!t_exit) return std::nullopt;
  const Point est = nominal + u * *t_exit;
  std::vector<BasicLine<FT>> lines;
  for (const Point& q : critical_points(c.frame->com_at(s2), c.safety_margin)) {
    const auto wedge = lift_wedge(q, c.feet[other], est);
    if (!wedge) return std::nullopt;
    lines.push_back(wedge->first);
    lines.push_back(wedge->second);
  }
  return lines;
}

template <class FT>
BasicConvexRegion<FT> clip_by(const BasicConvexRegion<FT>& piece, const std::optional<std::vector<BasicLine<FT>>>& lines) {
  if (!lines) return BasicConvexRegion<FT>();
  BasicConvexRegion<FT> out = piece;
  for (const BasicLine<FT>& l : *lines) {
    if (out.empty()) break;
    out = out.clipped(l);
  }
  return out;
}

template <class FT>
BasicConvexRegion<FT> clip_next_lift(const BasicStepContext<FT>& c, LegId nlt, LegId nlt2, const FT& s_lift,
                                     const BasicConvexRegion<FT>& piece, double fraction, const Vec2& nlt_line_B) {
  return clip_by(piece, next_lift_wedges(c, nlt, nlt2, s_lift, fraction, nlt_line_B));
}

#define CRAWLSIM_INSTANTIATE(FT)                                                                                 \
  template struct BasicStepContext<FT>;                                                                          \
  template BasicConvexRegion<FT> area_D(const BasicStepContext<FT>&, const PerLeg<Vec2>&, int, FT&, \
                                        FT&);                                                                    \
  template BasicConvexRegion<FT> area_O(const BasicStepContext<FT>&, const FT&, bool);                                 \
  template std::vector<LiftInstant<FT>> lift_instants(const BasicStepContext<FT>&, LegId, int);                  \
  template BasicConvexRegion<FT> abc_piece(const BasicStepContext<FT>&, LegId, const LiftInstant<FT>&, int,      \
                                           const BasicConvexRegion<FT>*, int, double, BasicPieceTrace<FT>*,      \
                                           const BasicConvexRegion<FT>*, const std::pair<FT, FT>*);              \
  template BasicConvexRegion<FT> clip_next_lift(const BasicStepContext<FT>&, LegId, LegId, const FT&,            \
                                                const BasicConvexRegion<FT>&, double, const Vec2&);                       \
  template std::optional<std::vector<BasicLine<FT>>> next_lift_wedges(const BasicStepContext<FT>&, LegId, LegId,  \
                                                                      const FT&, double, const Vec2&);                   \
  template BasicConvexRegion<FT> clip_by(const BasicConvexRegion<FT>&, const std::optional<std::vector<BasicLine<FT>>>&);
CRAWLSIM_INSTANTIATE(exact::FT)
CRAWLSIM_INSTANTIATE(filtered::FT)
#undef CRAWLSIM_INSTANTIATE

}  // namespace crawlsim
