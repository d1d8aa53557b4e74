// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The report's figures: Fig. 13a/b/c, success rates over starts, terrain densities.

#include <string>
#include <vector>

#include "crawlsim/report/report_data.hpp"

namespace crawlsim {

/// Success rate over starts against speed at one crab angle [rad], one line per gait.
/// `duration` labels the runs' length ("25 s").
std::string success_rate_figure(const std::vector<SuccessRateRow>& rows, double crab_angle, const std::string& title,
                                const std::string& duration);

/// Fig. 13a: maximum speed against crab angle, polar, both gaits, V_max circle, paper values.
/// With a non-empty `curve` the theory is drawn as V_max(α), else as eq. (4)'s circle.
std::string polar_speed_figure(const std::vector<MaxVelocityRow>& rows, double vmax, const VmaxCurve& curve = {});
/// Fig. 13b/c: maximum speed against turn radius, both gaits, the paper's finding marked.
std::string radius_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::string& title, bool mark_paper_turns);

/// Terrain sweeps (docs/model.md, "Terrain"): against the forbidden-cell density, per gait, the
/// median (quartile band) of the highest successful speed and the fraction of samples (terrain
/// seeds × starts) that walk at the lowest grid speed.
std::string terrain_speed_figure(const std::vector<MaxVelocityRow>& rows, const std::vector<SuccessRateRow>& success,
                                 const std::string& duration);

}  // namespace crawlsim
