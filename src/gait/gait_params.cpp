// SPDX-License-Identifier: MIT
#include "crawlsim/gait/gait_params.hpp"

namespace crawlsim {

std::string gait_mode_name(GaitMode m) { return m == GaitMode::Wave ? "wave" : "random"; }

std::string tie_break_name(TieBreak t) {
  return t == TieBreak::NearestNominal ? "nearest-nominal" : "lexicographic";
}

}  // namespace crawlsim
