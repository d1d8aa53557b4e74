// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <map>

#include "crawlsim/core/per_leg.hpp"

#include "crawlsim/geometry/convex_region.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief The legs' reachable areas in B as convex regions over FT, built once per robot.
template <class FT>
struct BodyAreas {
  explicit BodyAreas(const RobotModel& robot);
  PerLeg<BasicConvexRegion<FT>> body;
};

/// @brief The body areas for both kernels (geometry/exact.hpp).
struct KernelAreas {
  explicit KernelAreas(const RobotModel& robot) : exact_areas(robot), filtered_areas(robot) {}
  BodyAreas<exact::FT> exact_areas;
  BodyAreas<filtered::FT> filtered_areas;
  const BodyAreas<exact::FT>* get(const exact::FT*) const { return &exact_areas; }
  const BodyAreas<filtered::FT>* get(const filtered::FT*) const { return &filtered_areas; }
  template <class FT>
  const BodyAreas<FT>* of() const { return get(static_cast<const FT*>(nullptr)); }
};

/// @brief The body's path seen from one decision instant (path length s0): exact reachable
/// areas, CoM positions, kinematic margins (paper Sec. 3.1, Fig. 5) and exit distances as
/// functions of σ, the CoM path length travelled from now [m].
///
/// Straight paths are exact: areas are exact translates by σ·u. On arcs the pose is sampled
/// at n + 1 equally spaced σ in [σ1, σ2], n = ⌈(σ2 − σ1)/arc_step⌉, the sampled areas are intersected and the
/// result eroded by the largest displacement of a body point between samples (erosion commutes
/// with intersection of convex sets), so "in reach over [σ1, σ2]" stays an inner approximation;
/// margins on arcs are bracketed in double — steps no longer than the distance to the boundary
/// over its Lipschitz bound, so no crossing is skipped — and the conservative end is used.
/// Arc samples use settled doubles of σ (geometry/exact.hpp), so both kernels sample alike.
template <class FT>
class BasicPathFrame {
 public:
  using Point = BasicPoint<FT>;
  using Region = BasicConvexRegion<FT>;

  BasicPathFrame(const RobotModel& robot, const MotionProfile& motion, double s0, double arc_step = 0.02,
                 const BodyAreas<FT>* areas = nullptr);

  bool straight() const { return straight_; }
  const RobotModel& robot() const { return robot_; }
  const MotionProfile& motion() const { return motion_; }
  double s0() const { return s0_; }

  Point com_at(const FT& sigma) const;
  Vec2 com_at_double(double sigma) const;
  /// Leg j's reachable area in W when the CoM has travelled σ.
  Region area_at(LegId leg, const FT& sigma) const;
  /// Points in leg j's reach for every σ between σ1 and σ2 (inner approximation; exact on lines,
  /// where it is the translate at the smaller σ cut by the exit edges at the larger one).
  Region area_over(LegId leg, const FT& sigma1, const FT& sigma2) const;

  /// KM_j(p): σ at which a foot fixed at p (inside from σ_from on) leaves leg j's area.
  /// Exact on straight paths; on arcs the lower (`upper == false`) or upper end of a bracket.
  FT km(LegId leg, const Point& p, const FT& sigma_from = 0, bool upper = false) const;
  double km_double(LegId leg, const Vec2& p, double sigma_from = 0.0) const;
  /// Lower and upper bound of KM_j(p) from now, from one computation (equal on straight paths).
  std::pair<FT, FT> km_bounds(LegId leg, const Point& p) const;
  /// σ at which the CoM leaves a convex region it is in now (0 if outside). Conservative end.
  FT exit_distance(const Region& region, bool upper = false) const;

 private:
  /// First σ ≥ from where `inside_distance` (signed, positive inside, Lipschitz in σ with the
  /// given constant) turns negative: safe steps of distance/L, then bisection.
  double bracket_exit(const std::function<double(double)>& inside_distance, double from, double lipschitz,
                      bool upper) const;

  const RobotModel& robot_;
  const MotionProfile& motion_;
  double s0_;
  double arc_step_;
  bool straight_;
  Point com0_;
  BasicVector<FT> u_;
  PerLeg<Region> area0_;
  PerLeg<double> reach_radius_;
};

using PathFrame = BasicPathFrame<exact::FT>;

}  // namespace crawlsim
