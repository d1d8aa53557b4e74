// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/experiment/run_record.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/experiment/sweep_spec.hpp"
#include "crawlsim/robot/robot_model.hpp"

namespace crawlsim {

/// @brief A sweep folder's lock: the open sweep-spec.json holding an exclusive flock, closed
/// (lock released) on destruction or release().
class FolderLock {
 public:
  /// Opens `spec_path` and takes its lock; UsageError `busy` when a running sweep holds it.
  FolderLock(const std::string& spec_path, const std::string& busy);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  void release();

 private:
  int fd_ = -1;
};

/// The sweep-spec.json document of a sweep (with crawlsim_version, and "K/N" shard when N > 1).
nlohmann::json spec_document(const SweepSpec& spec, int shard_k, int shard_n);
/// The top-level members in which two sweep-spec.json documents differ, as " /speeds /duration"
/// (" its layout" when either is not an object), for messages.
std::string spec_differences(const nlohmann::json& a, const nlohmann::json& b);

/// Writes DIR/sweep-spec.json (or, with `resume`, checks that it holds the same sweep) and locks
/// the folder for the sweep (UsageError naming the differing members, or when it is in use).
void claim_folder(const std::string& dir, bool resume, const nlohmann::json& doc, std::unique_ptr<FolderLock>& lock);

/// The wall time of this execution and of the folder's earlier ones (docs/outputs.md): `earlier`
/// lists the executions recorded by the previous DIR/provenance.json (its own and its earlier
/// ones); `all` adds this one.
nlohmann::json wall_time_history(const std::string& dir, bool resume, const nlohmann::json& provenance);

/// Writes runs.csv, max_velocity.csv, success_rate.csv, starts.csv, sweep.json and
/// provenance.json of a whole sweep into `dir` (atomically, all or none).
void write_outputs(const std::string& dir, const SweepSpec& spec, const std::vector<RunRecord>& records,
                   const RobotModel& robot, const std::vector<StartStance>& stances, const nlohmann::json& provenance);

}  // namespace crawlsim
