// SPDX-License-Identifier: MIT
#include "crawlsim/gait/gait_params.hpp"

namespace crawlsim {

std::string gait_mode_name(GaitMode m) {
  switch (m) {
    case GaitMode::Wave: return "wave";
    case GaitMode::Random: return "random";
    case GaitMode::Periodic: return "periodic";
  }
  return "wave";
}

std::optional<GaitMode> parse_gait_mode(const std::string& name) {
  if (name == "wave") return GaitMode::Wave;
  if (name == "random") return GaitMode::Random;
  if (name == "periodic") return GaitMode::Periodic;
  return std::nullopt;
}

std::string tie_break_name(TieBreak t) {
  return t == TieBreak::NearestNominal ? "nearest-nominal" : "lexicographic";
}

std::string kernel_name(KernelKind k) { return k == KernelKind::Filtered ? "filtered" : "exact"; }

std::optional<KernelKind> parse_kernel(const std::string& name) {
  if (name == "filtered") return KernelKind::Filtered;
  if (name == "exact") return KernelKind::Exact;
  return std::nullopt;
}

}  // namespace crawlsim
