// SPDX-License-Identifier: MIT
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/experiment/sweep_envelope.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/envelope_config.hpp"
#include "crawlsim/io/json_reader.hpp"

namespace crawlsim::cli {

namespace {

/// --out must be a .json file, and not an existing file of the sweep or reproduce folder DIR.
void refuse_overwriting_sweeps(const std::string& dir, const std::string& out) {
  namespace fs = std::filesystem;
  if (fs::path(out).extension() != ".json") throw UsageError("--out must name a .json file (the envelope): " + out);
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  const fs::path file = fs::weakly_canonical(out, ec), root = fs::weakly_canonical(dir, ec);
  const auto [end, _] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  if (end == root.end())
    throw UsageError("--out " + out + " is a file of the folder " + dir +
                     " the envelope is read from: give a file outside it, or a new one");
}

}  // namespace

int cmd_envelope(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim envelope options");
  EnvelopeBuildParams params;
  desc.add_options()("help,h", "show this help")
      ("quantile", po::value<double>()->default_value(params.quantile, "0.25"),
       "quantile over starts per sweep cell, 0 ... 1 (0.25: three starts in four walk at the speed)")
      ("out", po::value<std::string>(), "envelope file to write (E.json; required)");
  po::options_description all;
  all.add(desc).add_options()("dir", po::value<std::string>(), "");
  po::positional_options_description pos;
  pos.add("dir", 1);
  const auto vm = parse_options("envelope", all, args, &pos);
  if (vm.count("help")) {
    print_help("crawlsim envelope DIR [--quantile Q] --out E.json", desc,
               "  crawlsim envelope sweeps/crab --out envelopes/crab.json\n"
               "  crawlsim envelope results --quantile 0.5 --out envelopes/all.json   # a reproduce folder: all three sweeps\n"
               "  crawlsim simulate --motion configs/motions/mission.json --envelope envelopes/all.json --out runs/m\n"
               "DIR is a sweep folder (its max_velocity.csv) or a reproduce folder (crab/, turn/, crab-turn/). Per free gait,\n"
               "the highest safe speed per crab angle and curvature 1/r (left +): crab rows at curvature 0, turn and\n"
               "crab-turn rows at crab angle 0; with starts the chosen quantile of the highest successful speed over them\n"
               "(linear between the min, q1, median, q3, max columns), else max_success_speed_mps. A combination not\n"
               "measured takes the lowest measured value of its crab angle or its curvature (docs/model.md,\n"
               "\"Velocity limiter\"; the file: docs/configs.md, \"Envelope\").\n");
    return kExitOk;
  }
  if (!vm.count("dir")) throw UsageError("crawlsim envelope: give the sweep or reproduce folder DIR (see --help)");
  if (!vm.count("out")) throw UsageError("crawlsim envelope: --out E.json is required (see --help)");
  bounded_option(vm, "quantile", 0.0, 1.0, params.quantile);
  const std::string out = vm["out"].as<std::string>();
  if (out.back() == '/') throw UsageError("--out must name the envelope file (E.json), not a folder: " + out);
  refuse_overwriting_sweeps(vm["dir"].as<std::string>(), out);
  const VelocityEnvelope env = build_envelope(vm["dir"].as<std::string>(), params);
  const std::string text = envelope_text(env);
  parse_envelope(parse_json_text(text, out), out);
  if (const auto parent = std::filesystem::path(out).parent_path(); !parent.empty()) ensure_directory(parent.string());
  write_file_atomic(out, text);
  std::cout << "envelope: " << out << ";";
  for (const EnvelopeTable& t : env.tables)
    std::cout << " " << t.gait << " " << t.crab_angles_deg.size() << " crab angles x " << t.curvatures.size() << " curvatures;";
  std::cout << " quantile " << format_shortest(params.quantile) << "\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
