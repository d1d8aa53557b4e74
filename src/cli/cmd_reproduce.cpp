// SPDX-License-Identifier: MIT
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "sweep_options.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/version.hpp"
#include "crawlsim/gait/periodic_gait.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/report/report.hpp"
#include "crawlsim/theory/directional_vmax.hpp"
#include "crawlsim/theory/vmax.hpp"

namespace crawlsim::cli {

namespace {

/// The grid options of a reproduce command line as given (option name → its value), file paths
/// made absolute, for DIR/reproduce-options.json.
nlohmann::json grid_tokens(const po::options_description& desc, const std::vector<std::string>& args) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& o : po::command_line_parser(args).options(desc).style(parser_style()).run().options) {
    if (!is_grid_option(o.string_key) || o.value.size() != 1) continue;
    const bool file = (o.string_key == "robot" || o.string_key == "gait") && std::filesystem::exists(o.value.front());
    out[o.string_key] = file ? std::filesystem::absolute(o.value.front()).string() : o.value.front();
  }
  return out;
}

/// The grid options saved in a reproduce-options.json (name, value), checked: grid options only,
/// each a value, not a flag.
std::vector<std::pair<std::string, std::string>> saved_options(const std::string& path) {
  const nlohmann::json doc = load_json_file(path);
  const JsonNode root(doc, path, "");
  root.allow_only({"options"});
  const JsonNode options = root.at("options");
  options.require_object();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : options.raw().items()) {
    const JsonNode v = options.at(key);
    if (!is_grid_option(key)) v.fail("not a grid option of crawlsim reproduce");
    const std::string text = v.as_string();
    const bool flag = !text.empty() && text.front() == '-' && !(text.size() > 1 && std::isdigit(static_cast<unsigned char>(text[1])));
    if (text.empty() || flag) v.fail("expected the option's value, found \"" + text + "\"");
    out.emplace_back(key, text);
  }
  return out;
}

/// `reproduce --resume`: the options saved by the interrupted reproduction that are not given
/// now, then the ones given now (UsageError when the folder holds no reproduction).
std::vector<std::string> saved_reproduction(const std::string& out, const std::vector<std::string>& args,
                                            const po::variables_map& vm) {
  const std::string path = out + "/reproduce-options.json";
  std::vector<std::string> merged;
  if (std::filesystem::exists(path)) {
    for (const auto& [key, text] : saved_options(path))
      if (!given(vm, key.c_str())) merged.insert(merged.end(), {"--" + key, text});
  } else if (!std::filesystem::exists(out + "/crab/sweep-spec.json")) {  // a folder of an older crawlsim has sweeps only
    throw UsageError(out + ": nothing to resume (no reproduce-options.json: was a reproduction started in this folder?)");
  }
  merged.insert(merged.end(), args.begin(), args.end());
  return merged;
}

int run_reproduction(const po::options_description& all, const po::variables_map& vm, const std::vector<std::string>& args);
}  // namespace

int cmd_reproduce(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim reproduce options");
  desc.add_options()("help,h", "show this help")
      ("out", po::value<std::string>()->default_value("results"), "report folder")
      ("angles", po::value<std::string>()->default_value(kDefaultAngles), "Fig. 13a crab angles")
      ("radii", po::value<std::string>()->default_value("0.25:3:0.25"), "Fig. 13b/c radii [m]")
      ("resume", "continue an interrupted reproduction (with the grid options it was started with)");
  add_grid_options(desc, false);
  po::options_description all;  // --terrain is not a reproduce option, but gets a clear message
  all.add(desc).add_options()("terrain", po::value<std::string>(), "");
  const auto vm = parse_options("reproduce", all, args);
  if (vm.count("help")) {
    print_help("crawlsim reproduce [--out results] [--jobs N] [--robot R.json] [--starts N [--seed S]]\n"
               "                          [--kernel filtered|exact] [--resume]", desc,
               "  crawlsim reproduce                     # the paper's Fig. 13 a-c and eq. (5) into results/\n"
               "  crawlsim reproduce --out r --speeds 0.05:1.1:0.1 --angles 0:345deg:45deg   # a quick look\n"
               "  crawlsim reproduce --out r-exact --kernel exact   # the exact reference: the same files, slower\n"
               "  crawlsim reproduce --starts 16 --out r16         # 16 stances per cell: medians, quartile bands\n"
               "  crawlsim reproduce --terrain-density 0:0.4:0.05 --terrain-seeds 10 --out rt   # + forward on terrains\n"
               "writes OUT/{crab,turn,crab-turn}/ sweeps (with --terrain-density also OUT/terrain/: forward, crab angle 0, on\n"
               "random terrains), OUT/vmax.json, OUT/report.html, OUT/report.md, OUT/fig13*.svg, OUT/robot.svg\n");
    return kExitOk;
  }
  if (vm.count("terrain"))
    throw UsageError("crawlsim reproduce takes --terrain-density (random terrains); run one terrain file with crawlsim sweep --terrain");
  if (!vm.count("resume")) return run_reproduction(desc, vm, args);
  const auto merged = saved_reproduction(vm["out"].as<std::string>(), args, vm);
  return run_reproduction(desc, parse_options("reproduce", desc, merged), merged);
}

namespace {
/// The reproduction itself, from parsed options (with --resume: the saved ones merged in).
int run_reproduction(const po::options_description& all, const po::variables_map& vm, const std::vector<std::string>& args) {
  const std::string out = vm["out"].as<std::string>();
  const RobotConfig robot = load_robot_option(vm);
  std::vector<std::pair<std::string, SweepSpec>> sweeps;
  for (MotionType m : {MotionType::Crab, MotionType::Turn, MotionType::CrabTurn}) {
    SweepSpec spec = make_spec(m, vm, robot, vm[m == MotionType::Crab ? "angles" : "radii"].as<std::string>(), "left");
    spec.terrain = TerrainSweep{};
    sweeps.emplace_back(motion_type_name(m), std::move(spec));
  }
  if (vm.count("terrain-density")) sweeps.emplace_back("terrain", make_spec(MotionType::Crab, vm, robot, "0", "left"));
  for (const auto& [name, spec] : sweeps) {
    const std::string dir = out + "/" + name;
    if (!vm.count("resume") && std::filesystem::exists(dir + "/sweep-spec.json"))
      throw UsageError(dir + " already holds a sweep: continue the reproduction with --resume, or choose another --out");
  }
  const SweepOptions base = make_options(vm, out, "", joined("reproduce", args));
  const VmaxResult paper = compute_vmax(VmaxInputs{});
  const VmaxResult geom = compute_vmax(vmax_inputs_from_robot(robot.model, robot.file));
  const double stroke = robot.model.stroke_x();
  const double periodic_top = PeriodicGait::top_speed(stroke, robot.model.transfer.foot_speed, robot.model.transfer.clearance);
  ensure_directory(out);
  if (!vm.count("resume")) write_file_atomic(out + "/reproduce-options.json", nlohmann::json{{"options", grid_tokens(all, args)}}.dump(2) + "\n");
  nlohmann::json curve = nlohmann::json::array();
  for (int deg = 0; deg < 360; ++deg) {
    const auto v = directional_vmax(robot.model, deg * kPi / 180.0).vmax;
    nlohmann::json point{{"crab_angle_deg", deg}};
    point["V"] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    curve.push_back(point);
  }
  write_file_atomic(out + "/vmax.json",
                    nlohmann::json{{"paper_eq5", vmax_to_json(paper)},
                                   {"robot", vmax_to_json(geom)},
                                   {"robot_file", robot.file},
                                   {"robot_name", robot.model.name},
                                   {"robot_description", robot.source.value("description", std::string())},
                                   {"crab_angle_curve", curve},
                                   {"periodic_top_speed", periodic_top}}
                            .dump(2) + "\n");
  const auto t_start = std::chrono::steady_clock::now();
  for (const auto& [name, spec] : sweeps) {
    SweepOptions opt = base;
    opt.out_dir = out + "/" + name;
    opt.label = (name == "terrain" ? "terrain " : "fig13 ") + name;
    opt.resume = vm.count("resume") > 0;
    run_sweep(robot, spec, opt);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  write_file_atomic(out + "/provenance.json",
                    nlohmann::json{{"crawlsim_version", std::string(version())}, {"command_line", base.command_line},
                                   {"jobs", base.jobs}, {"kernel", kernel_name(base.kernel)}, {"wall_time_s", wall}}
                            .dump(2) + "\n");
  const std::string report = write_report(out);
  std::cout << "report: " << report << "\n";
  return kExitOk;
}
}  // namespace

}  // namespace crawlsim::cli
