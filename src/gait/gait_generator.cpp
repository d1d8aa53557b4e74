// SPDX-License-Identifier: MIT
#include "crawlsim/gait/gait_generator.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <type_traits>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/gait/decision_trace.hpp"
#include "crawlsim/gait/foothold_selector.hpp"
#include "gait_internal.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/terrain/forbidden_cut.hpp"
#include "crawlsim/geometry/inscribed_disk.hpp"
#include "crawlsim/geometry/polygon_measure.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

namespace {
/// The nominal and estimate lines lie this much [m] beyond the side-clearance cut, so that a
/// nominal foothold is never on the cut's edge (where containment cannot be decided in doubles).
constexpr double kLineInside = 1e-4;

/// The pieces' parts at least `clearance` [m] from the CoM path's line on the given side (left:
/// +1), or the pieces themselves when no part is left (docs/model.md, "Side clearance").
template <class FT>
std::vector<BasicConvexRegion<FT>> keep_side(const BasicStepContext<FT>& c, const std::vector<BasicConvexRegion<FT>>& pieces,
                                             int side, double clearance, double min_area) {
  const BasicPoint<FT> o = c.frame->com_at(FT(0));
  const BasicLine<FT> path(o, c.frame->com_at(FT(1)) - o);
  const FT sd(side);
  const BasicLine<FT> keep(path.a() * sd, path.b() * sd, path.c() * sd - FT(clearance));
  std::vector<BasicConvexRegion<FT>> out;
  for (const auto& p : pieces) {
    auto q = p.clipped(keep);
    if (!q.empty() && !(q.measure() < FT(min_area))) out.push_back(std::move(q));
  }
  return out.empty() ? pieces : out;
}
}  // namespace

GaitGenerator::GaitGenerator(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params,
                             KernelKind kernel, const Terrain* terrain)
    : robot_(robot),
      motion_(&motion),
      params_(params),
      kernel_(kernel),
      terrain_(terrain && !terrain->empty() ? terrain : nullptr),
      areas_(std::make_shared<KernelAreas>(robot)) {}


int GaitGenerator::crawl_side(LegId leg, double s) const {
  const auto seq = wave_sequence(s);
  const auto pos = std::find(seq.begin(), seq.end(), leg) - seq.begin();
  return pos == 0 || pos == 3 ? 1 : -1;
}

Vec2 GaitGenerator::line_origin_B(LegId leg, double s) const {
  const auto& area = robot_.leg(leg).area;
  const Vec2 c = area.centroid_B();
  const double e = params_.side_clearance;
  if (!(e > 0.0)) return c;
  const Pose2 pose = motion_->body_pose(s);
  const Vec2 u = pose.to_body(pose.origin_W + motion_->tangent_W(s)).normalized();
  const Vec2 n(-u.y(), u.x());
  const int side = crawl_side(leg, s);
  const double lateral = side * n.dot(c - robot_.com_B);
  const double target = e + kLineInside;
  if (!(lateral < target)) return c;
  const Vec2 moved = c + side * (target - lateral) * n;
  return convex_inner_distance(area.vertices_B(), moved) > 0.0 ? moved : c;
}

Vec2 GaitGenerator::nominal_B(LegId leg, double s) const {
  const auto& area = robot_.leg(leg).area;
  const Vec2 c = line_origin_B(leg, s);
  if (!params_.nominal_stroke_front) return c;
  const Pose2 pose = motion_->body_pose(s);
  const Vec2 u_B = pose.to_body(pose.origin_W + motion_->tangent_W(s));
  const auto [lo, hi] = convex_line_interval(area.vertices_B(), c, u_B);
  return c + hi * u_B;
}

template <class FT>
LegId GaitGenerator::next_after(const std::array<LegId, kLegCount>& seq, const BasicStepContext<FT>& c, LegId lt,
                                LegId nlt) const {
  if (params_.mode == GaitMode::Wave) {
    const auto npos = static_cast<std::size_t>(std::find(seq.begin(), seq.end(), nlt) - seq.begin());
    return seq[(npos + 1) % 4];
  }
  const int npos = static_cast<int>(std::find(seq.begin(), seq.end(), nlt) - seq.begin());
  std::vector<Ranked<FT>> left;
  for (int k = 1; k < kLegCount; ++k) {
    const LegId leg = seq[static_cast<std::size_t>((npos + k) % kLegCount)];
    if (leg != lt) left.push_back({c.km[leg], 0, k});
  }
  return seq[static_cast<std::size_t>((npos + rank_with_tolerance(left, params_.km_tolerance).front()) % kLegCount)];
}

FootholdDecision GaitGenerator::calculate(double t, LegId lt, const PerLeg<Vec2>& feet_W,
                                          DecisionTrace* trace) const {
  return with_kernel(trace != nullptr, [&](const auto* ft) {
    using FT = std::remove_cv_t<std::remove_pointer_t<decltype(ft)>>;
    if constexpr (std::is_same_v<FT, exact::FT>) return calculate_in<FT>(t, lt, feet_W, trace);
    else return calculate_in<FT>(t, lt, feet_W, nullptr);
  });
}

template <class FT>
FootholdDecision GaitGenerator::calculate_in(double t, LegId lt, const PerLeg<Vec2>& feet_W,
                                             BasicDecisionTrace<FT>* trace) const {
  using Region = BasicConvexRegion<FT>;
  const double s = motion_->path_length(t);
  const BasicPathFrame<FT> frame(robot_, *motion_, s, params_.arc_sample_step, areas_->of<FT>());
  const auto c = BasicStepContext<FT>::make(frame, lt, feet_W);
  FootholdDecision d;
  d.t = t;
  d.lt = lt;
  d.km_min = settle(c.km_min);
  d.td_min = settle(c.td_min);
  FT td_d, exit_sp;
  const Region D = area_D(c, feet_W, params_.disk_vertices, td_d, exit_sp);
  d.td_d = settle(td_d);
  d.exit_sp = settle(exit_sp);
  d.d_vertices = static_cast<int>(D.vertices().size());
  if (trace) {
    const Vec2 f = feet_W[lt];
    const double w = 1.2;
    trace->window = Region::from_ccw_points({point_of<FT>(f + Vec2(-w, -w)), point_of<FT>(f + Vec2(w, -w)),
                                             point_of<FT>(f + Vec2(w, w)), point_of<FT>(f + Vec2(-w, w))});
    trace->D = D;
  }
  if (D.empty()) {
    d.reason = "D empty: the CoM leaves SP(S) or a stance leg its reach within TD_min";
    return d;
  }
  if (search_footholds(c, s, c.foot_travel(td_d), d, trace) || params_.area_o != AreaOMode::Soft)
    return d;
  d.o_relaxed = true;
  d.reason.clear();
  d.o_vertices = d.od_vertices = 0;
  d.attempts.clear();
  if (trace) trace->clear_search();
  search_footholds(c, s, c.foot_travel(td_d), d, trace);
  return d;
}

namespace {
/// O ∩ D as `rings` rings |P − f_LT| ≤ r_i (r_i up to r_d), each ring's area O asking for reach
/// until area_O_end(TD(r_i)), relaxed when d.o_relaxed (docs/model.md, area O); smallest ring first.
template <class FT>
std::vector<AreaORing<FT>> od_rings(const BasicStepContext<FT>& c, const GaitParams& params, const FT& r_d,
                                    FootholdDecision& d, BasicDecisionTrace<FT>* trace) {
  const bool largest = params.area_o_transfer == AreaOTransfer::Largest;
  const int rings = largest ? params.o_rings : 1;
  std::vector<AreaORing<FT>> out;
  for (int i = rings; i >= 1; --i) {
    const FT r = r_d * FT(i) / FT(rings);
    const FT td = largest ? (r + c.two_clearance) / c.foot_per_td : c.td_min;
    const BasicConvexRegion<FT> O = area_O(c, td, d.o_relaxed);
    if (trace) trace->O_rings.push_back(O);
    if (i == rings) d.o_vertices = static_cast<int>(O.vertices().size());
    if (O.empty()) continue;
    auto piece = clip_to_disk(O, c.feet[c.lt], r * r, params.disk_vertices);
    if (piece.empty() || piece.measure() < FT(params.min_piece_area)) continue;
    d.od_vertices += static_cast<int>(piece.vertices().size());
    out.push_back({r, area_O_end(c, td, d.o_relaxed), std::move(piece)});
  }
  std::reverse(out.begin(), out.end());
  if (trace)
    for (const AreaORing<FT>& ring : out) trace->OD.push_back(ring.od);
  return out;
}
}  // namespace

template <class FT>
std::vector<LegId> GaitGenerator::nlt_preference(const BasicStepContext<FT>& c, const std::array<LegId, kLegCount>& seq) const {
  const auto pos = static_cast<std::size_t>(std::find(seq.begin(), seq.end(), c.lt) - seq.begin());
  std::vector<LegId> nlts{seq[(pos + 1) % 4]};
  if (params_.mode == GaitMode::Wave && params_.strict_wave_nlt) return nlts;
  std::vector<Ranked<FT>> ranked;
  for (int p = 0; p < kLegCount; ++p) {
    const LegId leg = seq[static_cast<std::size_t>(p)];
    if (leg != c.lt) ranked.push_back({c.km[leg], 0, (p - static_cast<int>(pos) + 4) % 4});
  }
  for (int k : rank_with_tolerance(ranked, params_.km_tolerance)) {
    const LegId leg = seq[(pos + static_cast<std::size_t>(k)) % 4];
    if (leg != nlts.front()) nlts.push_back(leg);
  }
  return nlts;
}

template <class FT>
std::vector<BasicConvexRegion<FT>> GaitGenerator::nlt_pieces(const BasicStepContext<FT>& c, double s, LegId nlt,
                                                             const std::array<LegId, kLegCount>& seq,
                                                             const std::vector<AreaORing<FT>>& rings, NltAttempt& a,
                                                             BasicDecisionTrace<FT>* trace) const {
  using Region = BasicConvexRegion<FT>;
  const BasicPathFrame<FT>& frame = *c.frame;
  const LegId lt = c.lt;
  const int lookahead = params_.mode == GaitMode::Wave ? params_.wave_lookahead : 1;
  const auto instants = lift_instants(c, nlt, params_.lift_samples);
  a.lift_samples = static_cast<int>(instants.size());
  std::vector<Region> pieces;
  const LegId nlt2 = next_after(seq, c, lt, nlt);
  const bool next_lift = params_.next_lift_check && nlt2 != lt;
  const Vec2 nlt_line = line_origin_B(nlt, s);
  const auto& f_lt = c.feet[lt];
  for (const LiftInstant<FT>& lift : instants) {
    BasicPieceTrace<FT> pt;
    std::optional<std::optional<std::vector<BasicLine<FT>>>> wedges;  // next-lift half-planes, once per instant
    const auto abc = [&](const std::pair<FT, FT>* o_span) {
      Region base = abc_piece(c, nlt, lift, lookahead, static_cast<const Region*>(nullptr), params_.disk_vertices,
                              params_.arc_sample_step, trace ? &pt : nullptr, trace ? &trace->window : nullptr, o_span);
      if (next_lift && !base.empty()) {
        if (!wedges) wedges = next_lift_wedges(c, nlt, nlt2, lift.s, params_.next_lift_fraction_or_default(), nlt_line);
        base = clip_by(base, *wedges);
      }
      return base;
    };
    if (trace && next_lift)
      pt.next_lift = clip_next_lift(c, nlt, nlt2, lift.s, trace->window, params_.next_lift_fraction_or_default(), nlt_line);
    const Region base = frame.straight() ? Region() : abc(nullptr);
    for (const AreaORing<FT>& ring : rings) {
      Region p;
      if (frame.straight()) {
        const std::pair<FT, FT> o_span{c.td_min, ring.o_end};
        p = clip_to_disk(abc(&o_span), f_lt, ring.r * ring.r, params_.disk_vertices);
      } else if (!base.empty()) {
        p = base.intersected(ring.od);
      }
      if (!p.empty() && p.measure() < FT(params_.min_piece_area)) p = Region();
      if (trace) {
        pt.piece = p;
        trace->pieces.push_back(pt);
      }
      if (!p.empty()) {
        a.vertices += static_cast<int>(p.vertices().size());
        pieces.push_back(std::move(p));
      }
      if (!(ring.r < lift.travel)) break;
    }
  }
  if (frame.straight() && params_.side_clearance > 0.0 && !pieces.empty())
    pieces = keep_side(c, pieces, crawl_side(lt, s), params_.side_clearance, params_.min_piece_area);
  return pieces;
}

template <class FT>
bool GaitGenerator::search_footholds(const BasicStepContext<FT>& c, double s, const FT& r_d, FootholdDecision& d,
                                     BasicDecisionTrace<FT>* trace) const {
  using Region = BasicConvexRegion<FT>;
  const std::vector<AreaORing<FT>> rings = od_rings(c, params_, r_d, d, trace);
  if (rings.empty()) {
    d.blocked_by_terrain = false;
    d.reason = d.o_relaxed ? "O ∩ D empty: no foothold within D stays in reach for its own transfer"
                           : "O ∩ D empty: no foothold within D stays in reach until KM_min + TD(P)";
    return false;
  }
  const auto seq = wave_sequence(s);
  const Vec2 nominal_W = motion_->body_pose(s).to_world(nominal_B(c.lt, s));
  int forbidden_only = 0;  // NLT attempts whose pieces all lay on forbidden ground
  for (LegId nlt : nlt_preference(c, seq)) {
    NltAttempt a;
    a.nlt = nlt;
    std::vector<Region> pieces = nlt_pieces(c, s, nlt, seq, rings, a, trace);
    std::vector<Region> uncut;
    bool cut_away = false;
    if (terrain_ && !pieces.empty()) {
      if (trace) {
        uncut = pieces;
        trace->uncut.insert(trace->uncut.end(), uncut.begin(), uncut.end());
      }
      pieces = cut_forbidden(pieces, *terrain_, params_.min_piece_area);
      cut_away = pieces.empty();
      forbidden_only += cut_away;
    }
    a.pieces = static_cast<int>(pieces.size());
    if (a.lift_samples == 0) {
      a.rejected = "no lift instant: NLT or the remaining pair reach their limit within 2 TD_min";
    } else if (pieces.empty()) {
      a.rejected = cut_away ? "A ∩ B ∩ C ∩ O ∩ D lies in forbidden zones" : "A ∩ B ∩ C ∩ O ∩ D empty";
    } else if (const auto sel = select_foothold(c, pieces, nominal_W, params_.tie_break, params_.km_tolerance)) {
      d.attempts.push_back(a);
      d.found = true;
      d.nlt = nlt;
      if (trace) {
        trace->uncut = uncut;
        trace->combined = pieces;
        trace->chosen = sel->point;
      }
      d.foothold_W = sel->point_W;
      d.km_lt = settle(sel->km);
      return true;
    } else {
      a.rejected = "no representable foothold";
    }
    d.attempts.push_back(a);
  }
  d.blocked_by_terrain = forbidden_only > 0 && forbidden_only == static_cast<int>(d.attempts.size());
  d.reason = d.blocked_by_terrain
                 ? "no foothold on allowed ground: every NLT's A ∩ B ∩ C ∩ O ∩ D lies in forbidden zones"
                 : "no NLT admits a foothold (A ∩ B ∩ C ∩ O ∩ D empty for every NLT)";
  return false;
}

}  // namespace crawlsim
