// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_runner.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>

#include "crawlsim/experiment/sweep_folder.hpp"
#include "crawlsim/experiment/worker_pool.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim {

std::optional<double> sweep_vmax(const RobotModel& robot) {
  const VmaxResult r = compute_vmax(vmax_inputs_from_robot(robot, ""));
  return r.violation.empty() ? std::optional<double>(r.vmax) : std::nullopt;
}

namespace {

bool in_shard(long id, const SweepOptions& opt) { return id % opt.shard_n == opt.shard_k - 1; }

/// The finished runs of this shard in the checkpoint (warning about the lines it skips), which
/// is rewritten with exactly those lines.
std::map<long, RunRecord> resume_checkpoint(const std::string& ckpt_path, const std::string& fingerprint, long run_count,
                                            const SweepOptions& opt) {
  std::map<long, RunRecord> done;
  CheckpointScan scan;
  int foreign = 0;
  for (const RunRecord& r : read_checkpoint(ckpt_path, fingerprint, &scan)) {
    const bool ours = r.id >= 0 && r.id < run_count && in_shard(r.id, opt);
    if (!ours || !done.emplace(r.id, r).second) ++foreign;
  }
  if (scan.bad_lines > 0)
    std::cerr << "crawlsim: warning: " << ckpt_path << ": " << scan.bad_lines
              << " line(s) are not finished runs of this sweep (unreadable, or of another sweep); those runs are run again\n";
  if (foreign > 0)
    std::cerr << "crawlsim: warning: " << ckpt_path << ": " << foreign
              << " line(s) name a run id outside this sweep (or shard) or repeat an earlier line; ignored\n";
  std::string clean;
  for (const auto& [id, r] : done) clean += r.to_json().dump() + "\n";
  write_file_atomic(ckpt_path, clean);
  return done;
}

/// --resume without --kernel continues with the kernel of the finished runs when they share one.
KernelKind resumed_kernel(const std::map<long, RunRecord>& done, const SweepOptions& opt) {
  if (!opt.resume || opt.kernel_given || done.empty()) return opt.kernel;
  const std::string first = done.begin()->second.kernel;
  const bool one = std::all_of(done.begin(), done.end(), [&](const auto& e) { return e.second.kernel == first; });
  return one && parse_kernel(first) ? *parse_kernel(first) : opt.kernel;
}

/// @brief What the workers need to run the sweep's missing runs.
struct SweepWork {
  const RobotModel& robot;
  const SweepSpec& spec;
  const std::vector<RunSpec>& runs;
  const std::vector<StartStance>& stances;
  const std::vector<std::shared_ptr<const Terrain>>& terrains;
  const std::vector<long>& todo;
  KernelKind kernel;
  std::string fingerprint;
};

/// Runs the missing runs in worker processes, each appended to the checkpoint when finished;
/// the number finished.
long run_missing(const SweepWork& w, const std::string& ckpt_path, const SweepOptions& opt, const PoolProgress& progress,
                 PoolOutcome& outcome) {
  const int fd = ::open(ckpt_path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw IoError("cannot open " + ckpt_path);
  void* mem = ::mmap(nullptr, sizeof(SharedCounters), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) {
    ::close(fd);
    throw std::runtime_error("mmap failed");
  }
  auto* counters = new (mem) SharedCounters{};
  counters->next = 0;
  counters->done = 0;
  const long total = static_cast<long>(w.todo.size());
  auto work = [&]() {
    for (;;) {
      const long i = counters->next.fetch_add(1);
      if (i >= total) break;
      const RunSpec& run = w.runs[static_cast<std::size_t>(w.todo[static_cast<std::size_t>(i)])];
      RunRecord rec = execute_run(w.robot, w.spec, run, w.stances, w.terrains, w.kernel);
      rec.spec = w.fingerprint;
      append_checkpoint_line(fd, rec.to_json().dump());
      counters->done.fetch_add(1);
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<long>(1, total))));
  if (total > 0 && StopSignals::stop_signal() == 0) outcome = run_worker_pool(jobs, work, *counters, progress);
  if (outcome.stop == 0) outcome.stop = StopSignals::stop_signal();
  const long finished = counters->done.load();
  ::munmap(mem, sizeof(SharedCounters));
  ::close(fd);
  return finished;
}

void throw_if_unfinished(const PoolOutcome& outcome, long kept, std::size_t mine, const std::string& ckpt_path) {
  const std::string runs_kept = std::to_string(kept) + " of " + std::to_string(mine) + " runs are in " + ckpt_path;
  if (outcome.stop != 0) throw SweepInterrupted(outcome.stop, "interrupted: " + runs_kept + "; continue with --resume");
  if (outcome.killed_by != 0)
    throw SweepWorkerKilled("sweep worker " + std::to_string(outcome.killed_pid) + " was killed by signal " +
                            std::to_string(outcome.killed_by) + " (" + std::string(strsignal(outcome.killed_by)) +
                            ") from outside crawlsim: " + runs_kept + "; continue with --resume");
  if (outcome.failed) throw std::runtime_error("a sweep worker failed; finished runs are kept in " + ckpt_path + " (use --resume)");
}

}  // namespace

std::vector<RunRecord> run_sweep(const RobotConfig& robot, const SweepSpec& spec, const SweepOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  check_sweep_size(spec, "sweep");
  const auto terrains = sweep_terrains(spec, robot.model);
  const std::vector<StartStance> stances =
      sweep_stances(spec, robot.model, terrains, opt.progress ? stderr_stance_progress(opt.label) : StanceProgress{});
  const std::string ckpt_path = opt.out_dir + "/checkpoint.jsonl";
  StopSignals signals;
  require_regular_or_absent(ckpt_path);
  std::unique_ptr<FolderLock> lock;
  claim_folder(opt.out_dir, opt.resume, spec_document(spec, opt.shard_k, opt.shard_n), lock);
  const auto runs = enumerate_runs(spec);
  std::vector<long> mine;
  for (const RunSpec& r : runs)
    if (in_shard(r.id, opt)) mine.push_back(r.id);
  const std::string fingerprint = spec_fingerprint(spec);
  std::map<long, RunRecord> done = resume_checkpoint(ckpt_path, fingerprint, static_cast<long>(runs.size()), opt);
  std::vector<long> todo;
  for (long id : mine)
    if (!done.count(id)) todo.push_back(id);
  const KernelKind kernel = resumed_kernel(done, opt);
  const long total = static_cast<long>(todo.size());
  PoolOutcome outcome;
  const long finished = run_missing({robot.model, spec, runs, stances, terrains, todo, kernel, fingerprint}, ckpt_path, opt,
                                    {opt.progress, opt.label, total, t_start}, outcome);
  if (outcome.stop != 0 || outcome.killed_by != 0 || outcome.failed) lock->release();
  throw_if_unfinished(outcome, static_cast<long>(mine.size()) - total + finished, mine.size(), ckpt_path);

  for (const RunRecord& r : read_checkpoint(ckpt_path, fingerprint))
    if (in_shard(r.id, opt)) done.emplace(r.id, r);
  std::vector<RunRecord> records;
  for (long id : mine) {
    auto it = done.find(id);
    if (it == done.end()) throw std::runtime_error("run " + std::to_string(id) + " is missing from " + ckpt_path);
    records.push_back(it->second);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const nlohmann::json provenance = wall_time_history(
      opt.out_dir, opt.resume,
      {{"command_line", opt.command_line}, {"jobs", opt.jobs}, {"kernel", kernel_name(kernel)}, {"kernels", kernel_summary(records)},
       {"wall_time_s", wall}, {"runs_executed", total}, {"runs_resumed", static_cast<long>(mine.size()) - total}});
  if (opt.shard_n == 1) write_outputs(opt.out_dir, spec, records, robot.model, stances, provenance);
  else write_file_atomic(opt.out_dir + "/provenance.json", provenance.dump(2) + "\n");
  return records;
}

}  // namespace crawlsim
