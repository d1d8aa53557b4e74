// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief `crawlsim envelope`: a VelocityEnvelope built from a sweep folder's max_velocity.csv,
/// or from the crab, turn and crab-turn sweeps of a reproduce folder (docs/model.md,
/// "Body-motion planner").

#include <array>
#include <string>

#include "crawlsim/experiment/max_velocity_record.hpp"
#include "crawlsim/motion/velocity_envelope.hpp"

namespace crawlsim {

/// @brief What `crawlsim envelope` takes from the sweeps.
struct EnvelopeBuildParams {
  /// The quantile over starts taken per sweep cell, in [0, 1]: 0.25, the first quartile (three
  /// starts in four walk at that speed).
  double quantile = 0.25;
};

/// The quantile q of a row's highest successful speed over starts [m/s]: `max_success_speed_mps`
/// for a row of one sample; with starts, linear between the five columns min, q1, median, q3,
/// max at p = 0, ¼, ½, ¾, 1 (R's type 7 over them; exact at the five, and for every q when
/// there are 5 samples).
double row_quantile(const MaxVelocityRow& row, double q);

/// The envelope of every free gait of the folder `dir` (the periodic gait's rows are skipped: it
/// cannot run commanded motions). Crab rows are measurements at (their crab angle, curvature
/// 0); turn and crab-turn rows, which start at crab angle 0 on their circle, at (0°, ±1/r), left
/// positive. The axes are the measured crab angles (in [0, 360)) and curvatures, values within
/// kGridTolerance one node; a node measured more than once takes the lowest value; a node not
/// measured takes the lowest measured value that shares its crab angle or its curvature.
/// ConfigError naming the file (and line) for a missing folder or max_velocity.csv, a malformed
/// one, a terrain sweep or a folder without rows of a free gait.
VelocityEnvelope build_envelope(const std::string& dir, const EnvelopeBuildParams& params);

}  // namespace crawlsim
