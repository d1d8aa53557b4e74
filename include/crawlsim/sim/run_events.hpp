// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The record of events.jsonl (docs/outputs.md): its typed events, their writer
/// (event_line) and their reader (read_event), which reads a line through EventFields, the
/// view the io layer implements (io/run_reader.hpp).

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/sim/body_planner.hpp"

namespace crawlsim {

/// @brief A foot leaves the ground (S2 begins): from where, to which foothold, landing when.
struct LiftEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  Vec2 from_W{0.0, 0.0}, to_W{0.0, 0.0};
  double touchdown_t = 0.0;
};

/// @brief A foot lands (S2 ends) and is a support leg again.
struct TouchdownEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  Vec2 at_W{0.0, 0.0};
};

/// @brief One S1 attempt (decision event). From the simulator it borrows the gait generator's
/// decision (valid during the observer's callback only); read back from a file it owns it
/// (`decision` points into `owned`). The file does not record `blocked_by_terrain`.
struct DecisionEvent {
  explicit DecisionEvent(const FootholdDecision* borrowed) : decision(borrowed) {}
  explicit DecisionEvent(std::shared_ptr<const FootholdDecision> read) : decision(read.get()), owned(std::move(read)) {}
  const FootholdDecision* decision;
  std::shared_ptr<const FootholdDecision> owned;
};

/// @brief The run's end: success at the duration, or the failure with its reason and leg.
struct EndEvent {
  double t = 0.0;
  bool success = true;
  std::string reason;
  std::optional<LegId> leg;
};

/// @brief A joint of a three-dof leg leaves its limits (at angle q [rad]), or `joint` is
/// "reach": the foot is beyond the links (no q). The statics layer finds it
/// (ActuatorPeaks::add); one event per excursion.
struct JointLimitEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  std::string joint;
  std::optional<double> q;
  bool swing = true;  ///< the foot is in the air (phase "swing"), else in stance
};

/// @brief A stance foot's normal force turns negative (robots with a mass): the ground would
/// have to pull it [N]. One event per episode.
struct NegativeNormalForceEvent {
  double t = 0.0;
  LegId leg = LegId::LF;
  double fz = 0.0;
};

/// @brief A body-motion planner changed course (commanded runs, sim/body_planner.hpp):
/// `action` stop, resume or shift, and why.
struct PlannerEvent {
  double t = 0.0;
  PlannerAction action = PlannerAction::Stop;
  std::string reason;
};

/// @brief What happened during a run, one value per line of events.jsonl (docs/outputs.md).
using RunEvent = std::variant<LiftEvent, TouchdownEvent, DecisionEvent, EndEvent, JointLimitEvent, NegativeNormalForceEvent,
                              PlannerEvent>;

/// The events.jsonl line of an event (one JSON document, no newline; keys sorted).
std::string event_line(const RunEvent& event);
/// The instant of an event [s].
double event_time(const RunEvent& event);

/// @brief One line of events.jsonl as read_event asks for its fields (by key). The io layer
/// implements it over its JSON reader (io/run_reader.hpp: for_each_event), so that a field is
/// checked against docs/configs.md's bounds and every problem is a ConfigError naming
/// `file:line` and the field's JSON pointer; the record only says which fields an event has.
class EventFields {
 public:
  virtual ~EventFields() = default;
  virtual bool has(const char* key) const = 0;
  virtual bool is_null(const char* key) const = 0;      ///< the field is present and null
  virtual std::string text(const char* key) const = 0;  ///< a string
  virtual bool flag(const char* key) const = 0;         ///< true or false
  virtual double time(const char* key) const = 0;       ///< an instant of a run [s]
  virtual double number(const char* key) const = 0;     ///< a finite number
  virtual int count(const char* key) const = 0;         ///< a whole number >= 0
  virtual LegId leg(const char* key) const = 0;         ///< LF, RF, RR or LR
  virtual Vec2 point(const char* key) const = 0;        ///< [x, y] in W [m]
  virtual std::unique_ptr<EventFields> object(const char* key) const = 0;
  virtual std::vector<std::unique_ptr<EventFields>> objects(const char* key) const = 0;  ///< an array of objects
  /// ConfigError about the field `key`.
  [[noreturn]] void fail(const char* key, const std::string& problem) const {
    raise(key, problem);
    throw std::logic_error("EventFields::raise returned");
  }

 private:
  virtual void raise(const char* key, const std::string& problem) const = 0;  ///< throws the ConfigError
};

/// The event of one events.jsonl line: `event` and `t` first, then the kind's own fields (a
/// field event_line leaves out is not read: `P` of a decision that found none; a decision
/// without `area_o`, as older files have it, is strict). Of a line event_line wrote,
/// event_line(read_event(line)) is that line again: every double is read back bit-exact.
RunEvent read_event(const EventFields& line);

}  // namespace crawlsim
