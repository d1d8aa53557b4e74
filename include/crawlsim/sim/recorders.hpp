// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crawlsim/sim/run_observer.hpp"
#include "crawlsim/sim/stability_monitor.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"

namespace crawlsim {

struct KernelAreas;
class ActuatorSampler;

/// UsageError when a recorded file of `bytes` would exceed what crawlsim reads back (draw,
/// explain): `file` names it, `remedy` says what to change.
void check_readable(std::size_t bytes, const char* file, const char* remedy);

/// @brief events.jsonl as it grows: one line per event, bounded by what crawlsim reads back.
class EventLog final : public RunObserver {
 public:
  void on_event(const RunEvent& event) override;
  std::vector<std::string> take_lines() { return std::move(lines_); }
  std::size_t bytes() const { return bytes_; }

 private:
  std::vector<std::string> lines_;
  std::size_t bytes_ = 0;
};

/// @brief timeline.csv as it grows: a TimelineRow per sample (with the KMs of paper Sec. 3.1
/// along the path ahead), then the statics layer's columns when the run computes them. Its
/// buffer is reserved for `expected_rows` (address space only: pages are touched as it fills).
class TimelineRecorder final : public RunObserver {
 public:
  TimelineRecorder(const RobotModel& robot, const MotionSource& motion, const StabilityMonitor& monitor,
                   std::shared_ptr<const KernelAreas> areas, double arc_sample_step, const ActuatorSampler* actuators,
                   std::vector<const TimelineColumns*> columns, std::size_t expected_rows);
  void on_sample(const RunSample& sample) override;
  std::string take_csv() { return std::move(csv_); }

 private:
  const RobotModel& robot_;
  const MotionSource& motion_;
  const StabilityMonitor& monitor_;
  std::shared_ptr<const KernelAreas> areas_;
  double arc_sample_step_;
  const ActuatorSampler* actuators_;
  std::vector<const TimelineColumns*> columns_;
  std::string csv_;
};

/// @brief The actuator peaks of summary.json (Fig. 4's layer along the run); the events it finds
/// go to `emit`, typed (JointLimitEvent, NegativeNormalForceEvent).
class ActuatorRecorder final : public RunObserver {
 public:
  ActuatorRecorder(ActuatorPeaks peaks, std::function<void(const RunEvent&)> emit);
  void on_sample(const RunSample& sample) override;
  ActuatorPeaks take_peaks() { return std::move(peaks_); }

 private:
  ActuatorPeaks peaks_;
  std::function<void(const RunEvent&)> emit_;
};

}  // namespace crawlsim
