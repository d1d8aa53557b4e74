// SPDX-License-Identifier: MIT
#pragma once

namespace crawlsim {

/// @file
/// @brief Named tolerances of the simulation loop's clock and schedule, in one place. The
/// gait's own tolerances (KM ties, near-tie distances, the arc sampling's slack) are gait
/// settings or named where they act (docs/model.md, "Ties"); containment and orientation
/// decisions are exact (geometry/exact.hpp).

/// A run's failure instant is bisected to this width [s] (paper Sec. 5: the instant a stance
/// foot leaves its reach or the CoM its support pattern).
inline constexpr double kFailureTimeResolution = 1e-12;
/// At most this many bisection halvings (60 halve any interval of a 1-h run below 1e-12 s).
inline constexpr int kFailureBisectionSteps = 60;
/// Timeline samples due within this of an interval's end [s] are taken in it (sample instants
/// are k·period, rounded).
inline constexpr double kSampleTimeSlack = 1e-12;
/// A run folder's timeline reaches the run's end when its last sample is at most one sample
/// period before the end and not after it, both up to this fraction of the period (sample
/// instants are k·period, rounded; `draw` and `explain --run` check it).
inline constexpr double kSamplePeriodSlack = 1e-9;
/// The periodic gait's touchdown and next lift coincide in exact arithmetic; a touchdown this
/// close after the next scheduled lift [s] comes first.
inline constexpr double kPeriodicScheduleSlack = 1e-9;

/// A crab angle within this of a sector border [quarter turns] belongs to the sector
/// counter-clockwise of it (docs/model.md, "Wave sequence").
inline constexpr double kSectorBorder = 1e-9;

/// How far along the path [m] the kinematic margin KM is searched. A stance foot still in
/// reach after this much CoM travel (on a turn, a foot near the turn's centre can stay in
/// reach for good) gets KM = kKmHorizon; every decision compares KMs below it (docs/model.md,
/// "Kinematic margin").
inline constexpr double kKmHorizon = 4.0;

/// Two values of a sweep grid (speeds [m/s], crab angles [rad], radii [m], densities) this
/// close are one grid point: grids are built by repeated addition, so a value looked up
/// from a table equals its grid point only up to rounding.
inline constexpr double kGridTolerance = 1e-9;
/// A figure's axis ticks run to the axis end, reached by repeated addition, within this [the
/// axis' unit].
inline constexpr double kAxisTickSlack = 1e-9;
/// An event this close after an asked instant [s] is at it (explain --time).
inline constexpr double kEventTimeSlack = 1e-12;

/// A reference slower than this [m/s] is at rest (its first motion, a heading of its own).
inline constexpr double kRestSpeed = 1e-6;
/// A commanded body slower than this [m/s] is predicted straight along the last direction it
/// moved in faster, at its own speed but at least kCreepSpeed (the direction of a body coming to
/// rest is noise).
inline constexpr double kPredictionRestSpeed = 0.01;
/// A commanded run ends when its command has ended and the body rests within this of the
/// reference [m] (CommandedMotion::at_end).
inline constexpr double kRestLead = 1e-3;
/// The least speed [m/s] of the path the gait predicts for a body at rest (its KMs then last
/// kilometres of time, and no leg is pressed to lift).
inline constexpr double kCreepSpeed = 1e-3;
/// Path curvatures and yaw rates per metre below this [1/m] (a radius of 10⁶ m) are predicted
/// as a straight walk, above kMaxPredictedCurvature (0.05 m) they are cut to it.
inline constexpr double kStraightCurvature = 1e-6;
inline constexpr double kMaxPredictedCurvature = 20.0;
/// A commanded source may be advanced this far past its horizon [s] (the loop's event instants
/// are sums of periods, rounded).
inline constexpr double kHorizonSlack = 1e-9;

/// A commanded body's velocity has changed (paper Sec. 3.1, S0) when it departs from the arc
/// predicted at the last change by more than this [m/s], or its yaw rate by kYawRateChange [rad/s].
inline constexpr double kTwistChange = 0.01;
inline constexpr double kYawRateChange = 0.01;

/// Room [m] a guard's body shift keeps beyond the safety and CoM margins between the CoM and the
/// support triangle's edges (sim/motion_guard.hpp).
inline constexpr double kGuardMargin = 0.01;
/// A commanded run's reference clock this close below the run's end [s] kept pace with it (the
/// planner never held it; the clock is a sum of controller periods, rounded): run.svg's title.
inline constexpr double kReferenceClockSlack = 1e-9;
/// A commanded body slower than this [m/s] counts as stopped in summary.json's time_stopped_s.
inline constexpr double kStoppedSpeed = 0.005;

/// The guard shifts a stopped body that has stood at rest this many control ticks unable to
/// resume, over at least kMinShiftDuration [s], at most kMaxShiftsPerStop times per stop.
inline constexpr int kShiftIdleTicks = 60;
inline constexpr int kMaxShiftsPerStop = 4;
/// The guard's rehearsals (sim/rehearsal.hpp): every kReplanPeriod [s] it rehearses the next
/// kRehearsalHorizon [s] at each reference-clock rate of kGuardRates in turn and takes the
/// first that holds. The rates fall by ¼ of the command down to ½ and by ⅛ below: the gait's
/// safety is not monotone in speed (a wave gait walking at ¼ of a crab command may deadlock,
/// stepping two legs only, where ⅜ walks on), so halving alone skips the rates that hold.
inline constexpr double kRehearsalHorizon = 1.5;
inline constexpr double kReplanPeriod = 0.125;
inline constexpr double kGuardRates[] = {1.0, 0.75, 0.5, 0.375, 0.25, 0.125, 0.0};
inline constexpr double kMinShiftDuration = 0.3;

}  // namespace crawlsim
