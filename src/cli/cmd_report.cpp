// SPDX-License-Identifier: MIT
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/report/report.hpp"

namespace crawlsim::cli {

int cmd_report(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim report options");
  desc.add_options()("help,h", "show this help");
  po::options_description all;
  all.add(desc).add_options()("dir", po::value<std::string>(), "");
  po::positional_options_description pos;
  pos.add("dir", 1);
  const auto vm = parse_options("report", all, args, &pos);
  if (vm.count("help") || !vm.count("dir")) {
    print_help("crawlsim report DIR", desc,
               "  crawlsim report results      # DIR/{crab,turn,crab-turn}/max_velocity.csv -> DIR/report.html, report.md\n");
    return vm.count("help") ? kExitOk : kExitBadInput;
  }
  const std::string report = write_report(vm["dir"].as<std::string>());
  std::cout << "report: " << report << "\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
