// SPDX-License-Identifier: MIT
#include "sweep_options.hpp"
#include "crawlsim/core/errors.hpp"

namespace crawlsim::cli {

int cmd_merge(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim merge options");
  desc.add_options()("help,h", "show this help")("out", po::value<std::string>(), "output folder (required)");
  po::options_description all;
  all.add(desc).add_options()("dirs", po::value<std::vector<std::string>>()->multitoken(), "");
  po::positional_options_description pos;
  pos.add("dirs", -1);
  const auto vm = parse_options("merge", all, args, &pos);
  if (vm.count("help")) {
    print_help("crawlsim merge DIR... --out OUT", desc,
               "  crawlsim merge shards/1 shards/2 shards/3 shards/4 --out sweeps/crab\n"
               "OUT gets the same runs.csv, max_velocity.csv and sweep.json as an unsharded sweep\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim merge: --out OUT is required");
  if (!vm.count("dirs")) throw UsageError("crawlsim merge: give the shard folders");
  merge_sweeps(vm["dirs"].as<std::vector<std::string>>(), vm["out"].as<std::string>(), joined("merge", args));
  return kExitOk;
}

}  // namespace crawlsim::cli
