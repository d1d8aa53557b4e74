// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

struct RobotModel;

/// @brief The eq. (2)+(4) bound of paper Sec. 4 for straight motion at crab angle α
/// (docs/model.md, "Theory per direction").
///
/// The paper derives V_max for forward motion from the stroke l_step and the gap d between a
/// rear leg's foremost and the front leg's rearmost position. Along α both are measured along the
/// unit direction u(α) in B: l_step(α) is the shortest over the legs of the longest chord of the
/// reachable area parallel to u; the legs are paired front/rear as in the crawl sequence of α's
/// sector, and d(α) is the smaller over the two pairs of min(front area·u) − max(rear area·u).
/// Then V = (l_step + d)/(7 t_step) with a = (l − d)/2, l = l_step + t_step·V (eqs. 2, 4), valid
/// while 0 ≤ d ≤ l (a ≥ 0); d ≤ 0 is the Fig. 9 case, eq. (3) V = l_step/(3 t_step); d > l
/// breaks the theory's assumption (no V is given). At a sector border both neighbouring pairings
/// are possible crawl sequences and the larger bound is reported.
struct DirectionalVmax {
  double crab_angle = 0.0;  ///< α [rad]
  double l_step = 0.0;      ///< [m]
  double d = 0.0;           ///< [m]
  double t_step = 0.0;      ///< [s]
  double a = 0.0;           ///< [m], from eq. (4)
  double l = 0.0;           ///< l_step + t_step·V [m] (eq. 2)
  int sector = 0;           ///< crab-angle sector whose pairing gave the bound
  std::optional<double> vmax;  ///< [m/s]; empty when the theory does not apply
  std::string equation;     ///< "(2)+(4)" or "(3)"
  std::string violation;    ///< why the theory does not apply (empty when it does)
};

/// t_step(α) is the transfer time over l_step(α), (l_step + 2h)/v_f, or — when the robot states
/// `transfer.theory_t_step` for its forward stroke — that value scaled by the same ratio.
DirectionalVmax directional_vmax(const RobotModel& robot, double crab_angle);
nlohmann::json directional_vmax_to_json(const DirectionalVmax& v);
std::string format_directional_vmax_text(const DirectionalVmax& v, const std::string& robot_file);

/// The longest chord of a convex counter-clockwise polygon parallel to the unit vector u [m].
double longest_chord(const std::vector<Vec2>& ccw, const Vec2& u);

}  // namespace crawlsim
