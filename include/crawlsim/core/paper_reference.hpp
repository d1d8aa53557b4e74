// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The numbers of Dresscher et al. (SIMPAR 2014) that crawlsim uses or compares against,
/// each written once here. The theory's defaults (vmax), the report's
/// "paper" column and the paper's marks in the Fig. 13 figures all read them from here.
namespace crawlsim::paper {

/// Sec. 4, eq. (5): the use case's stroke l_step [m] (the reachable area's extent along the motion).
inline constexpr double kLStep = 0.51;
/// Sec. 4, eq. (5): the time t_step [s] of one step of length l_step; Sec. 5 gives it as
/// (l_step + 0.2)/5 (0.1 m clearance and 5 m/s foot speed of Sec. 2), rounded to 0.14.
inline constexpr double kTStep = 0.14;
/// Sec. 4, eq. (5): the distance a [m] the CoM can travel while two legs are moved.
inline constexpr double kA = 0.08;
/// Sec. 4, eq. (5) and Sec. 6: the theoretical maximum velocity the paper states [m/s]
/// ((0.51 − 0.08)/(3 · 0.14) = 1.024, "1 m/s").
inline constexpr double kVmax = 1.0;

/// Sec. 5: the length of every simulation run [s] ("simulation runs of 25 s").
inline constexpr double kRunDuration = 25.0;

/// Fig. 13a and Sec. 6: the wave gait's maximum speed straight forward (crab angle 0) [m/s] ...
inline constexpr double kForwardSpeed = 0.4;
/// ... which Sec. 6 calls 40 % of the theoretical maximum [%].
inline constexpr double kForwardPercent = 40.0;
/// Fig. 13a and Sec. 6: the wave gait's best speed [m/s], at crab angle π/4 (Sec. 6: a "lucky
/// coincidence" of the initial conditions) ...
inline constexpr double kBestCrabSpeed = 0.75;
/// ... which Sec. 6 calls 75 % of the theoretical maximum [%] ...
inline constexpr double kBestCrabPercent = 75.0;
/// ... at the crab angle π/4 [deg] ...
inline constexpr double kBestCrabAngleDeg = 45.0;
/// ... written as the paper writes it.
inline constexpr const char* kBestCrabAngleName = "π/4";

/// Fig. 13b, Sec. 6 and the abstract: normal turns walk at least this speed [m/s] ...
inline constexpr double kTurnSpeed = 0.1;
/// ... for turn radii larger than this [m].
inline constexpr double kTurnMinRadius = 0.45;

}  // namespace crawlsim::paper
