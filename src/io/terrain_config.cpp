// SPDX-License-Identifier: MIT
#include "crawlsim/io/terrain_config.hpp"

#include <cmath>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {

namespace {

std::vector<Vec2> read_ring(const JsonNode& n) {
  const std::size_t size = n.array_size();
  if (size < 3 || size > static_cast<std::size_t>(limits::kMaxAreaVertices))
    n.fail("expected 3 to " + std::to_string(limits::kMaxAreaVertices) + " vertices");
  std::vector<Vec2> ring;
  for (std::size_t i = 0; i < size; ++i) {
    const JsonNode v = n.at(i);
    const Vec2 p = v.as_vec2();
    for (std::size_t k = 0; k < 2; ++k)
      if (std::abs(p[static_cast<Eigen::Index>(k)]) > limits::kMaxWorldCoordinate)
        v.at(k).fail("coordinate must be " + limits::range_text(-limits::kMaxWorldCoordinate, limits::kMaxWorldCoordinate) + " m");
    ring.push_back(p);
  }
  return ring;
}

CellField read_cells(const JsonNode& n) {
  n.require_object();
  n.allow_only({"size", "density", "seed", "clear"});
  CellField c;
  c.size = n.number_in("size", limits::kMinTerrainCell, limits::kMaxTerrainCell);
  c.density = n.number_in("density", 0.0, limits::kMaxTerrainDensity);
  const JsonNode seed = n.at("seed");
  const double s = seed.as_number_in(0.0, limits::kMaxSeed);
  if (s != std::floor(s)) seed.fail("expected a whole number");
  c.seed = static_cast<std::uint64_t>(s);
  if (n.has("clear")) {
    const JsonNode box = n.at("clear");
    if (box.array_size() != 2) box.fail("expected [[xmin, ymin], [xmax, ymax]]");
    for (std::size_t k = 0; k < 2; ++k) {
      const Vec2 p = box.at(k).as_vec2();
      if (p.cwiseAbs().maxCoeff() > limits::kMaxWorldCoordinate) box.at(k).fail("coordinate out of range");
      c.clear_W[k] = p;
    }
    if (!(c.clear_W[0].x() <= c.clear_W[1].x() && c.clear_W[0].y() <= c.clear_W[1].y()))
      box.fail("the first corner must be the lower left one");
  }
  return c;
}

}  // namespace

TerrainConfig parse_terrain(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.require_object();
  root.allow_only({"$schema", "name", "description", "clearance", "zones", "cells"});
  TerrainConfig cfg;
  cfg.source = doc;
  cfg.file = file;
  Terrain& t = cfg.terrain;
  t.name = root.string_or("name", "terrain");
  root.string_or("description", "");
  t.clearance = root.number_in_or("clearance", 1e-3, limits::kMinTerrainClearance, limits::kMaxTerrainClearance);
  if (root.has("zones")) {
    const JsonNode zones = root.at("zones");
    const std::size_t n = zones.array_size();
    if (n > static_cast<std::size_t>(limits::kMaxTerrainZones)) zones.fail("at most " + std::to_string(limits::kMaxTerrainZones) + " zones");
    long total_vertices = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const JsonNode z = zones.at(i);
      z.require_object();
      z.allow_only({"outer", "holes"});
      ZonePolygon zone;
      zone.outer_W = read_ring(z.at("outer"));
      if (z.has("holes")) {
        const JsonNode holes = z.at("holes");
        if (holes.array_size() > static_cast<std::size_t>(limits::kMaxZoneHoles))
          holes.fail("at most " + std::to_string(limits::kMaxZoneHoles) + " holes");
        for (std::size_t h = 0; h < holes.array_size(); ++h) zone.holes_W.push_back(read_ring(holes.at(h)));
      }
      total_vertices += static_cast<long>(zone.outer_W.size());
      for (const auto& h : zone.holes_W) total_vertices += static_cast<long>(h.size());
      if (total_vertices > limits::kMaxTerrainVertices)
        z.fail("the zones have more than " + std::to_string(limits::kMaxTerrainVertices) + " vertices in all");
      if (const std::string problem = Terrain::zone_problem(zone); !problem.empty()) z.fail(problem);
      t.zones.push_back(std::move(zone));
    }
  }
  if (root.has("cells")) t.cells = read_cells(root.at("cells"));
  t.decompose();
  return cfg;
}

TerrainConfig load_terrain_file(const std::string& path) { return parse_terrain(load_json_file(path), path); }

nlohmann::json cell_terrain_json(const CellField& c, double clearance, const std::string& name) {
  return {{"name", name},
          {"description", "random forbidden cells: each " + format_double(c.size, "%g") + "-m cell forbidden with probability " +
                              format_double(c.density, "%g") + " (seed " + std::to_string(c.seed) + "), the start area kept free"},
          {"clearance", clearance},
          {"cells",
           {{"size", c.size},
            {"density", c.density},
            {"seed", c.seed},
            {"clear", {{c.clear_W[0].x(), c.clear_W[0].y()}, {c.clear_W[1].x(), c.clear_W[1].y()}}}}}};
}

namespace {
std::array<Vec2, 2> reach_box(const RobotModel& robot) {
  Vec2 lo = robot.legs[0].area.vertices_B().front(), hi = lo;
  for (const LegModel& leg : robot.legs)
    for (const Vec2& v : leg.area.vertices_B()) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  return {lo, hi};
}

}  // namespace

std::array<Vec2, 2> start_clear_box(const RobotModel& robot, double cell) {
  const auto [lo, hi] = reach_box(robot);
  const auto clean = [](const Vec2& v) { return Vec2(tidy_decimal(v.x()), tidy_decimal(v.y())); };
  return {clean(lo - Vec2(cell, cell)), clean(hi + Vec2(cell, cell))};
}

std::string cell_size_problem(const RobotModel& robot, double cell) {
  const auto [lo, hi] = reach_box(robot);
  const double span = (hi - lo).maxCoeff();
  if (span / cell <= limits::kMaxTerrainCellsAcross) return "";
  return "cells of " + format_double(cell, "%g") + " m are too small for this robot's reach (" + format_double(span, "%g") +
         " m: at most " + format_double(limits::kMaxTerrainCellsAcross, "%g") + " cells across)";
}

void check_terrain_for_robot(const Terrain& terrain, const RobotModel& robot, const std::string& file,
                             const std::vector<double>& start_directions) {
  if (terrain.cells)
    if (const std::string problem = cell_size_problem(robot, terrain.cells->size); !problem.empty())
      throw ConfigError(file, "/cells/size", problem);
  for (const LegModel& leg : robot.legs)
    if (terrain.forbidden(leg.initial_foot_B))
      throw ConfigError(file, "", "the initial foot of " + std::string(leg_name(leg.id)) +
                                      " is on forbidden ground (the stance must start on allowed ground)");
  if (!robot.start_com_offset_motion) return;
  for (double direction : start_directions) {
    const PerLeg<Vec2> feet_B = robot.initial_feet_B(direction);
    for (const LegModel& leg : robot.legs)
      if (terrain.forbidden(feet_B[leg.id]))
        throw ConfigError(file, "", "the initial foot of " + std::string(leg_name(leg.id)) + " is on forbidden ground when the stance turns to " +
                                        format_double(direction * 180.0 / kPi, "%g") + " deg (the stance must start on allowed ground)");
  }
}

}  // namespace crawlsim
