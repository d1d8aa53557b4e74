// SPDX-License-Identifier: MIT
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/terrain_config.hpp"
#include "crawlsim/report/terrain_drawing.hpp"

namespace crawlsim::cli {

namespace {

/// --extent X0:X1:Y0:Y1 [m].
std::pair<Vec2, Vec2> extent_option(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ':')) {
    const auto x = parse_number(part);
    if (!x || std::abs(*x) > limits::kMaxWorldCoordinate)
      throw UsageError("--extent: expected X0:X1:Y0:Y1 in metres within ±1e5, got '" + text + "'");
    v.push_back(*x);
  }
  if (v.size() != 4 || !(v[0] < v[1]) || !(v[2] < v[3]))
    throw UsageError("--extent: expected X0:X1:Y0:Y1 with X0 < X1 and Y0 < Y1, got '" + text + "'");
  return {Vec2(v[0], v[2]), Vec2(v[1], v[3])};
}

}  // namespace

int cmd_terrain(const std::vector<std::string>& args) {
  po::options_description desc("crawlsim terrain options");
  desc.add_options()("help,h", "show this help")
      ("density", po::value<double>(), "probability that a cell is forbidden, 0 ... 0.9 (required)")
      ("cell", po::value<double>()->default_value(0.1, "0.1"), "cell edge [m]")
      ("seed", po::value<std::string>()->default_value("0"), "seed of the cells (0 ... 2^53-1)")
      ("clearance", po::value<double>()->default_value(1e-3), "footholds keep this distance from forbidden ground [m]")
      ("robot", po::value<std::string>(), "robot whose start area is kept free (default: embedded dresscher2014)")
      ("extent", po::value<std::string>()->default_value("-2:30:-3:3"), "window X0:X1:Y0:Y1 [m] drawn and counted")
      ("svg", "also draw the window into OUT with .svg for .json")
      ("out", po::value<std::string>(), "terrain file to write (required)");
  const auto vm = parse_options("terrain", desc, args);
  if (vm.count("help")) {
    print_help("crawlsim terrain --density D [--cell 0.1] [--seed S] [--clearance 0.001] [--robot R.json]\n"
               "                        [--extent X0:X1:Y0:Y1] [--svg] --out T.json",
               desc,
               "  crawlsim terrain --density 0.2 --seed 7 --out terrains/d20.json --svg\n"
               "  crawlsim simulate --terrain terrains/d20.json --speed 0.3 --out runs/d20\n"
               "  crawlsim sweep --motion crab --angles 0 --terrain terrains/d20.json --out sweeps/d20\n"
               "Random cells: each cell [i c, (i+1) c] x [j c, (j+1) c] is forbidden with probability D, decided by a\n"
               "counter-based random number of (seed, i, j), so the terrain covers the whole plane and a seed always\n"
               "gives the same cells; cells meeting the box of the robot's reachable areas at the start, grown by one\n"
               "cell, are kept free. The file\n"
               "holds the definition (a few lines); --extent only chooses what --svg draws and what is counted.\n");
    return kExitOk;
  }
  if (!vm.count("out")) throw UsageError("crawlsim terrain: --out T.json is required (see --help)");
  if (!vm.count("density")) throw UsageError("crawlsim terrain: --density D is required (see --help)");
  CellField cells;
  bounded_option(vm, "density", 0.0, limits::kMaxTerrainDensity, cells.density);
  bounded_option(vm, "cell", limits::kMinTerrainCell, limits::kMaxTerrainCell, cells.size);
  double clearance = 1e-3;
  bounded_option(vm, "clearance", limits::kMinTerrainClearance, limits::kMaxTerrainClearance, clearance);
  cells.seed = parse_seed(vm["seed"].as<std::string>());
  const RobotConfig robot = load_robot_option(vm);
  if (const std::string problem = cell_size_problem(robot.model, cells.size); !problem.empty())
    throw UsageError("--cell: " + problem);
  cells.clear_W = start_clear_box(robot.model, cells.size);
  const auto [lo, hi] = extent_option(vm["extent"].as<std::string>());
  if (((hi - lo).x() / cells.size + 3) * ((hi - lo).y() / cells.size + 3) > 1e6)
    throw UsageError("--extent: the window holds more than 1e6 cells of " + format_double(cells.size, "%g") +
                     " m (to count and draw); choose a smaller window");
  const std::string out = vm["out"].as<std::string>();
  const std::string name = "cells-d" + format_double(cells.density, "%g") + "-s" + std::to_string(cells.seed);
  const nlohmann::json doc = cell_terrain_json(cells, clearance, name);
  const TerrainConfig cfg = parse_terrain(doc, out);
  check_terrain_for_robot(cfg.terrain, robot.model, out);
  const auto [forbidden, all] = cfg.terrain.cell_count(lo, hi);
  std::string svg_path, svg;
  if (vm.count("svg")) {
    svg_path = out.size() > 5 && out.substr(out.size() - 5) == ".json" ? out.substr(0, out.size() - 5) + ".svg" : out + ".svg";
    svg = terrain_figure(cfg.terrain, lo, hi, "Terrain " + name + " (W, window of --extent)");
  }
  if (!out.empty() && out.back() == '/') throw UsageError("--out must name the terrain file (T.json), not a folder: " + out);
  if (const auto parent = std::filesystem::path(out).parent_path(); !parent.empty()) ensure_directory(parent.string());
  std::vector<std::pair<std::string, std::string>> files{{out, doc.dump(2) + "\n"}};
  if (!svg_path.empty()) files.emplace_back(svg_path, svg);
  write_files_atomic(files);
  std::cout << "terrain: " << out << (svg_path.empty() ? "" : " and " + svg_path) << "; " << forbidden << " of " << all
            << " cells in the window forbidden (" << format_double(all > 0 ? 100.0 * forbidden / all : 0.0, "%.1f") << " %)\n";
  return kExitOk;
}

}  // namespace crawlsim::cli
