// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "crawlsim/experiment/checkpoint.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/experiment/sweep_merge.hpp"

namespace crawlsim {

/// @brief How a sweep is executed (not what it computes: results do not depend on these).
struct SweepOptions {
  std::string out_dir;
  int jobs = 1;            ///< worker processes
  bool resume = false;     ///< continue from DIR/checkpoint.jsonl
  int shard_k = 1;         ///< this shard, 1-based
  int shard_n = 1;         ///< number of shards
  bool progress = false;   ///< progress bar with ETA on stderr
  std::string label;       ///< shown in the progress bar
  std::string command_line;
  KernelKind kernel = KernelKind::Filtered;  ///< number kernel (same results either way)
  /// false: a --resume continues with the kernel of the finished runs when they share one.
  bool kernel_given = false;
};

/// @brief SIGINT or SIGTERM stopped a sweep: its workers were stopped and waited for, and the
/// checkpoint holds every finished run (continue with --resume). The CLI ends by the same signal.
class SweepInterrupted : public std::runtime_error {
 public:
  SweepInterrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// @brief A sweep worker process was killed by a signal from outside (kill -9, the OOM killer):
/// the runs it had finished are in the checkpoint, its current run is not (continue with
/// --resume). The CLI exits 1 (docs/outputs.md, "Exit codes"), not 3: it is no bug of crawlsim.
class SweepWorkerKilled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief Runs a sweep's runs (this shard's 1/N, in enumeration order modulo N) in `jobs`
/// worker processes. Every finished run is appended as one line to DIR/checkpoint.jsonl in a
/// single write, so an interrupted (even SIGKILLed) sweep loses no finished run; --resume drops
/// a torn last line and runs only what is missing. When the whole sweep is in DIR (one shard)
/// it writes runs.csv, max_velocity.csv and sweep.json (deterministic) and provenance.json.
/// Workers die with the parent (PR_SET_PDEATHSIG), so a SIGKILLed sweep leaves none running;
/// SIGINT/SIGTERM stop the workers and throw SweepInterrupted; a worker killed by another signal
/// throws SweepWorkerKilled once the others are done. A folder used by a running sweep is refused
/// (lock on sweep-spec.json).
/// @return the records of this shard, sorted by id.
std::vector<RunRecord> run_sweep(const RobotConfig& robot, const SweepSpec& spec, const SweepOptions& options);

/// The eq. (4) bound used for ratios: V = (l_step + d)/(7 t_step) from the robot geometry.
std::optional<double> sweep_vmax(const RobotModel& robot);

}  // namespace crawlsim
