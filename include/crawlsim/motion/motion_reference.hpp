// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief The reference the impedance controller tracks (paper Fig. 1), in W, at time t [s].
struct ReferenceSample {
  Vec2 com_W{0.0, 0.0};
  double yaw = 0.0;       ///< reference pose [m], [rad]
  Vec2 v_W{0.0, 0.0};
  double yaw_rate = 0.0;  ///< reference twist [m/s], [rad/s]
  Vec2 a_W{0.0, 0.0};
  double yaw_acc = 0.0;   ///< feed-forward [m/s²], [rad/s²]
};

/// @brief A commanded motion as a reference over time: segments, a path or a command stream.
class MotionReference {
 public:
  virtual ~MotionReference() = default;
  /// The reference at t ≥ 0 [s]; constant after the end.
  virtual ReferenceSample at(double t) const = 0;
  /// [s] when the reference comes to rest for good (+inf: never).
  virtual double end_time() const = 0;
};

}  // namespace crawlsim
