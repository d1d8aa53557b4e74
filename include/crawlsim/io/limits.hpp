// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/gait/gait_params.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {
class JsonNode;
}

namespace crawlsim::limits {

/// @brief The bounds every input number is checked against (docs/configs.md, "Bounds"): within
/// them every derived quantity is finite, every run ends, and the work per decision and the
/// memory of a run are bounded. Readers (configs, specs) and the CLI use these constants only.
inline constexpr double kMaxLength = 100.0;          ///< any coordinate or length in B [m]
inline constexpr double kMaxWorldCoordinate = 1e5;  ///< a foot or CoM position in W [m] (state files, events)
inline constexpr double kMinFootSpeed = 1e-3;        ///< transfer.foot_speed [m/s]
inline constexpr double kMaxFootSpeed = 1e3;
inline constexpr double kMinTStep = 1e-4;            ///< theory_t_step, vmax --t-step [s]
inline constexpr double kMaxTStep = 1e3;
inline constexpr double kMinSpeed = 1e-4;            ///< body speed [m/s]
inline constexpr double kMaxSpeed = 10.0;
inline constexpr double kMinRadius = 1e-3;           ///< turn radius [m]
inline constexpr double kMaxRadius = 1e4;
inline constexpr double kMaxAngle = 6.283185307179586;  ///< |angle| [rad] (360°)
inline constexpr double kMinDuration = 1e-3;         ///< run length [s]
inline constexpr double kMaxDuration = 3600.0;
inline constexpr double kMinPeriod = 1e-4;           ///< sample and control period [s]
inline constexpr double kMaxSamplePeriod = 60.0;
inline constexpr double kMaxControlPeriod = 1.0;
inline constexpr double kMaxSamples = 1e6;           ///< duration / sample period (timeline rows)
inline constexpr double kMaxTicks = 1e7;             ///< duration / control period
inline constexpr int kMaxAreaVertices = 64;          ///< vertices of a reachable area
inline constexpr double kMinAreaSize = 1e-6;         ///< area of a reachable-area polygon [m²]
inline constexpr int kMaxArcSegments = 60;           ///< three-dof arc_segments (<= 63 vertices)
inline constexpr int kMaxDiskVertices = 64;
inline constexpr int kMaxLiftSamples = 64;
inline constexpr int kMaxORings = 32;
inline constexpr int kMaxLiftRingWork = 256;         ///< lift_samples × o_rings
inline constexpr int kMaxLookahead = 16;
inline constexpr double kMinBodyMass = 1e-6;        ///< body.mass, --mass [kg]
inline constexpr double kMaxBodyMass = 1e6;         ///< [kg]
inline constexpr double kMaxInertia = 1e6;          ///< |an inertia tensor entry| [kg·m²]
inline constexpr std::size_t kMaxNameLength = 256;  ///< a joint or link name [characters]
inline constexpr std::size_t kMaxUrdfElements = 10000;  ///< <link>, and <joint>, elements of a URDF (each; counted before parsing)
inline constexpr double kMinComHeight = 1e-6;       ///< --com-height [m]
inline constexpr int kMaxJointNames = 64;            ///< joint names of a robot's legs together (a checkpoint's torques)
inline constexpr double kMinArcStep = 1e-3;          ///< arc_sample_step [m]
inline constexpr double kMaxArcStep = 1.0;
inline constexpr double kMaxPieceArea = 1.0;         ///< min_piece_area [m²]
inline constexpr long kMaxGridValues = 100000;       ///< values on one grid axis
inline constexpr long kMaxGridRuns = 1000000;        ///< runs of one sweep
inline constexpr int kMaxJobs = 256;                 ///< sweep worker processes
inline constexpr double kMinTerrainCell = 0.01;      ///< terrain cells [m]
inline constexpr double kMaxTerrainCell = 10.0;
inline constexpr double kMaxTerrainDensity = 0.9;    ///< fraction of forbidden cells
inline constexpr double kMinTerrainClearance = 1e-6;  ///< [m]: > 0, so a foothold never lies on a zone's closed boundary
inline constexpr double kMaxTerrainClearance = 0.1;
inline constexpr long kMaxTerrainVertices = 100000;   ///< all rings of a terrain file together
inline constexpr double kMaxTerrainCellsAcross = 200.0;  ///< the robot's reach / cell size
inline constexpr int kMaxTerrainZones = 10000;
inline constexpr int kMaxZoneHoles = 16;
inline constexpr int kMaxTerrainSeeds = 1000;        ///< --terrain-seeds
inline constexpr int kMaxStarts = 10000;             ///< --starts: starts per sweep cell
inline constexpr double kMaxCommandSpeed = 2.0;      ///< commanded motion: speed, |v| of a stream row [m/s]
inline constexpr double kMaxCommandYawRate = 2.0;    ///< commanded |yaw rate| [rad/s]
inline constexpr double kMinCommandRadius = 0.05;    ///< segment radius_m [m]
inline constexpr double kMinCommandAccel = 1e-3;     ///< accel_mps2 [m/s²]
inline constexpr double kMaxCommandAccel = 100.0;
inline constexpr double kMinCommandYawAccel = 1e-3;  ///< yaw_accel_deg_s2, as [rad/s²]
inline constexpr double kMaxCommandYawAccel = 100.0;
inline constexpr std::size_t kMaxCommandItems = 10000;  ///< segments, waypoints or stream rows
inline constexpr std::size_t kMaxEnvelopeAxis = 10000;  ///< crab angles or curvatures of an envelope table
inline constexpr std::size_t kMaxEnvelopeCells = 1000000;  ///< crab angles × curvatures of an envelope table
inline constexpr double kMaxSeed = 9007199254740991.0;  ///< --seed: 0 … 2^53 − 1 (exact in JSON)

/// A point [x, y] in W with both coordinates within ±kMaxWorldCoordinate (ConfigError otherwise).
Vec2 world_point(const JsonNode& n);

/// "between LO and HI", the bounds as printed in messages.
std::string range_text(double lo, double hi);

/// @brief Checks the quantities derived from one run's inputs: duration / sample period
/// (timeline rows) and duration / control period (ticks). `where` names the source in the
/// message (a file or "command line"); throws UsageError.
void check_run_work(const MotionSpec& motion, const GaitParams& gait, double sample_period, const std::string& where);

}  // namespace crawlsim::limits
