// SPDX-License-Identifier: MIT
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/moving_mass_config.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <CGAL/Polygon_2.h>

#include "crawlsim/core/format.hpp"
#include "crawlsim/geometry/support_pattern.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/per_leg.hpp"
#include "crawlsim/io/chain_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/motion/motion_profile.hpp"
#include "crawlsim/robot/joint_chain.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"

namespace crawlsim {

namespace {

Vec2 bounded_point(const JsonNode& n) {
  const Vec2 p = n.as_vec2();
  for (std::size_t i = 0; i < 2; ++i)
    if (std::abs(p[static_cast<Eigen::Index>(i)]) > limits::kMaxLength)
      n.at(i).fail("coordinate must be " + limits::range_text(-limits::kMaxLength, limits::kMaxLength) + " m");
  return p;
}

double length_or(const JsonNode& n, const std::string& key, std::optional<double> fallback, NumberRule rule) {
  if (!n.has(key) && fallback) return *fallback;
  const double v = n.number(key, rule);
  if (v > limits::kMaxLength) n.at(key).fail("must be at most " + std::to_string(static_cast<int>(limits::kMaxLength)) + " m");
  return v;
}

Eigen::Vector2d read_limits(const JsonNode& n, const std::string& key, const Eigen::Vector2d& fallback, double bound) {
  if (!n.has(key)) return fallback;
  const JsonNode l = n.at(key);
  if (l.array_size() != 2) l.fail("expected [min, max]");
  const double lo = l.at(std::size_t{0}).as_number_in(-bound, bound);
  const Eigen::Vector2d v(lo, l.at(std::size_t{1}).as_number_in(-bound, bound));
  if (!(v.x() < v.y())) l.fail("min must be smaller than max");
  return v;
}

std::vector<Vec2> read_polygon(const JsonNode& area) {
  const JsonNode verts = area.at("vertices");
  const std::size_t n = verts.array_size();
  if (n < 3) verts.fail("a polygon needs at least 3 vertices, found " + std::to_string(n));
  if (n > static_cast<std::size_t>(limits::kMaxAreaVertices))
    verts.fail("a reachable area may have at most " + std::to_string(limits::kMaxAreaVertices) + " vertices, found " +
               std::to_string(n));
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < n; ++i) pts.push_back(bounded_point(verts.at(i)));
  CGAL::Polygon_2<exact::Kernel> poly;
  for (const Vec2& p : pts) poly.push_back(exact::Kernel::Point_2(p.x(), p.y()));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (pts[i] == pts[j]) verts.at(j).fail("repeats vertex " + std::to_string(i));
  bool collinear = true;
  for (std::size_t i = 2; i < n; ++i)
    collinear = collinear && CGAL::collinear(poly[0], poly[1], poly[static_cast<int>(i)]);
  if (collinear) verts.fail("polygon has zero area (all vertices on one line)");
  if (!poly.is_simple()) verts.fail("polygon is self-intersecting (not simple)");
  if (poly.area() == 0) verts.fail("polygon has zero area");
  if (!poly.is_convex()) verts.fail("reachable area must be convex (the foothold search relies on it)");
  if (const double a = std::abs(CGAL::to_double(poly.area())); a < limits::kMinAreaSize)
    verts.fail("polygon area " + format_double(a, "%.3g") + " m² is below " + format_double(limits::kMinAreaSize, "%g") +
               " m² (nearly collinear vertices?)");
  return pts;
}

std::vector<Vec2> read_rectangle(const JsonNode& area) {
  area.allow_only({"type", "x", "y"});
  const Eigen::Vector2d x = read_limits(area, "x", {0, 0}, limits::kMaxLength);
  const Eigen::Vector2d y = read_limits(area, "y", {0, 0}, limits::kMaxLength);
  if (!area.has("x")) area.at("x");
  if (!area.has("y")) area.at("y");
  return {Vec2(x[0], y[0]), Vec2(x[1], y[0]), Vec2(x[1], y[1]), Vec2(x[0], y[1])};
}

std::vector<Vec2> read_three_dof(const JsonNode& area, const Vec2& pivot_B, std::optional<ThreeDofLegParams>& kept) {
  area.allow_only({"type", "coxa", "femur", "tibia", "height", "mount_yaw", "hip_yaw_limits", "hip_pitch_limits",
                   "knee_limits", "arc_segments"});
  ThreeDofLegParams p;
  p.coxa = length_or(area, "coxa", p.coxa, NumberRule::NonNegative);
  p.femur = length_or(area, "femur", std::nullopt, NumberRule::Positive);
  p.tibia = length_or(area, "tibia", std::nullopt, NumberRule::Positive);
  p.height = length_or(area, "height", std::nullopt, NumberRule::Positive);
  p.mount_yaw = canonical_angle(area.angle_in_or("mount_yaw", 0.0, limits::kMaxAngle));
  p.hip_yaw_limits = read_limits(area, "hip_yaw_limits", p.hip_yaw_limits, limits::kMaxAngle);
  p.hip_pitch_limits = read_limits(area, "hip_pitch_limits", p.hip_pitch_limits, limits::kMaxAngle);
  p.knee_limits = read_limits(area, "knee_limits", p.knee_limits, limits::kMaxAngle);
  p.arc_segments = area.integer_in_or("arc_segments", p.arc_segments, 1, limits::kMaxArcSegments);
  std::vector<Vec2> rel = ThreeDofLeg(p).inner_polygon_relative_B();
  if (rel.empty()) area.fail("the leg cannot reach the ground at this height within its joint limits");
  for (Vec2& v : rel) v += pivot_B;
  kept = p;
  return rel;
}

void read_body(const JsonNode& root, RobotModel& r) {
  double height = 0.0;
  int n = 0;
  for (const LegModel& l : r.legs)
    if (l.three_dof || l.chain_base_height) {
      height += l.three_dof ? l.three_dof->height : *l.chain_base_height;
      ++n;
    }
  if (n > 0) r.body.com_height_m = height / n;
  if (!root.has("body")) return;
  const JsonNode body = root.at("body");
  body.allow_only({"com", "mass", "com_height"});
  if (body.has("com")) r.com_B = bounded_point(body.at("com"));
  if (body.has("mass")) r.body.mass_kg = body.number_in("mass", limits::kMinBodyMass, limits::kMaxBodyMass);
  if (body.has("com_height")) r.body.com_height_m = length_or(body, "com_height", std::nullopt, NumberRule::Positive);
  else if (r.body.mass_kg && n == 0)
    throw ConfigError(body.file(), body.pointer() + "/com_height",
                      "missing: with body.mass and no leg kinematics the CoM height above the ground must be given");
}

void read_kinematics(const JsonNode& leg, LegModel& m) {
  const JsonNode k = leg.at("kinematics");
  if (m.three_dof) k.fail("a leg of reachable_area type \"three-dof\" has its kinematics already");
  const ChainConfig c = read_chain_config(k);
  const auto chain = std::make_shared<const JointChainLeg>(c.chain);
  if ((chain->pivot_B() - m.pivot_B).norm() > kPivotMatchTolerance)
    leg.at("pivot").fail("must be the chain's joint-1 origin (x, y) = (" + format_double(chain->pivot_B().x(), "%.9g") + ", " +
                         format_double(chain->pivot_B().y(), "%.9g") + ")");
  const std::vector<Vec2>& v = m.area.vertices_B();
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!reaches(*chain, chain->ground_foot_L(v[i], c.chain.base_height)))
      leg.at("reachable_area").fail("vertex (" + format_double(v[i].x(), "%.6g") + ", " + format_double(v[i].y(), "%.6g") +
                                    ") is out of the leg's reach within its joint limits at base_height " +
                                    format_double(c.chain.base_height, "%.6g") + " m");
  m.kinematics = chain;
  m.chain_base_height = c.chain.base_height;
}

LegModel read_leg(const JsonNode& leg) {
  leg.allow_only({"name", "pivot", "reachable_area", "kinematics"});
  LegModel m;
  const JsonNode name = leg.at("name");
  const auto id = parse_leg(name.as_string());
  if (!id) name.fail("unknown leg name \"" + name.as_string() + "\" (expected LF, RF, RR or LR)");
  m.id = *id;
  m.pivot_B = bounded_point(leg.at("pivot"));
  const JsonNode area = leg.at("reachable_area");
  const std::string type = area.one_of("type", {"polygon", "rectangle", "three-dof"});
  std::vector<Vec2> pts;
  if (type == "polygon") {
    area.allow_only({"type", "vertices"});
    pts = read_polygon(area);
  } else if (type == "rectangle") {
    pts = read_rectangle(area);
  } else {
    pts = read_three_dof(area, m.pivot_B, m.three_dof);
  }
  m.area = ReachableArea(pts);
  if (leg.has("kinematics")) read_kinematics(leg, m);
  return m;
}


/// Initial stance (Fig. 14): feet at the area centres, optionally all shifted by one vector so
/// that the CoM starts at `com_offset` from the centroid of the feet; or explicit feet.
void read_initial_stance(const JsonNode& root, RobotModel& r) {
  std::optional<JsonNode> feet_node;
  std::optional<Vec2> com_offset;
  bool motion_frame = false;
  if (root.has("initial_stance")) {
    const JsonNode s = root.at("initial_stance");
    s.allow_only({"feet", "com_offset", "frame"});
    if (s.has("com_offset")) com_offset = bounded_point(s.at("com_offset"));
    motion_frame = s.one_of("frame", {"body", "motion"}, std::string("body")) == "motion";
    if (motion_frame && !com_offset && s.has("feet") && !s.at("feet").raw().is_string())
      s.at("frame").fail("\"motion\" turns com_offset with the direction of motion; it cannot be combined with explicit feet");
    if (motion_frame && !com_offset) s.at("frame").fail("\"motion\" turns com_offset with the direction of motion; give com_offset");
    if (s.has("feet")) {
      feet_node = s.at("feet");
      if (feet_node->raw().is_string()) {
        if (feet_node->as_string() != "centre") feet_node->fail("expected \"centre\" or an object {\"LF\": [x, y], ...}");
        feet_node.reset();
      } else {
        feet_node->allow_only({"LF", "RF", "RR", "LR"});
        if (com_offset) s.at("com_offset").fail("com_offset shifts the area centres; it cannot be combined with explicit feet");
      }
    }
  }
  Vec2 centres(0.0, 0.0);
  for (const LegModel& m : r.legs) centres += m.area.centroid_B() / 4.0;
  const Vec2 shift = com_offset ? Vec2(r.com_B - *com_offset - centres) : Vec2(0.0, 0.0);
  if (motion_frame) r.start_com_offset_motion = com_offset;
  for (LegModel& m : r.legs) {
    if (feet_node) {
      const JsonNode f = feet_node->at(std::string(leg_name(m.id)));
      m.initial_foot_B = bounded_point(f);
      if (!m.area.contains_B(m.initial_foot_B)) f.fail("initial foot is outside the leg's reachable area");
    } else {
      m.initial_foot_B = m.area.centroid_B() + shift;
      if (motion_frame) {
        m.start_pivot_B = m.area.centroid_B() + Vec2(r.com_B - centres);
        m.initial_foot_B = m.start_pivot_B - *com_offset;
      }
      if (!m.area.contains_B(m.initial_foot_B))
        root.at("initial_stance").at("com_offset").fail("shifting the feet by this offset puts " + std::string(leg_name(m.id)) +
                                                        "'s initial foot outside its reachable area");
      if (const double slack = r.turned_reach_slack(m.id, m.initial_foot_B); motion_frame && !(slack >= 0.0))
        root.at("initial_stance").at("com_offset").fail(
            "turned with the direction of motion, this offset puts " + std::string(leg_name(m.id)) +
            "'s initial foot outside its reachable area for some direction (at most " +
            format_double(std::max(0.0, slack + com_offset->norm()), "%.6g") + " m long)");
    }
  }
}

std::size_t leg_index_in(const JsonNode& root, LegId id) {
  const JsonNode legs = root.at("legs");
  for (std::size_t i = 0; i < legs.array_size(); ++i)
    if (legs.at(i).at("name").as_string() == leg_name(id)) return i;
  return 0;
}

/// Legs with a `kinematics` chain: the initial foot in reach, the k-th joints named alike.
void check_chain_legs(const JsonNode& root, const RobotModel& r) {
  const LegModel* named = nullptr;
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const LegModel& m = r.legs[i];
    const auto* chain = dynamic_cast<const JointChainLeg*>(m.kinematics.get());
    if (!chain) continue;
    const JsonNode leg = root.at("legs").at(leg_index_in(root, m.id));
    if (!reaches(*chain, chain->ground_foot_L(m.initial_foot_B, chain->params().base_height)))
      leg.at("kinematics").fail("the initial foot (" + format_double(m.initial_foot_B.x(), "%.6g") + ", " +
                                format_double(m.initial_foot_B.y(), "%.6g") + ") is out of the leg's reach within its joint limits");
    if (!named) {
      named = &m;
      continue;
    }
    const auto& a = named->kinematics->joint_names();
    const auto& b = chain->joint_names();
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
      if (a[k] != b[k])
        leg.at("kinematics").at("joints").at(k).at("name").fail("\"" + b[k] + "\": the legs' joint " + std::to_string(k + 1) +
                                                                 " must share one name (" + std::string(leg_name(named->id)) + " calls it \"" + a[k] + "\")");
  }
}

}  // namespace

RobotConfig parse_robot(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.require_object();
  root.allow_only({"$schema", "name", "description", "legs", "body", "transfer", "safety_margin", "initial_stance",
                   "moving_mass", "controller", "imported_from"});
  if (root.has("$schema")) root.string("$schema");
  if (root.has("imported_from")) root.at("imported_from").require_object();
  if (root.has("description")) root.string("description");
  RobotConfig cfg;
  cfg.source = doc;
  cfg.file = file;
  RobotModel& r = cfg.model;
  r.name = root.string_or("name", "robot");
  const JsonNode legs = root.at("legs");
  if (legs.array_size() != 4) legs.fail("expected exactly 4 legs (LF, RF, RR, LR), found " + std::to_string(legs.array_size()));
  PerLeg<bool> seen;
  PerLeg<LegModel> by_id;
  for (std::size_t i = 0; i < 4; ++i) {
    LegModel m = read_leg(legs.at(i));
    if (seen[m.id]) legs.at(i).at("name").fail("leg listed twice");
    seen[m.id] = true;
    by_id[m.id] = m;
  }
  r.legs = by_id.array();
  if (root.has("transfer")) {
    const JsonNode t = root.at("transfer");
    t.allow_only({"foot_speed", "clearance", "theory_t_step"});
    r.transfer.foot_speed = t.number_in_or("foot_speed", r.transfer.foot_speed, limits::kMinFootSpeed, limits::kMaxFootSpeed);
    r.transfer.clearance = length_or(t, "clearance", r.transfer.clearance, NumberRule::NonNegative);
    if (t.has("theory_t_step")) r.transfer.theory_t_step = t.number_in("theory_t_step", limits::kMinTStep, limits::kMaxTStep);
  }
  r.safety_margin = length_or(root, "safety_margin", 0.0, NumberRule::NonNegative);
  read_body(root, r);
  read_moving_mass(root, r);
  read_initial_stance(root, r);
  std::vector<Vec2> feet;
  for (const LegModel& m : r.legs) feet.push_back(m.initial_foot_B);
  if (!supports(feet, r.com_B, r.safety_margin)) {
    const std::string where = root.has("initial_stance") ? "/initial_stance"
                              : root.has("body")         ? "/body/com"
                                                         : "/safety_margin";
    throw ConfigError(file, where,
                      "initial CoM is outside the support pattern of the initial feet (eroded by the safety margin)");
  }
  check_chain_legs(root, r);
  if (r.start_com_offset_motion && !(r.turned_support_slack(feet) >= 0.0))
    throw ConfigError(file, "/initial_stance/com_offset",
                      "turned with the direction of motion, this offset puts the initial CoM outside the support pattern of the "
                      "initial feet (eroded by the safety margin) for some direction");
  return cfg;
}

RobotConfig load_robot_file(const std::string& path) {
  const std::string text = read_input_file(path, kMaxConfigBytes);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<')
    throw ConfigError(path, "", "is XML, not a robot config (a URDF? import it with crawlsim robot --from-urdf " + path + " --height H --out robot.json)");
  return parse_robot(parse_json_text(text, path), path);
}

RobotConfig default_robot() {
  return parse_robot(parse_json_text(embedded_default_robot_json(), "<embedded dresscher2014>"),
                     "<embedded dresscher2014>");
}

}  // namespace crawlsim
