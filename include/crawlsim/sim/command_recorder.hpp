// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/motion/commanded_motion.hpp"
#include "crawlsim/sim/run_observer.hpp"

namespace crawlsim {

struct RunResult;


/// @brief What a commanded run did against its command (paper Fig. 1's loop): the timeline's
/// reference pose and twist, the body's twist and the controller's wrench at every sample,
/// and summary.json's `command` block — how far the reference clock got (a held clock: the
/// planner stopped the body) and whether it reached the command's end, tracking error, time
/// stopped, the distance and mean speed achieved against the commanded ones (the reference's
/// path length, trapezoids over the samples). The reference and the body at a sample are
/// evaluated once for both of its callbacks (the timeline's columns, then on_sample).
class CommandRecorder final : public RunObserver, public TimelineColumns {
 public:
  /// The source must outlive the recorder; `clamps` is the velocity limiter's count (the
  /// command's entries an envelope slowed, motion/velocity_limiter.hpp), summary's `clamps`.
  explicit CommandRecorder(const CommandedMotion& source, int clamps = 0) : source_(source), clamps_(clamps) {}
  void on_start() override;
  void on_sample(const RunSample& sample) override;
  void on_event(const RunEvent& event) override;
  std::string csv_header() const override;
  void append_fields(std::string& out, const RunSample& sample) const override;
  /// The `command` block for a run that ended as `r` says.
  nlohmann::json summary(const RunResult& r) const;

 private:
  /// The reference and the body state at one sample instant.
  struct AtSample {
    double t = 0.0;
    ReferenceSample ref;
    BodyState body;
  };
  /// They at t: those of the sample being recorded when it is at t, else computed (and kept
  /// until on_sample of that sample has used them).
  const AtSample& at_sample(double t) const;

  const CommandedMotion& source_;
  mutable std::optional<AtSample> at_;
  bool started_ = false;
  double last_t_ = 0.0, last_ref_speed_ = 0.0, last_speed_ = 0.0;
  double ref_distance_ = 0.0, max_error_ = 0.0, stopped_ = 0.0;
  int clamps_ = 0;
  int shifts_ = 0;
};

}  // namespace crawlsim
