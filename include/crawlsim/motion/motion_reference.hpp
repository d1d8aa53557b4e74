// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The commanded reference over time (paper Fig. 1), built from a CommandSpec.

#include <memory>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/motion/command_spec.hpp"

namespace crawlsim {

/// @brief The reference the impedance controller tracks (paper Fig. 1), in W, at time t [s].
struct ReferenceSample {
  Vec2 com_W{0.0, 0.0};  ///< reference CoM [m]
  double yaw = 0.0;      ///< reference yaw [rad]
  Vec2 v_W{0.0, 0.0};    ///< reference CoM velocity [m/s]
  double yaw_rate = 0.0;  ///< [rad/s]
  Vec2 a_W{0.0, 0.0};    ///< feed-forward acceleration [m/s²]
  double yaw_acc = 0.0;  ///< feed-forward yaw acceleration [rad/s²]
};

/// @brief A reference pose and twist as a function of time; v and a are the exact time
/// derivatives of the pose (docs/configs.md, "Commanded motion").
class MotionReference {
 public:
  virtual ~MotionReference() = default;
  /// Any t >= 0 (t < 0 is taken as 0); constant after end_time().
  virtual ReferenceSample at(double t) const = 0;
  /// [s] when the reference comes to rest for good (+inf: never).
  virtual double end_time() const = 0;
};

/// What a commanded motion file says, plus the start pose it is built from.
std::unique_ptr<MotionReference> make_reference(const CommandSpec& spec, const Vec2& start_com_W, double start_yaw);

}  // namespace crawlsim
