// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The velocity envelope of a gait (docs/model.md, "Body-motion planner"): the highest
/// safe CoM speed per crab angle and path curvature, as `crawlsim envelope` builds it from
/// sweeps and `simulate --envelope` reads it (io/envelope_config.hpp).

#include <string>
#include <vector>

namespace crawlsim {

/// @brief One gait's envelope: a table over crab angle [deg] × path curvature 1/r [1/m] of the
/// highest safe speed [m/s], interpolated bilinearly: linearly in the crab angle, periodic over
/// 360°, and linearly in the curvature, which is clamped to the table's range (a command whose
/// curvature has a sign the table never measured is looked up at its mirror, −κ).
struct EnvelopeTable {
  std::string gait;                     ///< wave or random
  std::vector<double> crab_angles_deg;  ///< strictly increasing, in [0, 360)
  std::vector<double> curvatures;       ///< [1/m], strictly increasing; left turns positive
  std::vector<std::vector<double>> speeds;  ///< speeds[i][j] at crab_angles_deg[i], curvatures[j] [m/s], ≥ 0

  /// The interpolated speed [m/s] at a crab angle [rad] (any value) and curvature [1/m].
  double speed_at(double crab_angle, double curvature) const;
  /// The lowest speed [m/s] over the crab angles from `from` to `to` [rad] (the shorter way
  /// round when |to − from| < 2π, every angle otherwise) at a curvature [1/m].
  double min_speed_between(double from, double to, double curvature) const;
};

/// @brief An envelope file: what it was built from and one table per gait.
struct VelocityEnvelope {
  std::string source;       ///< the sweep or reproduce folder
  double quantile = 0.25;   ///< quantile over starts taken per sweep cell
  std::vector<EnvelopeTable> tables;  ///< one per gait, gaits distinct
  std::string file;         ///< where it was read (messages; empty when built)

  /// The table of a gait, or nullptr.
  const EnvelopeTable* table_for(const std::string& gait) const;
};

/// A crab angle [deg] brought into [0, 360).
double normalized_degrees(double deg);

}  // namespace crawlsim
