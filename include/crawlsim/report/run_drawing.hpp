// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crawlsim {

/// @brief Drawings of a `simulate` folder: DIR/run.svg, the top view of the whole run
/// (footprints in sequence, the support pattern at each lift-off, the CoM path, the failure
/// point and reason), and DIR/gait.svg, the gait diagram (lifted intervals per leg over time)
/// with the stability margin and the legs' KM underneath, then — when the timeline has them —
/// the normal forces and the joint torques per leg (the outputs of Fig. 4's components 1 and 5).
/// Both written atomically.
void draw_run(const std::string& dir);

/// @brief The texts of a run folder's three files (io/run_writer.hpp writes them).
struct RunTexts {
  std::string timeline_csv;
  std::string events_jsonl;
  std::string summary_json;
};
/// The drawings of draw_run() made from a run's texts, as (DIR/run.svg, DIR/gait.svg) files to
/// write; messages about the texts name them as the files of DIR.
std::vector<std::pair<std::string, std::string>> run_drawings(const std::string& dir, const RunTexts& texts);
/// Removes DIR/run.svg and DIR/gait.svg (drawings of an older run that a new run replaced).
void remove_run_drawings(const std::string& dir);

}  // namespace crawlsim
