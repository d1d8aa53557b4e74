// SPDX-License-Identifier: MIT
#include "crawlsim/motion/command_spec.hpp"

namespace crawlsim {

std::string command_type_name(const CommandSpec& spec) {
  if (std::holds_alternative<SegmentsCommand>(spec.kind)) return "segments";
  if (std::holds_alternative<PathCommand>(spec.kind)) return "path";
  return "stream";
}

}  // namespace crawlsim
