// SPDX-License-Identifier: MIT
#include "crawlsim/sim/failure.hpp"

namespace crawlsim {

std::string_view failure_message(FailureKind kind) {
  switch (kind) {
    case FailureKind::StanceOutOfReach: return "stance foot left its reachable area";
    case FailureKind::ComOutsideSupport: return "CoM left the support pattern";
    case FailureKind::LandedOutOfReach: return "foot landed outside its reachable area";
    case FailureKind::LandedForbidden: return "foot landed in a forbidden zone";
    case FailureKind::PeriodicForbidden: return "periodic gait: scheduled foothold in a forbidden zone";
    case FailureKind::PeriodicTwoInAir: return "periodic gait: two legs would be in the air at once";
    case FailureKind::PeriodicInfeasible: return "periodic gait: no gait at this speed";
  }
  return "unknown failure";
}

std::string Failure::reason() const {
  std::string r = kind == FailureKind::PeriodicInfeasible && !detail.empty() ? detail : std::string(failure_message(kind));
  if (terrain_blocked) r += " (S1 found no foothold on allowed ground)";
  return r;
}

}  // namespace crawlsim
