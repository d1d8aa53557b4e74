// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_runner.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "crawlsim/core/version.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/config_error.hpp"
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
                   const RobotModel& robot, const nlohmann::json& provenance) {
  const auto runs = enumerate_runs(spec);
  const double vmax = sweep_vmax(robot);
  write_file_atomic(dir + "/runs.csv", runs_csv(spec, runs, records));
  std::vector<std::optional<double>> vmax_alpha;
  if (spec.motion == MotionType::Crab)
    for (double alpha : spec.params) vmax_alpha.push_back(directional_vmax(robot, alpha).vmax);
  write_file_atomic(dir + "/max_velocity.csv", max_velocity_csv(spec, runs, records, vmax, vmax_alpha));
  nlohmann::json sweep{{"crawlsim_version", std::string(version())},
                       {"inputs", spec.to_json()},
                       {"vmax_eq4", vmax},
                       {"runs", records.size()},
                       {"successes", std::count_if(records.begin(), records.end(), [](const RunRecord& r) { return r.success; })}};
  write_file_atomic(dir + "/sweep.json", sweep.dump(2) + "\n");
  write_file_atomic(dir + "/provenance.json", provenance.dump(2) + "\n");
}

}  // namespace

double sweep_vmax(const RobotModel& robot) { return compute_vmax(vmax_inputs_from_robot(robot, "")).vmax; }

std::vector<RunRecord> read_checkpoint(const std::string& path) {
  std::vector<RunRecord> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (auto r = RunRecord::from_line(line)) out.push_back(*r);
  return out;
}

std::vector<RunRecord> run_sweep(const RobotConfig& robot, const SweepSpec& spec, const SweepOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  ensure_directory(opt.out_dir);
  const std::string spec_path = opt.out_dir + "/sweep-spec.json";
  const std::string ckpt_path = opt.out_dir + "/checkpoint.jsonl";
  const nlohmann::json doc = spec_document(spec, opt.shard_k, opt.shard_n);
  if (std::filesystem::exists(spec_path)) {
    if (!opt.resume)
      throw UsageError(opt.out_dir + " already holds a sweep: continue it with --resume, or choose another --out");
    if (load_json_file(spec_path) != doc)
      throw UsageError(opt.out_dir + " holds a different sweep (sweep-spec.json differs): cannot --resume it with these options");
  } else {
    write_file_atomic(spec_path, doc.dump(2) + "\n");
  }
  const auto runs = enumerate_runs(spec);
  std::vector<long> mine;
  for (const RunSpec& r : runs)
    if (r.id % opt.shard_n == opt.shard_k - 1) mine.push_back(r.id);

  std::map<long, RunRecord> done;
  for (const RunRecord& r : read_checkpoint(ckpt_path))
    if (r.id >= 0 && r.id < static_cast<long>(runs.size()) && r.id % opt.shard_n == opt.shard_k - 1) done.emplace(r.id, r);
  {
    std::string clean;
    for (const auto& [id, r] : done) clean += r.to_json().dump() + "\n";
    write_file_atomic(ckpt_path, clean);
  }
  std::vector<long> todo;
  for (long id : mine)
    if (!done.count(id)) todo.push_back(id);

  const int fd = ::open(ckpt_path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw UsageError("cannot open " + ckpt_path);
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
      const RunRecord rec = execute_run(robot.model, spec, runs[static_cast<std::size_t>(todo[static_cast<std::size_t>(i)])]);
      append_line(fd, rec.to_json().dump());
      counters->done.fetch_add(1);
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<long>(1, total))));
  std::vector<pid_t> children;
  for (int w = 0; w < jobs && total > 0; ++w) {
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      int code = 0;
      try {
        work();
      } catch (...) {
        code = 3;
      }
      ::_exit(code);
    }
    children.push_back(pid);
  }
  bool failed = false;
  std::size_t alive = children.size();
  while (alive > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      --alive;
      failed = failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
      continue;
    }
    if (opt.progress)
      print_progress(opt.label, counters->done.load(), total,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (opt.progress && total > 0) {
    print_progress(opt.label, counters->done.load(), total,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    std::fprintf(stderr, "\n");
  }
  ::munmap(mem, sizeof(SharedCounters));
  ::close(fd);
  if (failed) throw std::runtime_error("a sweep worker failed; finished runs are kept in " + ckpt_path + " (use --resume)");

  for (const RunRecord& r : read_checkpoint(ckpt_path))
    if (r.id % opt.shard_n == opt.shard_k - 1) done.emplace(r.id, r);
  std::vector<RunRecord> records;
  for (long id : mine) {
    auto it = done.find(id);
    if (it == done.end()) throw std::runtime_error("run " + std::to_string(id) + " is missing from " + ckpt_path);
    records.push_back(it->second);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const nlohmann::json provenance{{"command_line", opt.command_line}, {"jobs", opt.jobs},
                                  {"wall_time_s", wall}, {"runs_executed", total},
                                  {"runs_resumed", static_cast<long>(mine.size()) - total}};
  if (opt.shard_n == 1) write_outputs(opt.out_dir, spec, records, robot.model, provenance);
  else write_file_atomic(opt.out_dir + "/provenance.json", provenance.dump(2) + "\n");
  return records;
}

void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir, const std::string& command_line) {
  if (dirs.empty()) throw UsageError("crawlsim merge: give the shard folders to merge");
  std::optional<nlohmann::json> base;
  std::map<long, RunRecord> all;
  std::vector<bool> seen_shard;
  int n = 0;
  for (const std::string& d : dirs) {
    nlohmann::json spec = load_json_file(d + "/sweep-spec.json");
    const std::string shard = spec.value("shard", std::string("1/1"));
    spec.erase("shard");
    const auto slash = shard.find('/');
    const int k = std::stoi(shard.substr(0, slash));
    const int nn = std::stoi(shard.substr(slash + 1));
    if (!base) {
      base = spec;
      n = nn;
      seen_shard.assign(static_cast<std::size_t>(n), false);
    } else if (spec != *base || nn != n) {
      throw UsageError(d + " belongs to a different sweep than " + dirs.front());
    }
    if (seen_shard[static_cast<std::size_t>(k - 1)]) throw UsageError("shard " + shard + " given twice");
    seen_shard[static_cast<std::size_t>(k - 1)] = true;
    for (const RunRecord& r : read_checkpoint(d + "/checkpoint.jsonl"))
      if (r.id % n == k - 1) all.emplace(r.id, r);
  }
  for (int k = 0; k < n; ++k)
    if (!seen_shard[static_cast<std::size_t>(k)]) throw UsageError("shard " + std::to_string(k + 1) + "/" + std::to_string(n) + " is missing");
  const RobotConfig robot = parse_robot((*base)["robot"], dirs.front() + "/sweep-spec.json#/robot");
  SweepSpec spec;
  const auto& b = *base;
  const std::string motion = b["motion"];
  const auto motion_type = parse_motion_type(motion);
  if (!motion_type) throw UsageError(dirs.front() + "/sweep-spec.json: unknown motion \"" + motion + "\"");
  spec.motion = *motion_type;
  spec.gaits.clear();
  for (const auto& g : b["gaits"]) spec.gaits.push_back(*parse_gait_mode(g.get<std::string>()));
  spec.params = b[spec.motion == MotionType::Crab ? "crab_angles" : "radii"].get<std::vector<double>>();
  spec.directions = b["directions"].get<std::vector<int>>();
  spec.speeds = b["speeds"].get<std::vector<double>>();
  spec.duration = b["duration"];
  nlohmann::json gait = b["gait"];
  gait["mode"] = "wave";
  spec.gait = parse_gait(gait, "sweep-spec.json#/gait");
  spec.robot_source = b["robot"];
  const auto runs = enumerate_runs(spec);
  std::vector<RunRecord> records;
  for (const RunSpec& r : runs) {
    auto it = all.find(r.id);
    if (it == all.end()) throw UsageError("run " + std::to_string(r.id) + " is missing from the shards (unfinished shard?)");
    records.push_back(it->second);
  }
  ensure_directory(out_dir);
  nlohmann::json doc = b;
  write_file_atomic(out_dir + "/sweep-spec.json", doc.dump(2) + "\n");
  std::string ckpt;
  for (const RunRecord& r : records) ckpt += r.to_json().dump() + "\n";
  write_file_atomic(out_dir + "/checkpoint.jsonl", ckpt);
  write_outputs(out_dir, spec, records, robot.model, {{"command_line", command_line}, {"merged_from", dirs}});
}

}  // namespace crawlsim
