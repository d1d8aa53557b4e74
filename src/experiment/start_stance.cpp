// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/start_stance.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/counter_random.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/errors.hpp"

namespace crawlsim {

namespace {

constexpr std::chrono::milliseconds kProgressPeriod{100};

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 uniform_in_polygon(const std::vector<Vec2>& v, StartRandom& rng) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    total += 0.5 * std::abs(cross(v[i] - v[0], v[i + 1] - v[0]));
    cumulative.push_back(total);
  }
  const double pick = rng.uniform() * total;
  std::size_t t = 0;
  while (t + 1 < cumulative.size() && cumulative[t] <= pick) ++t;
  const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
  return (1.0 - r1) * v[0] + r1 * (1.0 - r2) * v[t + 1] + r1 * r2 * v[t + 2];
}

Vec2 uniform_in_disk(double radius, StartRandom& rng) {
  const double r = radius * std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
  return {r * std::cos(phi), r * std::sin(phi)};
}

/// A foot of `leg` drawn until it lies in its reachable area at least `margin` inside (exact
/// containment); nullopt after kMaxStanceDraws tries.
std::optional<Vec2> draw_foot(const RobotModel& robot, LegId id, const StartSpec& spec, bool turns, const Terrain* terrain,
                              StartRandom& rng, int& budget) {
  const LegModel& leg = robot.leg(id);
  while (budget-- > 0) {
    const Vec2 f = spec.perturb > 0.0 ? Vec2(leg.initial_foot_B + uniform_in_disk(spec.perturb, rng))
                                      : uniform_in_polygon(leg.area.vertices_B(), rng);
    const bool in_reach = leg.area.contains_B(f) && (!turns || robot.turned_reach_slack(id, f) >= 0.0);
    if (in_reach && (spec.perturb > 0.0 || leg.area.inner_distance_B(f) >= spec.margin) && !(terrain && terrain->forbidden(f)))
      return f;
  }
  return std::nullopt;
}

}  // namespace

nlohmann::json StartSpec::to_json() const {
  return {{"count", count}, {"seed", seed}, {"perturb", perturb}, {"margin", margin}};
}

StartRandom::StartRandom(std::uint64_t seed, int start)
    : state_(mix64(mix64(seed ^ 0x6372617766ULL) + kSplitMixGamma * (static_cast<std::uint64_t>(start) + 1))) {}

double StartRandom::uniform() {
  state_ += kSplitMixGamma;
  return unit_double(mix64(state_));
}

nlohmann::json StartStance::to_json() const {
  nlohmann::json feet = nlohmann::json::object();
  const PerLeg<Vec2> foot_B(feet_B);
  for (LegId leg : kAllLegs) feet[std::string(leg_name(leg))] = {foot_B[leg].x(), foot_B[leg].y()};
  return {{"start", start}, {"kind", kind}, {"draws", draws}, {"feet_B", feet}};
}

StartStance start_stance(const RobotModel& robot, const StartSpec& spec, int start, const Terrain* terrain) {
  StartStance s;
  s.start = start;
  PerLeg<Vec2> config_B;
  for (LegId leg : kAllLegs) config_B[leg] = robot.leg(leg).initial_foot_B;
  s.feet_B = config_B.array();
  if (start == 0) {
    s.kind = "config";
    return s;
  }
  s.kind = spec.perturb > 0.0 ? "perturbed" : "random";
  const bool turns = spec.perturb > 0.0 && robot.start_com_offset_motion;
  StartRandom rng(spec.seed, start);
  int budget = kMaxStanceDraws;
  for (s.draws = 1; budget > 0; ++s.draws) {
    PerLeg<Vec2> feet;
    bool found = true;
    for (LegId leg : kAllLegs) {
      const auto foot = draw_foot(robot, leg, spec, turns, terrain, rng, budget);
      if (!foot) {
        found = false;
        break;
      }
      feet[leg] = *foot;
    }
    if (!found) break;
    const bool supported = turns ? robot.turned_support_slack({feet.begin(), feet.end()}) >= 0.0
                                 : supports({feet.begin(), feet.end()}, robot.com_B, robot.safety_margin);
    if (supported) {
      s.feet_B = feet.array();
      return s;
    }
  }
  throw UsageError("start " + std::to_string(start) + ": no " + s.kind + " stance with every foot in reach" +
                   (spec.margin > 0.0 ? " (" + format_double(spec.margin, "%g") + " m inside)" : std::string()) +
                   std::string(terrain ? " on allowed ground" : "") + " and the CoM supported in " + std::to_string(kMaxStanceDraws) + " foot draws (seed " +
                   std::to_string(spec.seed) + ")");
}

std::vector<StartStance> start_stances(const RobotModel& robot, const StartSpec& spec, const Terrain* terrain,
                                       const StanceProgress& progress) {
  std::vector<StartStance> out;
  for (int k = 0; k < spec.count; ++k) {
    out.push_back(start_stance(robot, spec, k, terrain));
    if (progress) progress(k + 1, spec.count);
  }
  return out;
}

StanceProgress stderr_stance_progress(const std::string& label) {
  struct State {
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
    bool shown = false;
  };
  auto state = std::make_shared<State>();
  return [label, state](int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - state->last < kProgressPeriod && !(done == total && state->shown)) return;
    state->last = now;
    state->shown = true;
    std::fprintf(stderr, "\r%s: drawing starts %d/%d%s", label.c_str(), done, total, done == total ? "\n" : "   ");
    std::fflush(stderr);
  };
}

RobotModel with_stance(RobotModel robot, const StartStance& stance) {
  if (stance.kind == "random") robot.start_com_offset_motion.reset();
  const PerLeg<Vec2> feet_B(stance.feet_B);
  for (LegModel& leg : robot.legs) {
    leg.initial_foot_B = feet_B[leg.id];
    if (stance.kind == "perturbed" && robot.start_com_offset_motion)
      leg.start_pivot_B = feet_B[leg.id] + *robot.start_com_offset_motion;
  }
  return robot;
}

}  // namespace crawlsim
