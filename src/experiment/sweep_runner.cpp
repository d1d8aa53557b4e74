// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <functional>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>
#include <tuple>

#include "crawlsim/core/version.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/gait_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/theory/directional_vmax.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim {

namespace {

struct SharedCounters {
  std::atomic<long> next;
  std::atomic<long> done;
};

void append_line(int fd, const std::string& line) {
  const std::string text = line + "\n";
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) throw std::runtime_error("cannot append to the checkpoint");
    off += static_cast<std::size_t>(n);
  }
}

/// Appends a line with SIGINT/SIGTERM held back, so a stopped worker never leaves half a line.
void append_line_unsignalled(int fd, const std::string& line) {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  ::sigprocmask(SIG_BLOCK, &block, &old);
  append_line(fd, line);
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
}

void print_progress(const std::string& label, long done, long total, double elapsed) {
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  std::fprintf(stderr, "\r%s [%s%s] %ld/%ld runs, %.0f s, ETA %.0f s   ", label.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, elapsed, eta);
  std::fflush(stderr);
}

nlohmann::json spec_document(const SweepSpec& spec, int k, int n) {
  nlohmann::json j = spec.to_json();
  j["crawlsim_version"] = std::string(version());
  if (n > 1) j["shard"] = std::to_string(k) + "/" + std::to_string(n);
  return j;
}

void write_outputs(const std::string& dir, const SweepSpec& spec, const std::vector<RunRecord>& records,
                   const RobotModel& robot, const std::vector<StartStance>& stances, const nlohmann::json& provenance) {
  const auto runs = enumerate_runs(spec);
  const std::optional<double> vmax = sweep_vmax(robot);
  std::vector<std::pair<std::string, std::string>> files{{dir + "/runs.csv", runs_csv(spec, runs, records)}};
  std::vector<std::optional<double>> vmax_alpha;
  if (spec.motion == MotionType::Crab)
    for (double alpha : spec.params) vmax_alpha.push_back(directional_vmax(robot, alpha).vmax);
  files.emplace_back(dir + "/max_velocity.csv", max_velocity_csv(spec, runs, records, vmax, vmax_alpha));
  files.emplace_back(dir + "/success_rate.csv", success_rate_csv(spec, runs, records));
  files.emplace_back(dir + "/starts.csv", starts_csv(stances));
  nlohmann::json sweep{{"crawlsim_version", std::string(version())},
                       {"inputs", spec.to_json()},
                       {"vmax_eq4", vmax ? nlohmann::json(*vmax) : nlohmann::json(nullptr)},
                       {"runs", records.size()},
                       {"successes", std::count_if(records.begin(), records.end(), [](const RunRecord& r) { return r.success; })}};
  if (spec.starts.count > 1) {
    nlohmann::json feet = nlohmann::json::array();
    for (const StartStance& s : stances) feet.push_back(s.to_json());
    sweep["starts"] = feet;
  }
  files.emplace_back(dir + "/sweep.json", sweep.dump(2) + "\n");
  files.emplace_back(dir + "/provenance.json", provenance.dump(2) + "\n");
  write_files_atomic(files);
}

}  // namespace

std::optional<double> sweep_vmax(const RobotModel& robot) {
  const VmaxResult r = compute_vmax(vmax_inputs_from_robot(robot, ""));
  return r.violation.empty() ? std::optional<double>(r.vmax) : std::nullopt;
}

std::vector<RunRecord> read_checkpoint(const std::string& path, const std::string& fingerprint, int* unreadable) {
  require_regular_or_absent(path);
  std::vector<RunRecord> out;
  std::ifstream in(path);
  std::string line;
  int bad = 0;
  bool last_bad = false;
  while (std::getline(in, line)) {
    auto r = RunRecord::from_line(line);
    last_bad = !r || r->spec != fingerprint;
    if (last_bad) ++bad;
    else out.push_back(*r);
  }
  if (unreadable) *unreadable = bad - (last_bad ? 1 : 0);
  return out;
}

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }

/// Installs the SIGINT/SIGTERM handlers of the sweep's parent for its lifetime.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

/// Opens a sweep folder's sweep-spec.json and takes its exclusive lock (the fd, to keep open while
/// the folder is in use); UsageError `busy` when a running sweep holds it.
int lock_spec(const std::string& spec_path, const std::string& busy) {
  const int fd = ::open(spec_path.c_str(), O_RDONLY);
  if (fd < 0) throw IoError("cannot open " + spec_path);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw UsageError(busy);
  }
  return fd;
}

/// Checks or writes DIR/sweep-spec.json and locks it for the sweep (fd kept open, inherited by workers).
int claim_folder(const SweepOptions& opt, const nlohmann::json& doc) {
  ensure_directory(opt.out_dir);
  const std::string spec_path = opt.out_dir + "/sweep-spec.json";
  if (std::filesystem::exists(spec_path)) {
    if (!opt.resume)
      throw UsageError(opt.out_dir + " already holds a sweep: continue it with --resume, or choose another --out");
    const nlohmann::json old = load_json_file(spec_path);
    if (old != doc) {
      std::string keys;
      if (old.is_object())
        for (const auto& [key, value] : doc.items())
          if (!old.contains(key) || old.at(key) != value) keys += " /" + key;
      if (old.is_object())
        for (const auto& [key, value] : old.items())
          if (!doc.contains(key)) keys += " /" + key;
      throw UsageError(opt.out_dir + " holds a different sweep (sweep-spec.json differs in" + (keys.empty() ? " its layout" : keys) +
                       "): cannot --resume it with these options");
    }
  } else {
    write_file_atomic(spec_path, doc.dump(2) + "\n");
  }
  return lock_spec(spec_path, opt.out_dir + " is in use by another running sweep (wait for it, or stop it first)");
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
    code = 3;
  }
  ::_exit(code);
}

/// Waits for the workers; on SIGINT/SIGTERM stops them and returns the signal. `failed` is set
/// when a worker did not exit cleanly on its own.
int supervise(std::vector<pid_t> children, const SweepOptions& opt, const SharedCounters& counters, long total,
              std::chrono::steady_clock::time_point t_start, bool& failed) {
  int stop = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  while (!children.empty()) {
    if (g_stop_signal != 0 && stop == 0) {
      stop = g_stop_signal;
      for (pid_t c : children) ::kill(c, SIGTERM);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      children.erase(std::remove(children.begin(), children.end(), pid), children.end());
      failed = failed || (stop == 0 && (!WIFEXITED(status) || WEXITSTATUS(status) != 0));
      continue;
    }
    if (opt.progress && stop == 0) print_progress(opt.label, counters.done.load(), total, elapsed());
    if (stop == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (opt.progress && total > 0) {
    print_progress(opt.label, counters.done.load(), total, elapsed());
    std::fprintf(stderr, "\n");
  }
  return stop;
}

}  // namespace

std::vector<RunRecord> run_sweep(const RobotConfig& robot, const SweepSpec& spec, const SweepOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  check_sweep_size(spec, "sweep");
  const auto terrains = sweep_terrains(spec, robot.model);
  const std::vector<StartStance> stances = sweep_stances(spec, robot.model, terrains);
  const std::string ckpt_path = opt.out_dir + "/checkpoint.jsonl";
  StopSignals signals;
  require_regular_or_absent(ckpt_path);
  const int lock = claim_folder(opt, spec_document(spec, opt.shard_k, opt.shard_n));
  const auto runs = enumerate_runs(spec);
  std::vector<long> mine;
  for (const RunSpec& r : runs)
    if (r.id % opt.shard_n == opt.shard_k - 1) mine.push_back(r.id);

  std::map<long, RunRecord> done;
  const std::string fingerprint = spec_fingerprint(spec);
  int unreadable = 0;
  int foreign = 0;
  for (const RunRecord& r : read_checkpoint(ckpt_path, fingerprint, &unreadable)) {
    const bool ours = r.id >= 0 && r.id < static_cast<long>(runs.size()) && r.id % opt.shard_n == opt.shard_k - 1;
    if (!ours || !done.emplace(r.id, r).second) ++foreign;
  }
  if (unreadable > 0)
    std::cerr << "crawlsim: warning: " << ckpt_path << ": " << unreadable
              << " line(s) before the last are not finished runs of this sweep; those runs are run again\n";
  if (foreign > 0)
    std::cerr << "crawlsim: warning: " << ckpt_path << ": " << foreign
              << " line(s) name a run id outside this sweep (or shard) or repeat an earlier line; ignored\n";
  {
    std::string clean;
    for (const auto& [id, r] : done) clean += r.to_json().dump() + "\n";
    write_file_atomic(ckpt_path, clean);
  }
  std::vector<long> todo;
  for (long id : mine)
    if (!done.count(id)) todo.push_back(id);
  KernelKind kernel = opt.kernel;
  if (opt.resume && !opt.kernel_given && !done.empty()) {
    const std::string first = done.begin()->second.kernel;
    const bool one = std::all_of(done.begin(), done.end(), [&](const auto& e) { return e.second.kernel == first; });
    if (one && parse_kernel(first)) kernel = *parse_kernel(first);
  }

  const int fd = ::open(ckpt_path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw IoError("cannot open " + ckpt_path);
  void* mem = ::mmap(nullptr, sizeof(SharedCounters), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* counters = new (mem) SharedCounters{};
  counters->next = 0;
  counters->done = 0;
  const long total = static_cast<long>(todo.size());
  auto work = [&]() {
    for (;;) {
      const long i = counters->next.fetch_add(1);
      if (i >= total) break;
      RunRecord rec = execute_run(robot.model, spec, runs[static_cast<std::size_t>(todo[static_cast<std::size_t>(i)])], stances, terrains,
                                        kernel);
      rec.spec = fingerprint;
      append_line_unsignalled(fd, rec.to_json().dump());
      counters->done.fetch_add(1);
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<long>(1, total))));
  const pid_t parent = ::getpid();
  std::vector<pid_t> children;
  for (int w = 0; w < jobs && total > 0 && g_stop_signal == 0; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (pid_t c : children) ::kill(c, SIGKILL);
      throw std::runtime_error("fork failed");
    }
    if (pid == 0) worker_main(parent, work);
    children.push_back(pid);
  }
  bool failed = false;
  const int stop = supervise(children, opt, *counters, total, t_start, failed);
  const long finished = counters->done.load();
  ::munmap(mem, sizeof(SharedCounters));
  ::close(fd);
  if (stop != 0 || g_stop_signal != 0) {
    ::close(lock);
    const long kept = static_cast<long>(mine.size()) - total + finished;
    throw SweepInterrupted(stop != 0 ? stop : g_stop_signal,
                           "interrupted: " + std::to_string(kept) + " of " + std::to_string(mine.size()) + " runs are in " +
                               ckpt_path + "; continue with --resume");
  }
  if (failed) throw std::runtime_error("a sweep worker failed; finished runs are kept in " + ckpt_path + " (use --resume)");

  for (const RunRecord& r : read_checkpoint(ckpt_path, fingerprint))
    if (r.id % opt.shard_n == opt.shard_k - 1) done.emplace(r.id, r);
  std::vector<RunRecord> records;
  for (long id : mine) {
    auto it = done.find(id);
    if (it == done.end()) throw std::runtime_error("run " + std::to_string(id) + " is missing from " + ckpt_path);
    records.push_back(it->second);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const nlohmann::json provenance{{"command_line", opt.command_line}, {"jobs", opt.jobs}, {"kernel", kernel_name(kernel)},
                                  {"kernels", kernel_summary(records)},
                                  {"wall_time_s", wall}, {"runs_executed", total},
                                  {"runs_resumed", static_cast<long>(mine.size()) - total}};
  if (opt.shard_n == 1) write_outputs(opt.out_dir, spec, records, robot.model, stances, provenance);
  else write_file_atomic(opt.out_dir + "/provenance.json", provenance.dump(2) + "\n");
  ::close(lock);
  return records;
}

namespace {

struct ShardFolder {
  nlohmann::json doc;  ///< sweep-spec.json without "shard"
  int k = 1, n = 1;
};

ShardFolder read_shard_folder(const std::string& dir) {
  const std::string path = dir + "/sweep-spec.json";
  ShardFolder f;
  f.doc = load_json_file(path);
  SweepSpec::from_json(f.doc, path);
  std::tie(f.k, f.n) = read_shard(f.doc, path);
  f.doc.erase("shard");
  return f;
}

}  // namespace

void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir, const std::string& command_line) {
  if (dirs.empty()) throw UsageError("crawlsim merge: give the shard folders to merge");
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& d : dirs)
    if (fs::equivalent(d, out_dir, ec))
      throw UsageError("crawlsim merge: --out " + out_dir + " is one of the shard folders; choose another --out");
  std::optional<nlohmann::json> existing;
  if (fs::exists(out_dir + "/sweep-spec.json")) {
    existing = load_json_file(out_dir + "/sweep-spec.json");
    if (existing->is_object() && existing->contains("shard"))
      throw UsageError("crawlsim merge: --out " + out_dir + " holds a shard of a sweep; choose another --out");
  }
  std::optional<ShardFolder> base;
  std::map<long, RunRecord> all;
  std::string unreadable_note;
  std::vector<bool> seen_shard;
  for (const std::string& d : dirs) {
    const ShardFolder f = read_shard_folder(d);
    if (!base) {
      base = f;
      seen_shard.assign(static_cast<std::size_t>(f.n), false);
    } else if (f.doc != base->doc || f.n != base->n) {
      throw UsageError(d + " belongs to a different sweep than " + dirs.front());
    }
    const std::string shard = std::to_string(f.k) + "/" + std::to_string(f.n);
    if (seen_shard[static_cast<std::size_t>(f.k - 1)]) throw UsageError("shard " + shard + " given twice");
    seen_shard[static_cast<std::size_t>(f.k - 1)] = true;
    int unreadable = 0;
    for (const RunRecord& r : read_checkpoint(d + "/checkpoint.jsonl", spec_fingerprint(SweepSpec::from_json(f.doc, d + "/sweep-spec.json")), &unreadable))
      if (r.id % f.n != f.k - 1 || !all.emplace(r.id, r).second) ++unreadable;
    if (unreadable > 0)
      std::cerr << "crawlsim: warning: " << d << "/checkpoint.jsonl: " << unreadable
                << " line(s) are not finished runs of this shard (unreadable, out of range or repeated); ignored\n";
    if (unreadable > 0 && unreadable_note.empty())
      unreadable_note = "; " + d + "/checkpoint.jsonl has " + std::to_string(unreadable) +
                        " line(s) that are not finished runs of this shard (unreadable, out of range or repeated)";
  }
  if (existing && *existing != base->doc)
    throw UsageError("crawlsim merge: --out " + out_dir + " holds a different sweep; choose another --out");
  const int lock = existing ? lock_spec(out_dir + "/sweep-spec.json", "crawlsim merge: --out " + out_dir +
                                                                         " is in use by a running sweep (wait for it, or stop it first)")
                           : -1;
  const struct Unlock {
    int fd;
    ~Unlock() {
      if (fd >= 0) ::close(fd);
    }
  } unlock{lock};
  const int n = base->n;
  for (int k = 0; k < n; ++k)
    if (!seen_shard[static_cast<std::size_t>(k)]) throw UsageError("shard " + std::to_string(k + 1) + "/" + std::to_string(n) + " is missing");
  const std::string spec_file = dirs.front() + "/sweep-spec.json";
  const SweepSpec spec = SweepSpec::from_json(base->doc, spec_file);
  const RobotConfig robot = parse_robot(spec.robot_source, spec_file + "#/robot");
  const auto runs = enumerate_runs(spec);
  const auto stances = sweep_stances(spec, robot.model, sweep_terrains(spec, robot.model));
  std::vector<RunRecord> records;
  for (const RunSpec& r : runs) {
    auto it = all.find(r.id);
    if (it == all.end())
      throw UsageError("run " + std::to_string(r.id) + " is missing from the shards (unfinished shard?" + unreadable_note + ")");
    records.push_back(it->second);
  }
  ensure_directory(out_dir);
  write_file_atomic(out_dir + "/sweep-spec.json", base->doc.dump(2) + "\n");
  std::string ckpt;
  for (const RunRecord& r : records) ckpt += r.to_json().dump() + "\n";
  write_file_atomic(out_dir + "/checkpoint.jsonl", ckpt);
  write_outputs(out_dir, spec, records, robot.model, stances,
                {{"command_line", command_line}, {"merged_from", dirs}, {"kernels", kernel_summary(records)}});
}

}  // namespace crawlsim
