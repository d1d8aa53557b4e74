// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "crawlsim/sim/run_events.hpp"
#include "crawlsim/sim/sim_state.hpp"

namespace crawlsim {

struct ActuatorSample;

/// @brief The state at one sample instant (every SimOptions::sample_period), as observers see
/// it: the state machine's state and, when the run computes them, the statics layer's forces
/// and joints. Its references are valid during the observer's callback only.
struct RunSample {
  double t = 0.0;  ///< [s]
  const SimState& state;
  const ActuatorSample* actuators = nullptr;
};

/// @brief Something that records a run as it goes (timeline, events, actuator peaks): it
/// receives typed samples and events from the simulation loop and owns what it writes. What
/// a callback receives lives only during the call: an observer copies what it keeps.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_sample(const RunSample&) {}
  virtual void on_event(const RunEvent&) {}
};

/// @brief Columns a caller's observer adds to timeline.csv, after the statics layer's.
class TimelineColumns {
 public:
  virtual ~TimelineColumns() = default;
  /// The header's cells, each preceded by a comma.
  virtual std::string csv_header() const = 0;
  /// The sample's cells, each preceded by a comma.
  virtual void append_fields(std::string& out, const RunSample& sample) const = 0;
};

}  // namespace crawlsim
