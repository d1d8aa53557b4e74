// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <memory>

#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/crawl_sequence.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

struct KernelAreas;
template <class FT>
struct BasicStepContext;
template <class FT>
struct BasicDecisionTrace;
template <class FT>
class BasicConvexRegion;
template <class FT>
struct AreaORing;
struct DecisionTrace;
class Terrain;


/// One NLT candidate tried in S1 and what became of it.
struct NltAttempt {
  LegId nlt = LegId::LF;
  int lift_samples = 0;   ///< sampled lift instants s_L in range
  int pieces = 0;         ///< non-empty pieces of A ∩ B ∩ C ∩ O ∩ D
  int vertices = 0;       ///< their vertices in total
  std::string rejected;   ///< empty when accepted
};

/// @brief The result of one S1 ("calculate") attempt for leg LT (paper Sec. 3.1, Figs. 7–8).
struct FootholdDecision {
  double t = 0.0;                 ///< [s]
  LegId lt = LegId::LF;
  bool found = false;
  std::string reason;             ///< why no foothold was found (T10)
  std::optional<LegId> nlt;       ///< accepted next leg (becomes the priority leg)
  Vec2 foothold_W{0.0, 0.0};
  double km_lt = 0.0;             ///< KM of LT at the foothold [m]
  double km_min = 0.0;            ///< KM_min over S [m]
  double td_min = 0.0, td_d = 0.0, exit_sp = 0.0;  ///< [m]
  int o_vertices = 0, d_vertices = 0, od_vertices = 0;
  std::vector<NltAttempt> attempts;
  /// Area O's KM_min + TD demand was dropped: no foothold met it (GaitParams::area_o, "soft").
  bool o_relaxed = false;
  /// No foothold only because every NLT's A ∩ B ∩ C ∩ O ∩ D lay on forbidden ground.
  bool blocked_by_terrain = false;
};

/// @brief How often the filtered kernel could not decide (geometry/exact.hpp).
struct KernelStats {
  long decisions = 0;  ///< S0 rankings and S1 attempts
  long fallbacks = 0;  ///< of them recomputed with the exact kernel
};

/// @brief The free crab gait generator of Estremera & de Santos as summarised in paper
/// Sec. 3.1: S0 (wait: leg preference, T01 liftability), S1 (calculate: areas O, D, A, B, C,
/// NLT loop, maximum-KM selection), T12/T10. S2 (transfer) is carried out by the simulator.
class GaitGenerator {
 public:
  /// With a `terrain`, S1 removes its forbidden zones from the combined area before selecting
  /// (terrain/forbidden_cut.hpp); the terrain must outlive the generator.
  GaitGenerator(const RobotModel& robot, const MotionProfile& motion, const GaitParams& params,
                KernelKind kernel = KernelKind::Filtered, const Terrain* terrain = nullptr);

  /// One control tick in S0 with all feet on the ground at time t [s]: tries legs in order of
  /// preference; returns the S1 attempts made (the last one found a foothold when T12 fires).
  std::vector<FootholdDecision> tick(double t, const PerLeg<Vec2>& feet_W);
  /// The same tick along `path_ahead`, the path predicted now (a motion source's; it must stay
  /// valid until the next tick): this and later calls predict from it.
  /// `twist_revision` (MotionSource::twist_revision) tells S0 whether the velocity has changed
  /// since the last lift: then the wave mode considers the other legs in order of priority too.
  std::vector<FootholdDecision> tick(double t, const PerLeg<Vec2>& feet_W, const MotionProfile& path_ahead,
                                     long twist_revision = 0) {
    motion_ = &path_ahead;
    twist_revision_ = twist_revision;
    return tick(t, feet_W);
  }
  /// S1 for one leg (exposed for tests, `explain` and benchmarks).
  /// With `trace`, every area computed is also recorded (for `crawlsim explain`); a traced
  /// decision is always computed with the exact kernel (the trace holds exact regions).
  FootholdDecision calculate(double t, LegId lt, const PerLeg<Vec2>& feet_W,
                             DecisionTrace* trace = nullptr) const;
  /// T01: the CoM is inside SP of the three other feet (exact, eroded by the safety margin).
  bool can_lift(double t, LegId lt, const PerLeg<Vec2>& feet_W) const;
  /// Crawl sequence FL–RR–FR–RL relabelled for the crawl sector of the crab angle at path
  /// length s (docs/model.md; sectors centred on 0, π/2, π, 3π/2 of sequence_angle(); a border
  /// angle, within 1e-9 of a quarter turn, belongs to the sector counter-clockwise of it).
  std::array<LegId, kLegCount> wave_sequence(double s) const;
  std::optional<LegId> priority() const { return priority_; }
  /// Predicts from `path` from now on (a copy of a generator made for another motion source).
  void follow(const MotionProfile& path) { motion_ = &path; }
  const KernelStats& stats() const { return stats_; }
  KernelKind kernel() const { return kernel_; }
  /// S0's order: [priority leg], then legs by rising KM; KMs within km_tolerance count as equal
  /// and go to liftable legs first, among those legs whose successor in the wave sequence is
  /// liftable too, then the foot farthest from the CoM path, then by position in the wave
  /// sequence (docs/model.md, "Ties").
  std::vector<LegId> preference(double t, const PerLeg<Vec2>& feet_W) const {
    return leg_preference(motion_->path_length(t), feet_W, liftable(t, feet_W));
  }

 private:
  /// T01 for every leg at once.
  PerLeg<bool> liftable(double t, const PerLeg<Vec2>& feet_W) const;
  std::vector<LegId> leg_preference(double s, const PerLeg<Vec2>& feet_W,
                                    const PerLeg<bool>& lift_ok) const;
  template <class FT>
  std::vector<LegId> leg_preference_in(double s, const PerLeg<Vec2>& feet_W,
                                       const PerLeg<bool>& lift_ok) const;
  template <class FT>
  FootholdDecision calculate_in(double t, LegId lt, const PerLeg<Vec2>& feet_W,
                                BasicDecisionTrace<FT>* trace) const;
  /// S1 after area D: O ∩ D (area O relaxed when d.o_relaxed), then for each NLT in preference
  /// order A ∩ B ∩ C, the terrain cut and the selection. Fills `d`; true when found.
  template <class FT>
  bool search_footholds(const BasicStepContext<FT>& c, double s, const FT& r_d, FootholdDecision& d,
                        BasicDecisionTrace<FT>* trace) const;
  /// NLT preference (paper Sec. 3.1): [next leg in the wave sequence, lowest KM, …, highest KM].
  template <class FT>
  std::vector<LegId> nlt_preference(const BasicStepContext<FT>& c, const std::array<LegId, kLegCount>& seq) const;
  /// The pieces of A ∩ B ∩ C ∩ O ∩ D for one NLT over its sampled lift instants (with the
  /// next-lift check and, on straight paths, the side clearance); counts into `a`.
  template <class FT>
  std::vector<BasicConvexRegion<FT>> nlt_pieces(const BasicStepContext<FT>& c, double s, LegId nlt,
                                                const std::array<LegId, kLegCount>& seq,
                                                const std::vector<AreaORing<FT>>& rings, NltAttempt& a,
                                                BasicDecisionTrace<FT>* trace) const;
  /// Runs `fn` with the filtered kernel, or with the exact one when asked to or when the
  /// filtered one cannot decide (counted in stats_).
  template <class Fn>
  auto with_kernel(bool exact_only, Fn fn) const;
  /// The nominal foothold of `leg` in B at path length s (GaitParams::nominal_stroke_front):
  /// on the line along the motion through line_origin_B.
  Vec2 nominal_B(LegId leg, double s) const;
  /// +1 when `leg` is a left leg of the crawl sequence at s (front-left, rear-left), else −1.
  int crawl_side(LegId leg, double s) const;
  /// The area centroid of `leg` in B, moved perpendicular to the motion until it is
  /// side_clearance from the CoM path on the leg's crawl side, when nearer (and still inside).
  Vec2 line_origin_B(LegId leg, double s) const;
  /// The leg expected to follow NLT: next in the wave sequence (wave), else the lower-KM one of
  /// the two legs left (random mode's preference by rising KM; within km_tolerance, the earlier
  /// in the wave sequence).
  template <class FT>
  LegId next_after(const std::array<LegId, kLegCount>& seq, const BasicStepContext<FT>& c, LegId lt, LegId nlt) const;

  const RobotModel& robot_;
  const MotionProfile* motion_;  ///< the path ahead: the constructor's, or the last tick's
  GaitParams params_;
  KernelKind kernel_;
  const Terrain* terrain_;
  std::shared_ptr<const KernelAreas> areas_;
  std::optional<LegId> priority_;
  long twist_revision_ = 0;       ///< the path's twist revision at this tick
  long lift_revision_ = 0;        ///< ... at the last lift
  mutable KernelStats stats_;
};


}  // namespace crawlsim
