// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The report page of a report folder (report.md, report.html and its figures).

#include <string>

#include "crawlsim/report/report_data.hpp"
#include "crawlsim/report/report_figures.hpp"

namespace crawlsim {

/// Renders DIR/report.md and DIR/report.html (HTML by cmark-gfm from the Markdown) with
/// DIR/robot.svg (top view of the robot the sweeps ran), DIR/fig13{a,b,c}.svg, with starts
/// DIR/success_forward.svg and with a terrain/ sweep DIR/terrain.svg, from
/// DIR/{crab,turn,crab-turn,terrain}/{max_velocity,success_rate}.csv, sweep-spec.json,
/// provenance.json and DIR/vmax.json; panels whose sweep is missing are left out. Everything but
/// the "Provenance" section is a function of the results. Of these six figures, one the report
/// no longer draws (its sweep is gone) is removed when it is a regular file (not a symlink), so
/// that the folder holds only the figures the report shows. Returns the path of report.html.
std::string write_report(const std::string& dir);

}  // namespace crawlsim
