// SPDX-License-Identifier: MIT
#include "crawlsim/sim/recorders.hpp"

#include <algorithm>
#include <stdexcept>

#include "crawlsim/gait/path_frame.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/file_bounds.hpp"
#include "crawlsim/sim/timeline_record.hpp"
#include "crawlsim/statics/actuator_sampler.hpp"

namespace crawlsim {

void check_readable(std::size_t bytes, const char* file, const char* remedy) {
  if (bytes > kMaxInputBytes)
    throw UsageError(std::string("the run's ") + file + " would exceed the " + std::to_string(kMaxInputBytes >> 20) +
                     " MiB crawlsim reads back (draw, explain): " + remedy);
}

void EventLog::on_event(const RunEvent& event) {
  lines_.push_back(event_line(event));
  bytes_ += lines_.back().size() + 1;
  check_readable(bytes_, "events.jsonl", "shorten the run or lengthen the control period");
}

TimelineRecorder::TimelineRecorder(const RobotModel& robot, const MotionSource& motion,
                                   const StabilityMonitor& monitor, std::shared_ptr<const KernelAreas> areas,
                                   double arc_sample_step, const ActuatorSampler* actuators,
                                   std::vector<const TimelineColumns*> columns, std::size_t expected_rows)
    : robot_(robot), motion_(motion), monitor_(monitor), areas_(std::move(areas)), arc_sample_step_(arc_sample_step),
      actuators_(actuators), columns_(std::move(columns)) {
  csv_ = timeline_header();
  if (actuators_) csv_ += actuators_->csv_header();
  for (const TimelineColumns* c : columns_) csv_ += c->csv_header();
  csv_ += '\n';
  constexpr std::size_t kBytesPerCell = 24;
  const auto cells = static_cast<std::size_t>(std::count(csv_.begin(), csv_.end(), ',')) + 1;
  csv_.reserve(std::min<std::size_t>(kMaxInputBytes, csv_.size() + expected_rows * cells * kBytesPerCell));
}

void TimelineRecorder::on_sample(const RunSample& sample) {
  const SimState& st = sample.state;
  TimelineRow row;
  row.t = sample.t;
  if (st.transfer) row.transfer_leg = st.transfer->leg;
  row.com_W = motion_.com_at(sample.t);
  row.yaw = motion_.pose_at(sample.t).yaw;
  row.feet_W = st.feet_at(sample.t, robot_.transfer.clearance, robot_.transfer.foot_speed);
  row.contact = st.contact;
  row.stability_margin = monitor_.margin(st, sample.t);
  const MotionProfile& path = motion_.path_ahead();
  const BasicPathFrame<filtered::FT> frame(robot_, path, path.path_length(sample.t), arc_sample_step_,
                                           &areas_->filtered_areas);
  for (LegId leg : kAllLegs)
    if (st.in_contact(leg)) row.km[leg] = frame.km_double(leg, st.foot_W(leg));
  append_timeline_row(csv_, row);
  if (actuators_ && sample.actuators) csv_ += actuators_->csv_fields(*sample.actuators);
  for (const TimelineColumns* c : columns_) c->append_fields(csv_, sample);
  csv_ += '\n';
  check_readable(csv_.size(), "timeline.csv", "sample less often (--sample-period) or shorten the run");
}

namespace {

/// An event of the statics layer (ActuatorPeaks::add hands them over as JSON), typed.
RunEvent actuator_event(const nlohmann::json& e) {
  const std::string kind = e.at("event").get<std::string>();
  const double t = e.at("t").get<double>();
  const LegId leg = parse_leg(e.at("leg").get<std::string>()).value();
  if (kind == "joint_limit")
    return JointLimitEvent{t, leg, e.at("joint").get<std::string>(),
                           e.contains("q") ? std::optional<double>(e.at("q").get<double>()) : std::nullopt,
                           e.at("phase").get<std::string>() == "swing"};
  if (kind == "negative_normal_force") return NegativeNormalForceEvent{t, leg, e.at("fz").get<double>()};
  throw std::logic_error("ActuatorPeaks: an event of no kind events.jsonl records: " + kind);
}

}  // namespace

ActuatorRecorder::ActuatorRecorder(ActuatorPeaks peaks, std::function<void(const RunEvent&)> emit)
    : peaks_(std::move(peaks)), emit_(std::move(emit)) {}

void ActuatorRecorder::on_sample(const RunSample& sample) {
  if (!sample.actuators) return;
  for (const nlohmann::json& e : peaks_.add(*sample.actuators)) emit_(actuator_event(e));
}

}  // namespace crawlsim
