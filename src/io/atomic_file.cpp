// SPDX-License-Identifier: MIT
#include "crawlsim/io/atomic_file.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "crawlsim/core/errors.hpp"

namespace crawlsim {

namespace {
std::string reason() { return std::strerror(errno); }

std::atomic<unsigned long> temp_counter{0};

/// A short hidden name beside `path`, unique in this process: a file name that fits the
/// file system's limit still fits when it is being written.
std::string temp_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string name = ".crawlsim-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++) + ".tmp";
  return (parent / name).string();
}

/// Removes the temporary files that crawlsim processes no longer alive left in `folder` (a
/// kill -9 between writing and renaming): `.crawlsim-PID-N.tmp` whose PID runs no process.
void remove_stale_temps(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::directory_iterator it(folder.empty() ? "." : folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string prefix = ".crawlsim-";
    if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + 6 || name.substr(name.size() - 4) != ".tmp") continue;
    const std::size_t dash = name.find('-', prefix.size());
    if (dash == std::string::npos) continue;
    const std::string digits = name.substr(prefix.size(), dash - prefix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || !(::kill(pid, 0) != 0 && errno == ESRCH)) continue;
    std::error_code regular;
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(it->path(), regular))) std::filesystem::remove(it->path(), regular);
  }
}

/// Writes `contents` to a temporary file beside `path` and returns its name; IoError naming
/// `path` on failure.
std::string write_temp(const std::string& path, const std::string& contents) {
  check_writable(path);
  const std::string tmp = temp_of(path);
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("cannot write " + path + ": " + reason());
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.flush();
  if (!out) {
    const std::string why = reason();
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + why);
  }
  return tmp;
}
}  // namespace

void check_writable(const std::string& path) {
  if (path.empty()) throw IoError("cannot write a file with an empty name");
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw IoError("cannot write " + path + ": it is a directory");
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw IoError("cannot write " + path + ": it exists and is not a regular file");
  if (ec && ec != std::errc::no_such_file_or_directory) throw IoError("cannot write " + path + ": " + ec.message());
}

void write_file_atomic(const std::string& path, const std::string& contents) { write_files_atomic({{path, contents}}); }

namespace {
/// Holds SIGINT, SIGTERM and SIGHUP back while files are written and renamed: an interrupt
/// arrives after the set is complete (or removed), never halfway through.
class SignalHold {
 public:
  SignalHold() {
    sigset_t held;
    sigemptyset(&held);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, sig);
    ::pthread_sigmask(SIG_BLOCK, &held, &old_);
  }
  ~SignalHold() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalHold(const SignalHold&) = delete;
  SignalHold& operator=(const SignalHold&) = delete;

 private:
  sigset_t old_{};
};
}  // namespace

void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [path, contents] : files) check_writable(path);
  std::vector<std::filesystem::path> folders;
  for (const auto& [path, contents] : files) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (std::find(folders.begin(), folders.end(), folder) == folders.end()) folders.push_back(folder);
  }
  for (const auto& folder : folders) remove_stale_temps(folder);
  const SignalHold hold;
  std::vector<std::string> temps;
  try {
    for (const auto& [path, contents] : files) temps.push_back(write_temp(path, contents));
  } catch (...) {
    for (const std::string& t : temps) std::remove(t.c_str());
    throw;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& path = files[k].first;
    if (std::rename(temps[k].c_str(), path.c_str()) != 0) {
      const std::string why = reason();
      for (std::size_t m = k; m < files.size(); ++m) std::remove(temps[m].c_str());
      throw IoError("cannot write " + path + ": " + why);
    }
  }
}

namespace {
std::mutex created_mutex;
std::vector<std::filesystem::path>& created_directories() {
  static std::vector<std::filesystem::path> created;
  return created;
}
}  // namespace

void ensure_directory(const std::string& path) {
  if (path.empty()) throw IoError("cannot create a directory with an empty name");
  std::vector<std::filesystem::path> missing;
  std::error_code ec;
  for (std::filesystem::path p = std::filesystem::absolute(path, ec); !ec && !p.empty() && !std::filesystem::exists(p, ec);
       p = p.parent_path())
    missing.push_back(p);
  ec.clear();
  std::filesystem::create_directories(path, ec);
  {
    const std::lock_guard<std::mutex> lock(created_mutex);
    for (auto it = missing.rbegin(); it != missing.rend(); ++it)
      if (std::error_code made; std::filesystem::is_directory(*it, made)) created_directories().push_back(*it);
  }
  if (!ec && std::filesystem::is_directory(path, ec)) return;
  throw IoError("cannot create directory " + path + ": " + (ec ? ec.message() : std::string("a file of that name exists")));
}

void remove_new_empty_directories() {
  const std::lock_guard<std::mutex> lock(created_mutex);
  auto& created = created_directories();
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    std::error_code ec;
    if (std::filesystem::is_directory(*it, ec) && std::filesystem::is_empty(*it, ec)) std::filesystem::remove(*it, ec);
  }
  created.clear();
}

}  // namespace crawlsim
