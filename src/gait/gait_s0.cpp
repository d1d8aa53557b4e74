// SPDX-License-Identifier: MIT
// S0 of the free crab gait (paper Sec. 3.1): wait, T01 liftability, the leg preference and the tick.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "gait_internal.hpp"

namespace crawlsim {

std::array<LegId, kLegCount> GaitGenerator::wave_sequence(double s) const {
  static constexpr std::array<LegId, kLegCount> ccw{LegId::LF, LegId::LR, LegId::RR, LegId::RF};
  const auto k = static_cast<std::size_t>(crawl_sector(robot_, motion_->crab_angle_B(s)));
  const LegId front_left = ccw[k], rear_left = ccw[(k + 1) % 4], rear_right = ccw[(k + 2) % 4],
              front_right = ccw[(k + 3) % 4];
  return {front_left, rear_right, front_right, rear_left};
}

bool GaitGenerator::can_lift(double t, LegId lt, const PerLeg<Vec2>& feet_W) const {
  std::vector<Vec2> others;
  for (LegId leg : kAllLegs)
    if (leg != lt) others.push_back(feet_W[leg]);
  return supports(others, motion_->com_W(motion_->path_length(t)), robot_.safety_margin);
}

PerLeg<bool> GaitGenerator::liftable(double t, const PerLeg<Vec2>& feet_W) const {
  PerLeg<bool> out;
  for (LegId leg : kAllLegs) out[leg] = can_lift(t, leg, feet_W);
  return out;
}

std::vector<LegId> GaitGenerator::leg_preference(double s, const PerLeg<Vec2>& feet_W,
                                                 const PerLeg<bool>& lift_ok) const {
  return with_kernel(false, [&](const auto* ft) {
    using FT = std::remove_cv_t<std::remove_pointer_t<decltype(ft)>>;
    return leg_preference_in<FT>(s, feet_W, lift_ok);
  });
}

template <class FT>
std::vector<LegId> GaitGenerator::leg_preference_in(double s, const PerLeg<Vec2>& feet_W,
                                                    const PerLeg<bool>& lift_ok) const {
  const BasicPathFrame<FT> frame(robot_, *motion_, s, params_.arc_sample_step, areas_->of<FT>());
  const auto seq = wave_sequence(s);
  std::vector<Ranked<FT>> ranked;
  const auto ok = [&](LegId leg) { return lift_ok[leg]; };
  const Vec2 o = motion_->com_W(s), u = motion_->tangent_W(s);
  const int first = priority_ ? static_cast<int>(std::find(seq.begin(), seq.end(), *priority_) - seq.begin()) : 0;
  for (int k = 0; k < kLegCount; ++k) {
    const LegId leg = seq[static_cast<std::size_t>((first + k) % kLegCount)];
    const LegId next = seq[static_cast<std::size_t>((first + k + 1) % kLegCount)];
    const int tie_rank = (ok(leg) ? 0 : 2) + (ok(next) ? 0 : 1);
    const Vec2& f = feet_W[leg];
    const double lateral = std::abs(u.x() * (f.y() - o.y()) - u.y() * (f.x() - o.x()));
    ranked.push_back({frame.km(leg, point_of<FT>(f)), tie_rank, k, lateral});
  }
  std::vector<LegId> order;
  if (priority_) order.push_back(*priority_);
  for (int k : rank_with_tolerance(ranked, params_.km_tolerance)) {
    const LegId leg = seq[static_cast<std::size_t>((first + k) % kLegCount)];
    if (std::find(order.begin(), order.end(), leg) == order.end()) order.push_back(leg);
  }
  return order;
}

std::vector<FootholdDecision> GaitGenerator::tick(double t, const PerLeg<Vec2>& feet_W) {
  const double s = motion_->path_length(t);
  std::vector<FootholdDecision> out;
  if (params_.mode == GaitMode::Wave && priority_) {
    if (can_lift(t, *priority_, feet_W)) {
      out.push_back(calculate(t, *priority_, feet_W));
      if (out.back().found) priority_ = out.back().nlt;
    }
    return out;
  }
  const auto lift_ok = liftable(t, feet_W);
  const std::vector<LegId> order = leg_preference(s, feet_W, lift_ok);
  const std::size_t tries = params_.mode == GaitMode::Wave ? 1 : order.size();
  for (std::size_t i = 0; i < tries; ++i) {
    const LegId lt = order[i];
    if (!lift_ok[lt]) continue;
    out.push_back(calculate(t, lt, feet_W));
    if (out.back().found) {
      priority_ = out.back().nlt;
      break;
    }
  }
  return out;
}

}  // namespace crawlsim
