// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "crawlsim/core/version.hpp"
#include "crawlsim/experiment/sweep_runner.hpp"
#include "crawlsim/experiment/sweep_tables.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/theory/directional_vmax.hpp"

namespace crawlsim {

FolderLock::FolderLock(const std::string& spec_path, const std::string& busy) {
  fd_ = ::open(spec_path.c_str(), O_RDONLY);
  if (fd_ < 0) throw IoError("cannot open " + spec_path);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    release();
    throw UsageError(busy);
  }
}

FolderLock::~FolderLock() { release(); }

void FolderLock::release() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

nlohmann::json spec_document(const SweepSpec& spec, int k, int n) {
  nlohmann::json j = spec.to_json();
  j["crawlsim_version"] = std::string(version());
  if (n > 1) j["shard"] = std::to_string(k) + "/" + std::to_string(n);
  return j;
}

std::string spec_differences(const nlohmann::json& a, const nlohmann::json& b) {
  if (!a.is_object() || !b.is_object()) return " its layout";
  std::string keys;
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b.at(key) != value) keys += " /" + key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) keys += " /" + key;
  return keys.empty() ? " its layout" : keys;
}

void claim_folder(const std::string& dir, bool resume, const nlohmann::json& doc, std::unique_ptr<FolderLock>& lock) {
  ensure_directory(dir);
  const std::string spec_path = dir + "/sweep-spec.json";
  if (std::filesystem::exists(spec_path)) {
    if (!resume) throw UsageError(dir + " already holds a sweep: continue it with --resume, or choose another --out");
    const nlohmann::json old = load_json_file(spec_path);
    if (old != doc)
      throw UsageError(dir + " holds a different sweep (sweep-spec.json differs in" + spec_differences(doc, old) +
                       "): cannot --resume it with these options");
  } else {
    write_file_atomic(spec_path, doc.dump(2) + "\n");
  }
  lock = std::make_unique<FolderLock>(spec_path, dir + " is in use by another running sweep (wait for it, or stop it first)");
}

namespace {

nlohmann::json execution_entry(const nlohmann::json& p) {
  nlohmann::json e = nlohmann::json::object();
  for (const char* key : {"command_line", "runs_executed", "wall_time_s"})
    if (p.contains(key)) e[key] = p.at(key);
  return e;
}

nlohmann::json earlier_executions(const std::string& path) {
  nlohmann::json earlier = nlohmann::json::array();
  if (!std::filesystem::exists(path)) return earlier;
  try {
    const nlohmann::json old = load_json_file(path);
    if (!old.is_object()) return earlier;
    if (old.contains("earlier_executions") && old.at("earlier_executions").is_array()) earlier = old.at("earlier_executions");
    earlier.push_back(execution_entry(old));
  } catch (const ConfigError&) {
    return nlohmann::json::array();
  }
  return earlier;
}

double number_or_zero(const nlohmann::json& e, const char* key) {
  return e.contains(key) && e.at(key).is_number() ? e.at(key).get<double>() : 0.0;
}

}  // namespace

nlohmann::json wall_time_history(const std::string& dir, bool resume, const nlohmann::json& provenance) {
  if (!resume) return provenance;
  const nlohmann::json earlier = earlier_executions(dir + "/provenance.json");
  if (earlier.empty()) return provenance;
  nlohmann::json out = provenance;
  double wall = number_or_zero(provenance, "wall_time_s"), runs = number_or_zero(provenance, "runs_executed");
  for (const auto& e : earlier) {
    wall += number_or_zero(e, "wall_time_s");
    runs += number_or_zero(e, "runs_executed");
  }
  out["earlier_executions"] = earlier;
  out["all_executions"] = {{"executions", earlier.size() + 1}, {"runs_executed", static_cast<long>(runs)}, {"wall_time_s", wall}};
  return out;
}

void write_outputs(const std::string& dir, const SweepSpec& spec, const std::vector<RunRecord>& records,
                   const RobotModel& robot, const std::vector<StartStance>& stances, const nlohmann::json& provenance) {
  const auto runs = enumerate_runs(spec);
  const std::optional<double> vmax = sweep_vmax(robot);
  std::vector<std::pair<std::string, std::string>> files{{dir + "/runs.csv", runs_csv(spec, runs, records)}};
  std::vector<std::optional<double>> vmax_alpha;
  if (spec.motion == MotionType::Crab)
    for (double alpha : spec.params) vmax_alpha.push_back(directional_vmax(robot, alpha).vmax);
  files.emplace_back(dir + "/max_velocity.csv", max_velocity_csv(spec, runs, records, envelope_joint_names(robot), vmax, vmax_alpha));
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

}  // namespace crawlsim
