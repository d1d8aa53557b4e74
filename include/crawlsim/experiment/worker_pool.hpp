// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <functional>
#include <string>

namespace crawlsim {

/// @brief Counters shared by a sweep's worker processes (in anonymous shared memory): the next
/// run to take and the runs finished.
struct SharedCounters {
  std::atomic<long> next;
  std::atomic<long> done;
};

/// @brief Installs the SIGINT/SIGTERM handlers of a sweep's parent for its lifetime; the signal
/// caught (0: none) is stop_signal().
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// The SIGINT or SIGTERM caught since construction, 0 if none.
  static int stop_signal();

 private:
  struct ::sigaction old_int_ {}, old_term_ {};
};

/// @brief How the workers of a pool ended.
struct PoolOutcome {
  int stop = 0;          ///< SIGINT/SIGTERM that stopped the pool (0: none)
  int killed_by = 0;     ///< a signal that killed a worker from outside (0: none)
  pid_t killed_pid = 0;  ///< that worker
  bool failed = false;   ///< a worker exited with a non-zero code (an exception in it: a bug)
};

/// @brief The progress bar of a pool: label, runs to do, start time (shown when `show`).
struct PoolProgress {
  bool show = false;
  std::string label;
  long total = 0;
  std::chrono::steady_clock::time_point start;
};

/// Forks `jobs` worker processes that each run `work` (they die with the parent, and exit 3 when
/// `work` throws), then waits for them; on SIGINT/SIGTERM (StopSignals) stops them.
PoolOutcome run_worker_pool(int jobs, const std::function<void()>& work, const SharedCounters& counters,
                            const PoolProgress& progress);

}  // namespace crawlsim
