// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The record of timeline.csv (docs/outputs.md): one TimelineRow per sample, its writer
/// (timeline_header, append_timeline_row) and its reader (read_timeline), which reads the
/// table through TimelineCells, the view the io layer implements (io/run_reader.hpp).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/core/per_leg.hpp"

namespace crawlsim {

/// @brief One row of timeline.csv: the state machine, the CoM, the feet, the stability margin
/// and each stance foot's kinematic margin at one sample instant. The statics layer's columns
/// (forces, joints: ActuatorSampler::csv_header) follow it in the file.
struct TimelineRow {
  double t = 0.0;                       ///< [s]
  std::optional<LegId> transfer_leg;    ///< S2 (a leg in the air) when set, else S0
  Vec2 com_W{0.0, 0.0};                 ///< [m]
  double yaw = 0.0;                     ///< [rad]
  PerLeg<Vec2> feet_W;                  ///< [m]; a swing foot on its Fig. 3 profile
  PerLeg<bool> contact;
  double stability_margin = 0.0;        ///< [m], minus the safety margin
  PerLeg<std::optional<double>> km;     ///< KM of each stance foot [m]
};

/// The header line's columns of TimelineRow, without newline.
std::string timeline_header();
/// Appends the row's cells ("%.17g" numbers, so that they read back bit-exact), without newline.
void append_timeline_row(std::string& out, const TimelineRow& row);

/// @brief One sample of timeline.csv as read back: its TimelineRow and, of the statics layer's
/// columns and a commanded run's, those the drawings plot (nothing where the file has no such
/// column or the cell is empty).
struct TimelineSample {
  TimelineRow row;
  PerLeg<std::optional<double>> fz;                ///< <leg>_fz, normal force [N]
  PerLeg<std::vector<std::optional<double>>> tau;  ///< <leg>_tau<k>, k = 1..RunTimeline::joints [N·m]
  std::optional<Vec2> ref_W;                       ///< ref_x, ref_y: a commanded run's reference CoM [m]
};

/// @brief A run's timeline.csv: its samples and which of the statics layer's and a commanded
/// run's columns it has.
struct RunTimeline {
  std::vector<TimelineSample> samples;
  bool forces = false, torques = false;
  std::size_t joints = 0;  ///< the most <leg>_tau<k> columns of a leg
  bool reference = false;  ///< it has ref_x and ref_y (sim/command_recorder.hpp), in every sample
};

/// @brief timeline.csv as read_timeline asks for its cells (columns by name). The io layer
/// implements it over its CSV table (io/run_reader.hpp), so that a cell is checked against
/// docs/configs.md's bounds and every problem is a ConfigError naming `file:line` and the column.
class TimelineCells {
 public:
  virtual ~TimelineCells() = default;
  virtual const std::string& file() const = 0;
  virtual std::size_t rows() const = 0;
  virtual std::optional<std::size_t> find(const std::string& name) const = 0;  ///< a column, when the header has it
  virtual std::size_t column(const std::string& name) const = 0;               ///< ConfigError when it has not
  virtual std::string text(std::size_t row, std::size_t col) const = 0;
  virtual double time(std::size_t row, std::size_t col) const = 0;        ///< an instant of a run [s]
  virtual double coordinate(std::size_t row, std::size_t col) const = 0;  ///< a position in W [m]
  virtual std::optional<double> coordinate_or_empty(std::size_t row, std::size_t col) const = 0;
  virtual double number(std::size_t row, std::size_t col) const = 0;  ///< a finite number
  virtual std::optional<double> number_in_or_empty(std::size_t row, std::size_t col, double lo, double hi,
                                                   const char* unit) const = 0;
  /// ConfigError about the cell (row, col).
  [[noreturn]] void fail(std::size_t row, std::size_t col, const std::string& problem) const {
    raise(row, col, problem);
    throw std::logic_error("TimelineCells::raise returned");
  }

 private:
  virtual void raise(std::size_t row, std::size_t col, const std::string& problem) const = 0;  ///< throws the ConfigError
};

/// The samples of a timeline.csv: every TimelineRow column is required, times must not
/// decrease; the statics layer's `<leg>_fz` and `<leg>_tau<k>` are read where present
/// (|value| <= 1e12), and a commanded run's `ref_x`, `ref_y` where both are (positions in W,
/// no empty cell). ConfigError for a malformed cell or a file with no samples.
RunTimeline read_timeline(const TimelineCells& cells);

}  // namespace crawlsim
