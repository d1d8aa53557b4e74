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

using exact::FT;
using exact::Point;

StepContext StepContext::make(const PathFrame& frame, LegId lt, const std::array<Vec2, kLegCount>& feet_W) {
  StepContext c;
  c.frame = &frame;
  c.lt = lt;
  const RobotModel& r = frame.robot();
  c.safety_margin = r.safety_margin;
  bool first = true;
  for (LegId leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    c.feet[i] = exact::to_exact(feet_W[i]);
    std::tie(c.km[i], c.km_upper[i]) = frame.km_bounds(leg, c.feet[i]);
    if (leg == lt) continue;
    if (first || c.km[i] < c.km_min) c.km_min = c.km[i];
    if (first || c.km_upper[i] < c.km_min_upper) c.km_min_upper = c.km_upper[i];
    first = false;
  }
  c.foot_per_td = FT(r.transfer.foot_speed) / FT(frame.motion().speed());
  c.two_clearance = FT(2) * FT(r.transfer.clearance);
  c.td_min = c.two_clearance / c.foot_per_td;
  return c;
}

ConvexRegion area_D(const StepContext& c, int n, FT& td_d, FT& exit_sp) {
  std::vector<Vec2> support;
  for (LegId leg : kAllLegs)
    if (leg != c.lt) support.push_back(exact::to_double(c.feet[static_cast<std::size_t>(index(leg))]));
  exit_sp = c.frame->exit_distance(support_pattern(support, c.safety_margin));
  td_d = exit_sp < c.km_min ? exit_sp : c.km_min;
  const FT r = c.foot_travel(td_d);
  if (!(r > 0)) return ConvexRegion();
  return inscribed_disk(c.feet[static_cast<std::size_t>(index(c.lt))], r * r, n);
}

ConvexRegion area_O(const StepContext& c, const FT& td) {
  return c.frame->area_over(c.lt, c.td_min, c.km_min_upper + td);
}

std::array<LegId, 2> remaining_pair(LegId lt, LegId nlt) {
  std::array<LegId, 2> out{LegId::LF, LegId::LF};
  int k = 0;
  for (LegId leg : kAllLegs)
    if (leg != lt && leg != nlt) out[static_cast<std::size_t>(k++)] = leg;
  return out;
}

std::vector<FT> lift_instants(const StepContext& c, LegId nlt, int samples) {
  const auto pair = remaining_pair(c.lt, nlt);
  FT hi = c.km[static_cast<std::size_t>(index(nlt))];
  for (LegId leg : pair)
    if (c.km[static_cast<std::size_t>(index(leg))] < hi) hi = c.km[static_cast<std::size_t>(index(leg))];
  hi = hi - c.td_min;
  const FT lo = c.td_min;
  std::vector<FT> out;
  if (hi < lo) return out;
  if (samples <= 1 || hi == lo) return {lo};
  for (int i = 0; i < samples; ++i) out.push_back(lo + (hi - lo) * FT(i) / FT(samples - 1));
  return out;
}

namespace {
std::vector<Point> critical_points(const Point& com, double margin) {
  if (margin <= 0.0) return {com};
  const double r = margin / std::cos(kPi / 8.0) * (1.0 + 1e-9);
  std::vector<Point> pts;
  for (int k = 0; k < 8; ++k) {
    const double phi = kPi * k / 4.0;
    pts.emplace_back(com.x() + FT(r * std::cos(phi)), com.y() + FT(r * std::sin(phi)));
  }
  return pts;
}
}  // namespace

ConvexRegion abc_piece(const StepContext& c, LegId nlt, const FT& s_lift, int lookahead, const ConvexRegion* od,
                       int disk_vertices, double arc_step, PieceTrace* trace, const ConvexRegion* window) {
  const FT r = c.foot_travel(s_lift);
  if (!(r > 0) && !trace) return ConvexRegion();
  const ConvexRegion area_c = c.frame->area_over(c.lt, s_lift, s_lift + c.td_min * FT(lookahead));
  if (trace) {
    trace->nlt = nlt;
    trace->s_lift = s_lift;
    trace->area_a = trace->area_b = *window;
    if (r > 0) trace->landed = inscribed_disk(c.feet[static_cast<std::size_t>(index(c.lt))], r * r, disk_vertices);
    trace->area_c = area_c;
  }
  const auto pair = remaining_pair(c.lt, nlt);
  const Point& fa = c.feet[static_cast<std::size_t>(index(pair[0]))];
  const Point& fb = c.feet[static_cast<std::size_t>(index(pair[1]))];
  std::vector<FT> sigmas{s_lift, s_lift + c.td_min};
  if (!c.frame->straight()) {
    const int n = std::max(1, static_cast<int>(std::ceil(exact::to_double(c.td_min) / arc_step)));
    for (int k = 1; k < n; ++k) sigmas.push_back(s_lift + c.td_min * FT(k) / FT(n));
  }
  ConvexRegion piece = r > 0 ? (od ? od->intersected(area_c) : area_c) : ConvexRegion();
  for (std::size_t i = 0; i < sigmas.size(); ++i) {
    for (const Point& q : critical_points(c.frame->com_at(sigmas[i]), c.safety_margin)) {
      const auto wedge = lift_wedge(q, fa, fb);
      if (!wedge) {
        piece = ConvexRegion();
        if (trace) (i == 0 ? trace->area_b : trace->area_a) = ConvexRegion();
        continue;
      }
      if (trace) {
        ConvexRegion& shown = i == 0 ? trace->area_b : trace->area_a;
        shown = shown.clipped(wedge->first).clipped(wedge->second);
      }
      if (!piece.empty()) piece = piece.clipped(wedge->first).clipped(wedge->second);
    }
    if (piece.empty() && !trace) return piece;
  }
  if (trace) trace->area_b = trace->area_b.intersected(trace->landed);
  if (piece.empty()) return piece;
  return clip_to_disk(piece, c.feet[static_cast<std::size_t>(index(c.lt))], r * r, disk_vertices);
}

ConvexRegion clip_next_lift(const StepContext& c, LegId nlt, LegId nlt2, const FT& s_lift, const ConvexRegion& piece,
                            double fraction) {
  LegId other = LegId::LF;
  for (LegId leg : kAllLegs)
    if (leg != c.lt && leg != nlt && leg != nlt2) other = leg;
  const auto i2 = static_cast<std::size_t>(index(nlt2));
  const auto io = static_cast<std::size_t>(index(other));
  FT s2 = (c.km[i2] < c.km[io] ? c.km[i2] : c.km[io]) - c.td_min;
  if (s2 < s_lift + c.td_min) return ConvexRegion();
  s2 = s_lift + c.td_min + (s2 - (s_lift + c.td_min)) * FT(fraction);
  const ConvexRegion reach = c.frame->area_at(nlt, s_lift);
  const exact::Vector u = c.frame->com_at(s_lift + 1) - c.frame->com_at(s_lift);
  const Point nominal = exact::to_exact(c.frame->motion().body_pose(c.frame->s0() + exact::to_double(s_lift))
                                            .to_world(c.frame->robot().leg(nlt).area.centroid_B()));
  std::optional<Point> front;
  FT best = 0;
  for (const Point& v : reach.vertices()) {
    const FT along = (v - nominal) * u;
    if (!front || along > best) {
      best = along;
      front = v;
    }
  }
  Point est = *front;
  for (const exact::Line& l : reach.edge_lines()) {
    const exact::Line through(nominal, u);
    const auto side = l.oriented_side(nominal);
    if (side == CGAL::ON_NEGATIVE_SIDE) continue;
    const FT k = l.a() * u.x() + l.b() * u.y();
    if (!(k < 0)) continue;
    const FT t = -(l.a() * nominal.x() + l.b() * nominal.y() + l.c()) / k;
    const Point q = nominal + u * t;
    if (reach.contains(q)) est = q;
  }
  ConvexRegion out = piece;
  for (const Point& q : critical_points(c.frame->com_at(s2), c.safety_margin)) {
    const auto wedge = lift_wedge(q, c.feet[io], est);
    if (!wedge) return ConvexRegion();
    out = out.clipped(wedge->first).clipped(wedge->second);
    if (out.empty()) break;
  }
  return out;
}

}  // namespace crawlsim
