// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief The report's sections that compare with the paper: results table, starts, terrain.

#include <map>
#include <string>

#include "crawlsim/report/report_data.hpp"

namespace crawlsim {

/// The files a report writes besides its page, by path: the figures' SVG texts.
using ReportFiles = std::map<std::string, std::string>;

/// "## Results": the table comparing the paper's Fig. 13 and eq. (5) with the sweeps, then the
/// Fig. 13a/b/c figures of the sweeps there are (added to `files`).
std::string results_section(const ReportData& data, ReportFiles& files);
/// "## Starts: capability or luck?" at four crab angles, per free gait, over the starts, and the
/// forward success-rate figure (added to `files`); "" without a spread over starts.
std::string starts_section(const ReportData& data, ReportFiles& files);
/// "## Terrain: forbidden cells": per density, each gait's median highest speed and success rate
/// at the lowest grid speed, where the free gaits beat the periodic one, and terrain.svg.
std::string terrain_section(const ReportData& data, ReportFiles& files);

}  // namespace crawlsim
