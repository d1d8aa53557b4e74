// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/robot/robot_model.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// @brief How the initial stances of a sweep's starts are drawn (docs/model.md "Starts").
/// Start 0 is always the robot config's own stance. Starts 1…count−1 are random stances
/// (`perturb` = 0: each foot uniform in its reachable area shrunk by `margin`) or the config's
/// stance with each foot moved by a random vector of length ≤ `perturb` [m].
struct StartSpec {
  int count = 1;           ///< N: starts per sweep cell (1…limits::kMaxStarts)
  std::uint64_t seed = 0;  ///< S: with the start index, the only input of the random numbers
  double perturb = 0.0;    ///< E [m]; 0: random stances
  double margin = 0.0;     ///< random stances: distance kept from the area boundary [m]

  nlohmann::json to_json() const;
};

/// @brief A counter-based random stream keyed by (seed, start): SplitMix64 over a counter
/// whose origin is a hash of both keys, so a start's numbers never depend on which process,
/// shard or order computes it.
class StartRandom {
 public:
  StartRandom(std::uint64_t seed, int start);
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();

 private:
  std::uint64_t state_;
};

/// @brief The initial feet of one start, in B [m], and how they were found.
struct StartStance {
  int start = 0;
  std::string kind;  ///< "config", "random" or "perturbed"
  std::array<Vec2, kLegCount> feet_B{};
  int draws = 0;  ///< stances drawn until one was accepted (0 for the config's stance)

  nlohmann::json to_json() const;
};

/// The stance of start `start` (0 ≤ start < spec.count). Each foot is drawn until it is in its
/// reachable area (exact) and, for random stances, `margin` inside it; the stance is redrawn
/// until the CoM is inside the support pattern of the four feet eroded by the safety margin
/// (exact). Up to kMaxStanceDraws foot draws in all, then UsageError. The leg-lift rule of the gait
/// is not required: a stance from which the gait cannot start is an answer, not an error.
/// With a `terrain`, a foot drawn on forbidden ground is redrawn too (start 0 is returned as
/// it is: the caller checks it). A perturbed stance of a robot whose initial condition turns
/// with the motion is redrawn until, turned to any direction, its feet are in reach and the CoM
/// is supported (disk tests in double); forbidden ground is checked for forward motion here
/// and for the runs' directions by the caller (check_terrain_for_robot).
StartStance start_stance(const RobotModel& robot, const StartSpec& spec, int start, const Terrain* terrain = nullptr);
inline constexpr int kMaxStanceDraws = 100000;
/// Told (starts drawn, starts in all) after each start while start_stances() draws.
using StanceProgress = std::function<void(int done, int total)>;
/// The stances of starts 0 … spec.count − 1 (`progress` told after each one, when given).
std::vector<StartStance> start_stances(const RobotModel& robot, const StartSpec& spec, const Terrain* terrain = nullptr,
                                       const StanceProgress& progress = {});
/// A StanceProgress that shows "LABEL: drawing starts K/N" on stderr once drawing has taken
/// 100 ms, then at most every 100 ms and when done (many starts on a terrain of many zones).
StanceProgress stderr_stance_progress(const std::string& label);

/// The robot with its initial feet replaced by the stance's. A random stance is explicit feet:
/// it does not turn with the motion (RobotModel::start_com_offset_motion is cleared); the config's
/// stance and a perturbed one do.
RobotModel with_stance(RobotModel robot, const StartStance& stance);

}  // namespace crawlsim
