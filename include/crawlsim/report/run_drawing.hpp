// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace crawlsim {

/// @brief Drawings of a `simulate` folder: DIR/run.svg, the top view of the whole run
/// (footprints in sequence, the support pattern at each lift-off, the CoM path, the failure
/// point and reason), and DIR/gait.svg, the gait diagram (lifted intervals per leg over time)
/// with the stability margin and the legs' KM underneath, then — when the timeline has them —
/// the normal forces and the joint torques per leg (the outputs of Fig. 4's components 1 and 5).
/// Both written atomically.
void draw_run(const std::string& dir);
/// Removes DIR/run.svg and DIR/gait.svg (drawings of an older run that a new run replaced).
void remove_run_drawings(const std::string& dir);

}  // namespace crawlsim
