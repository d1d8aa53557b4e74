// SPDX-License-Identifier: MIT
#pragma once

#include <nlohmann/json.hpp>

#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/sim/run_observer.hpp"

namespace crawlsim {

struct RunResult;

/// A commanded body slower than this [m/s] counts as stopped in summary.json's time_stopped_s.
inline constexpr double kStoppedSpeed = 0.005;

/// @brief What a commanded run did against its command (paper Fig. 1's loop): the timeline's
/// reference pose and twist, the body's twist and the controller's wrench at every sample,
/// and summary.json's `command` block — tracking error, time stopped, the distance and mean
/// speed achieved against the commanded ones (the reference's path length, trapezoids over
/// the samples).
class CommandRecorder final : public RunObserver, public TimelineColumns {
 public:
  /// The source must outlive the recorder.
  explicit CommandRecorder(const CommandedMotion& source) : source_(source) {}
  void on_sample(const RunSample& sample) override;
  std::string csv_header() const override;
  void append_fields(std::string& out, const RunSample& sample) const override;
  /// The `command` block for a run that ended as `r` says.
  nlohmann::json summary(const RunResult& r) const;

 private:
  const CommandedMotion& source_;
  bool started_ = false;
  double last_t_ = 0.0, last_ref_speed_ = 0.0, last_speed_ = 0.0;
  double ref_distance_ = 0.0, max_error_ = 0.0, stopped_ = 0.0;
};

}  // namespace crawlsim
