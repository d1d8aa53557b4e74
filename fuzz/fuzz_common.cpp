// SPDX-License-Identifier: MIT
#include "fuzz_common.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace crawlsim::fuzz {

std::string scratch_file(const std::string& name, const std::string& text) {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::string d = std::string(tmp ? tmp : "/tmp") + "/crawlsim-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

}  // namespace crawlsim::fuzz
