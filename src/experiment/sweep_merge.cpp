// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_merge.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>

#include "crawlsim/experiment/checkpoint.hpp"
#include "crawlsim/experiment/sweep.hpp"
#include "crawlsim/experiment/sweep_folder.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"

namespace crawlsim {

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

/// The sweep-spec.json already in --out, if any (UsageError when it is a shard's).
std::optional<nlohmann::json> existing_output(const std::vector<std::string>& dirs, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& d : dirs)
    if (fs::equivalent(d, out_dir, ec))
      throw UsageError("crawlsim merge: --out " + out_dir + " is one of the shard folders; choose another --out");
  if (!fs::exists(out_dir + "/sweep-spec.json")) return std::nullopt;
  nlohmann::json existing = load_json_file(out_dir + "/sweep-spec.json");
  if (existing.is_object() && existing.contains("shard"))
    throw UsageError("crawlsim merge: --out " + out_dir + " holds a shard of a sweep; choose another --out");
  return existing;
}

/// @brief The shards read so far: the first one's sweep, which shards were seen, their runs.
struct ShardSet {
  std::optional<ShardFolder> base;
  std::vector<bool> seen;
  std::map<long, RunRecord> runs;
  std::string unreadable_note;
};

void add_shard(ShardSet& set, const std::string& dir, const std::string& first_dir) {
  const ShardFolder f = read_shard_folder(dir);
  if (!set.base) {
    set.base = f;
    set.seen.assign(static_cast<std::size_t>(f.n), false);
  } else if (f.doc != set.base->doc || f.n != set.base->n) {
    const std::string members = f.doc != set.base->doc ? spec_differences(set.base->doc, f.doc) : std::string();
    throw UsageError(dir + " belongs to a different sweep than " + first_dir + " (sweep-spec.json differs in" + members +
                     (f.n != set.base->n ? " /shard (" + std::to_string(f.n) + " vs " + std::to_string(set.base->n) + " shards)" : "") + ")");
  }
  const std::string shard = std::to_string(f.k) + "/" + std::to_string(f.n);
  if (set.seen[static_cast<std::size_t>(f.k - 1)]) throw UsageError("shard " + shard + " given twice");
  set.seen[static_cast<std::size_t>(f.k - 1)] = true;
  CheckpointScan scan;
  int skipped = 0;
  const std::string fingerprint = spec_fingerprint(SweepSpec::from_json(f.doc, dir + "/sweep-spec.json"));
  for (const RunRecord& r : read_checkpoint(dir + "/checkpoint.jsonl", fingerprint, &scan))
    if (r.id % f.n != f.k - 1 || !set.runs.emplace(r.id, r).second) ++skipped;
  const int bad = scan.bad_lines + skipped;
  if (bad == 0) return;
  const std::string what = std::to_string(bad) + " line(s) that are not finished runs of this shard (unreadable, of another sweep, "
                           "out of range or repeated)";
  std::cerr << "crawlsim: warning: " << dir << "/checkpoint.jsonl: " << what << "; ignored\n";
  if (set.unreadable_note.empty()) set.unreadable_note = "; " + dir + "/checkpoint.jsonl has " + what;
}

}  // namespace

void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir, const std::string& command_line) {
  if (dirs.empty()) throw UsageError("crawlsim merge: give the shard folders to merge");
  const std::optional<nlohmann::json> existing = existing_output(dirs, out_dir);
  ShardSet set;
  for (const std::string& d : dirs) add_shard(set, d, dirs.front());
  const ShardFolder& base = *set.base;
  if (existing && *existing != base.doc)
    throw UsageError("crawlsim merge: --out " + out_dir + " holds a different sweep (sweep-spec.json differs in" +
                     spec_differences(base.doc, *existing) + "); choose another --out");
  std::optional<FolderLock> lock;
  if (existing)
    lock.emplace(out_dir + "/sweep-spec.json",
                 "crawlsim merge: --out " + out_dir + " is in use by a running sweep (wait for it, or stop it first)");
  for (int k = 0; k < base.n; ++k)
    if (!set.seen[static_cast<std::size_t>(k)])
      throw UsageError("shard " + std::to_string(k + 1) + "/" + std::to_string(base.n) + " is missing");
  const std::string spec_file = dirs.front() + "/sweep-spec.json";
  const SweepSpec spec = SweepSpec::from_json(base.doc, spec_file);
  const RobotConfig robot = parse_robot(spec.robot_source, spec_file + "#/robot");
  const auto stances = sweep_stances(spec, robot.model, sweep_terrains(spec, robot.model));
  std::vector<RunRecord> records;
  for (const RunSpec& r : enumerate_runs(spec)) {
    auto it = set.runs.find(r.id);
    if (it == set.runs.end())
      throw UsageError("run " + std::to_string(r.id) + " is missing from the shards (unfinished shard?" + set.unreadable_note + ")");
    records.push_back(it->second);
  }
  ensure_directory(out_dir);
  write_file_atomic(out_dir + "/sweep-spec.json", base.doc.dump(2) + "\n");
  std::string ckpt;
  for (const RunRecord& r : records) ckpt += r.to_json().dump() + "\n";
  write_file_atomic(out_dir + "/checkpoint.jsonl", ckpt);
  write_outputs(out_dir, spec, records, robot.model, stances,
                {{"command_line", command_line}, {"merged_from", dirs}, {"kernels", kernel_summary(records)}});
}

}  // namespace crawlsim
