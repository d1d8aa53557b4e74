// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/worker_pool.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

namespace crawlsim {

namespace {

constexpr int kWorkerBugExit = 3;
constexpr int kProgressWidth = 30;
constexpr std::chrono::milliseconds kPollRunning{100};
constexpr std::chrono::milliseconds kPollStopping{5};

volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }

void print_progress(const PoolProgress& p, long done) {
  const long total = p.total;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.start).count();
  const int filled = total > 0 ? static_cast<int>(kProgressWidth * done / total) : kProgressWidth;
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  std::fprintf(stderr, "\r%s [%s%s] %ld/%ld runs, %.0f s, ETA %.0f s   ", p.label.c_str(), std::string(filled, '#').c_str(),
               std::string(kProgressWidth - filled, '.').c_str(), done, total, elapsed, eta);
  std::fflush(stderr);
}

[[noreturn]] void worker_main(pid_t parent, const std::function<void()>& work) {
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  int code = 0;
  try {
    work();
  } catch (...) {
    code = kWorkerBugExit;
  }
  ::_exit(code);
}

void note_exit(pid_t pid, int status, PoolOutcome& out) {
  if (out.stop != 0) return;
  if (WIFSIGNALED(status)) {
    if (out.killed_by == 0) {
      out.killed_by = WTERMSIG(status);
      out.killed_pid = pid;
    }
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    out.failed = true;
  }
}

PoolOutcome supervise(std::vector<pid_t> children, const SharedCounters& counters, const PoolProgress& progress) {
  PoolOutcome out;
  while (!children.empty()) {
    if (g_stop_signal != 0 && out.stop == 0) {
      out.stop = g_stop_signal;
      for (pid_t c : children) ::kill(c, SIGTERM);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      children.erase(std::remove(children.begin(), children.end(), pid), children.end());
      note_exit(pid, status, out);
      continue;
    }
    if (progress.show && out.stop == 0) print_progress(progress, counters.done.load());
    std::this_thread::sleep_for(out.stop == 0 ? kPollRunning : kPollStopping);
  }
  if (progress.show && progress.total > 0) {
    print_progress(progress, counters.done.load());
    std::fprintf(stderr, "\n");
  }
  if (out.stop == 0) out.stop = g_stop_signal;
  return out;
}

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct ::sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &old_int_);
  ::sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

int StopSignals::stop_signal() { return g_stop_signal; }

PoolOutcome run_worker_pool(int jobs, const std::function<void()>& work, const SharedCounters& counters,
                            const PoolProgress& progress) {
  const pid_t parent = ::getpid();
  std::vector<pid_t> children;
  for (int w = 0; w < jobs && g_stop_signal == 0; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (pid_t c : children) ::kill(c, SIGKILL);
      throw std::runtime_error("fork failed");
    }
    if (pid == 0) worker_main(parent, work);
    children.push_back(pid);
  }
  return supervise(children, counters, progress);
}

}  // namespace crawlsim
