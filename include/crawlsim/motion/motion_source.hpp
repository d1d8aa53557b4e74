// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include "crawlsim/motion/body_state.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// @brief Where the body's motion comes from, handed to the simulation loop as data over time
/// (towr's base-motion holder is the model): the BodyState at each instant, and the path
/// ahead as the gait must predict it now. Implemented by PrescribedMotion (Fig. 12's
/// closed-form motions, whose future is known); a source whose future is unknown (a
/// commanded moving mass) hands the gait an ArcPrediction built from its current state.
class MotionSource {
 public:
  virtual ~MotionSource() = default;
  /// Back to t = 0 (a new run).
  virtual void reset() = 0;
  /// Moves the source to time t [s] (never earlier than the last call since reset()) and
  /// returns the body state there.
  virtual BodyState advance_to(double t) = 0;
  /// The path the gait predicts from (PathFrame's motion) at the current instant.
  virtual const MotionProfile& path_ahead() const = 0;
};

/// @brief The paper's prescribed motions (Sec. 5, Fig. 12) as a motion source: the body
/// follows the profile exactly, at its speed from t = 0, and the path ahead is the profile.
class PrescribedMotion final : public MotionSource {
 public:
  PrescribedMotion(const MotionSpec& spec, const Vec2& com_B, double com_height_m);
  void reset() override {}
  BodyState advance_to(double t) override;
  const MotionProfile& path_ahead() const override { return *profile_; }
  const MotionProfile& profile() const { return *profile_; }

 private:
  std::unique_ptr<MotionProfile> profile_;
  double com_height_m_;
};

}  // namespace crawlsim
