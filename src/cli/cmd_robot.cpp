// SPDX-License-Identifier: MIT
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_import.hpp"
#include "crawlsim/report/robot_drawing.hpp"
#include "robot_summary.hpp"

namespace crawlsim::cli {

namespace {

std::vector<double> numbers(const std::string& text, char sep, std::size_t count, const std::string& option, double lo, double hi) {
  std::vector<double> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == sep) {
      const auto v = parse_number(std::string_view(text).substr(start, i - start));
      if (!v || !(*v >= lo && *v <= hi))
        throw UsageError("--" + option + ": expected " + std::to_string(count) + " numbers in [" + format_double(lo, "%g") + ", " +
                         format_double(hi, "%g") + "] separated by '" + sep + "', got '" + text + "'");
      out.push_back(*v);
      start = i + 1;
    }
  if (out.size() != count)
    throw UsageError("--" + option + ": expected " + std::to_string(count) + " numbers separated by '" + sep + "', got '" + text + "'");
  return out;
}

std::vector<std::string> feet_option(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ',') {
      out.push_back(text.substr(start, i - start));
      if (out.back().empty()) throw UsageError("--feet: an empty link name in '" + text + "'");
      start = i + 1;
    }
  if (out.size() != 4) throw UsageError("--feet: expected four foot link names A,B,C,D, got " + std::to_string(out.size()));
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (out[i] == out[j]) throw UsageError("--feet: link '" + out[i] + "' named twice");
  return out;
}

std::string svg_beside(const std::string& json_path) {
  return json_path.size() > 5 && json_path.substr(json_path.size() - 5) == ".json" ? json_path.substr(0, json_path.size() - 5) + ".svg"
                                                                                   : json_path + ".svg";
}

/// What a careful user should hear about an imported robot: swings checked at one height only,
/// areas of different legs overlapping (their feet could collide), a negative gap d.
std::vector<std::string> import_warnings(const RobotModel& r, const UrdfImportOptions& opt) {
  std::vector<std::string> out;
  if (!opt.height_range_m && r.transfer.clearance > 0.0)
    out.push_back("the areas hold at the base height only; a swing lifts the foot by the clearance (" +
                  format_double(r.transfer.clearance, "%g") + " m) and may leave the joint limits: --height-range " +
                  format_double(std::max(1e-3, opt.height_m - r.transfer.clearance), "%g") + ":" + format_double(opt.height_m, "%g") +
                  " keeps every swing in reach");
  for (std::size_t i = 0; i < r.legs.size(); ++i)
    for (std::size_t j = i + 1; j < r.legs.size(); ++j) {
      bool overlap = false;
      for (const Vec2& v : r.legs[i].area.vertices_B()) overlap = overlap || r.legs[j].area.inner_distance_B(v) > 0.0;
      for (const Vec2& v : r.legs[j].area.vertices_B()) overlap = overlap || r.legs[i].area.inner_distance_B(v) > 0.0;
      if (overlap)
        out.push_back("the areas of " + std::string(leg_name(r.legs[i].id)) + " and " + std::string(leg_name(r.legs[j].id)) +
                      " overlap: crawlsim does not model leg collisions (narrow the joint limits in the URDF)");
    }
  if (r.gap_d() < 0.0) out.push_back("front and rear areas overlap along x (gap d < 0): eq. (4)'s V_max does not apply");
  return out;
}

UrdfImportOptions import_options(const po::variables_map& vm) {
  UrdfImportOptions o;
  if (!vm.count("height")) throw UsageError("crawlsim robot --from-urdf: --height H is required (the base link's origin above the ground [m])");
  bounded_option(vm, "height", 1e-3, limits::kMaxLength, o.height_m);
  if (vm.count("feet")) o.feet = feet_option(vm["feet"].as<std::string>());
  if (vm.count("height-range")) {
    const auto r = numbers(vm["height-range"].as<std::string>(), ':', 2, "height-range", 1e-3, limits::kMaxLength);
    if (!(r[0] < r[1])) throw UsageError("--height-range: LO must be smaller than HI");
    if (!(o.height_m >= r[0] && o.height_m <= r[1])) throw UsageError("--height-range: must contain --height");
    o.height_range_m = Eigen::Vector2d(r[0], r[1]);
  }
  if (vm.count("com-offset")) {
    const auto c = numbers(vm["com-offset"].as<std::string>(), ',', 2, "com-offset", -limits::kMaxLength, limits::kMaxLength);
    o.com_offset_m = Vec2(c[0], c[1]);
  }
  bounded_option(vm, "foot-speed", limits::kMinFootSpeed, limits::kMaxFootSpeed, o.foot_speed);
  bounded_option(vm, "clearance", 0.0, limits::kMaxLength, o.clearance);
  return o;
}

int from_urdf(const po::variables_map& vm) {
  if (!vm.count("out")) throw UsageError("crawlsim robot --from-urdf: --out robot.json is required (see --help)");
  const std::string out = vm["out"].as<std::string>();
  if (out.empty() || out.back() == '/' || std::filesystem::is_directory(out))
    throw UsageError("--out must name the robot file (robot.json), not a folder: " + out);
  const UrdfImportOptions opt = import_options(vm);
  const std::string urdf = vm["from-urdf"].as<std::string>();
  std::error_code ec;
  if (std::filesystem::exists(out) && std::filesystem::equivalent(out, urdf, ec))
    throw UsageError("--out " + out + " is the URDF being imported: name another file");
  std::cerr << "crawlsim robot: importing " << urdf << " ...\n";
  const UrdfImport imp = import_urdf_file(urdf, opt);
  const RobotConfig robot = parse_robot(imp.robot, out);
  std::vector<std::pair<std::string, std::string>> files{{out, imp.robot.dump(2) + "\n"}};
  if (vm.count("svg")) files.emplace_back(svg_beside(out), robot_top_view(robot.model, "Robot " + robot.model.name + " (imported, B)"));
  if (const auto parent = std::filesystem::path(out).parent_path(); !parent.empty()) ensure_directory(parent.string());
  write_files_atomic(files);
  std::cout << robot_summary_text(robot, &imp);
  for (const std::string& w : import_warnings(robot.model, opt)) std::cerr << "crawlsim: warning: " << w << "\n";
  std::cout << "wrote " << out << (vm.count("svg") ? " and " + svg_beside(out) : std::string()) << "\n";
  return kExitOk;
}

int check(const po::variables_map& vm) {
  const std::string path = vm["check"].as<std::string>();
  const RobotConfig robot = load_robot_file(path);
  const RobotCheck c = check_robot_areas(robot.model);
  std::cout << robot_summary_text(robot, nullptr) << format_robot_check(c);
  if (vm.count("svg")) {
    const std::string svg = svg_beside(path);
    write_file_atomic(svg, robot_top_view(robot.model, "Robot " + robot.model.name + " (B)"));
    std::cout << "wrote " << svg << "\n";
  }
  return c.all_reachable ? kExitOk : kExitFailed;
}

}  // namespace

int cmd_robot(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim robot options");
  desc.add_options()("help,h", "show this help")
      ("from-urdf", po::value<std::string>(), "import a URDF (base link + four legs of three revolute joints)")
      ("height", po::value<double>(), "the base link's origin above flat ground, body level [m] (with --from-urdf)")
      ("feet", po::value<std::string>(), "the four foot links A,B,C,D (default: the deepest link of each chain)")
      ("height-range", po::value<std::string>(), "LO:HI: areas hold at every base height in it [m] (swing clearance)")
      ("com-offset", po::value<std::string>(), "X,Y: initial CoM offset from the feet's centroid [m] (initial_stance)")
      ("foot-speed", po::value<double>(), "transfer foot speed [m/s] (default 5)")
      ("clearance", po::value<double>(), "transfer ground clearance [m] (default 0.1)")
      ("out", po::value<std::string>(), "robot config to write (with --from-urdf)")
      ("check", po::value<std::string>(), "print a robot config's summary and check its areas against its kinematics")
      ("svg", "also draw the robot's top view (robot.svg beside the .json)");
  const auto vm = parse_options("robot", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim robot --from-urdf FILE.urdf --height H [--feet A,B,C,D] [--height-range LO:HI] [--com-offset X,Y]\n"
               "                      [--foot-speed V] [--clearance C] --out robot.json [--svg]\n"
               "       crawlsim robot --check robot.json [--svg]",
               desc,
               "  crawlsim robot --from-urdf configs/urdf/mammal.urdf --height 0.4 --out robots/mammal.json --svg\n"
               "  crawlsim robot --check robots/mammal.json\n"
               "  crawlsim simulate --robot robots/mammal.json --speed 0.1 --out runs/mammal\n"
               "The import writes one polygon area per leg derived from its kinematics (docs/model.md), the legs'\n"
               "joint chains, the body's mass and CoM from the inertials; --check re-checks every point of the areas.\n"
               "exit 1 when --check finds a point of an area out of its leg's reach\n");
    return kExitOk;
  }
  exclusive(vm, "from-urdf", "check");
  if (vm.count("from-urdf")) return from_urdf(vm);
  for (const char* o : {"height", "feet", "height-range", "com-offset", "foot-speed", "clearance", "out"})
    if (vm.count(o)) throw UsageError(std::string("--") + o + " belongs to --from-urdf");
  if (vm.count("check")) return check(vm);
  throw UsageError("crawlsim robot: give --from-urdf FILE.urdf or --check robot.json (see --help)");
}

}  // namespace crawlsim::cli
