// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/core/per_leg.hpp"

namespace crawlsim {

/// @brief One row of timeline.csv (docs/outputs.md): the state machine, the CoM, the feet, the
/// stability margin and each stance foot's kinematic margin at one sample instant. The
/// statics layer's columns (forces, joints) follow it in the file.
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
/// Appends the row's cells ("%.17g" numbers), without newline.
void append_timeline_row(std::string& out, const TimelineRow& row);

}  // namespace crawlsim
