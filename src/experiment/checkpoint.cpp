// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/checkpoint.hpp"

#include <unistd.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "crawlsim/io/json_reader.hpp"

namespace crawlsim {

namespace {

void append_line(int fd, const std::string& line) {
  const std::string text = line + "\n";
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) throw std::runtime_error("cannot append to the checkpoint");
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace

void append_checkpoint_line(int fd, const std::string& line) {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  ::sigprocmask(SIG_BLOCK, &block, &old);
  append_line(fd, line);
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
}

std::vector<RunRecord> read_checkpoint(const std::string& path, const std::string& fingerprint, CheckpointScan* scan) {
  require_regular_or_absent(path);
  std::vector<RunRecord> out;
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CheckpointScan found;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(pos, complete ? end - pos : std::string::npos);
    pos = complete ? end + 1 : text.size();
    const auto r = RunRecord::from_line(line);
    if (r && r->spec == fingerprint) out.push_back(*r);
    else if (complete) ++found.bad_lines;
    else found.torn_last = true;
  }
  if (scan) *scan = found;
  return out;
}

}  // namespace crawlsim
