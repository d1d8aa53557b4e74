// SPDX-License-Identifier: MIT
#include "crawlsim/io/urdf_import.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/core/version.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_structure.hpp"
#include "crawlsim/robot/reachable_area.hpp"

namespace crawlsim {

namespace {

bool separator(char c) { return c == '_' || c == '-' || c == '.' || c == '/'; }

PerLeg<std::size_t> leg_ids(const UrdfStructure& s, const std::string& file) {
  Vec2 mean(0.0, 0.0);
  for (const UrdfLeg& l : s.legs) mean += l.chain.chain.joints[0].origin_xyz.head<2>() / 4.0;
  double spread = 0.0;
  for (const UrdfLeg& l : s.legs) spread = std::max(spread, (l.chain.chain.joints[0].origin_xyz.head<2>() - mean).cwiseAbs().maxCoeff());
  const double tie = kHipSideTolerance * spread;
  PerLeg<std::size_t> index;
  PerLeg<bool> seen;
  for (std::size_t i = 0; i < s.legs.size(); ++i) {
    const Vec2 hip = s.legs[i].chain.chain.joints[0].origin_xyz.head<2>();
    if (!(std::abs(hip.x() - mean.x()) > tie) || !(std::abs(hip.y() - mean.y()) > tie))
      throw ConfigError(file, "joint " + s.legs[i].chain.chain.joints[0].name,
                        "its hip lies on a centre line of the four hips: cannot tell front from rear or left from right");
    const LegId id = hip.x() > mean.x() ? (hip.y() > mean.y() ? LegId::LF : LegId::RF) : (hip.y() > mean.y() ? LegId::LR : LegId::RR);
    if (seen[id])
      throw ConfigError(file, "joint " + s.legs[i].chain.chain.joints[0].name,
                        "a second hip in the " + std::string(leg_name(id)) + " quadrant: the legs must be one per corner (LF, RF, RR, LR)");
    seen[id] = true;
    index[id] = i;
  }
  return index;
}

Vec2 stance_com(const std::string& file, const UrdfStructure& s, const PerLeg<std::size_t>& index, const PerLeg<ChainArea>& areas, double height,
                double& mass, double& com_z) {
  mass = s.body.mass_kg;
  Eigen::Vector3d moment = s.body.mass_kg * s.body.com;
  for (LegId id : kAllLegs) {
    const JointChainLeg leg(s.legs[index[id]].chain.chain);
    const auto q = leg.inverse(leg.ground_foot_L(ReachableArea(areas[id].vertices_B).centroid_B(), height));
    if (!q)
      throw ConfigError(file, "link " + s.legs[index[id]].foot_link,
                        "leg " + std::string(leg_name(id)) + "'s area centre is out of reach: its masses cannot be placed");
    const auto frames = leg.joint_frames_B(*q);
    for (std::size_t k = 0; k < 3; ++k)
      if (const auto& link = leg.params().joints[k].link) {
        mass += link->mass_kg;
        moment += link->mass_kg * (frames[k] * link->com);
      }
  }
  const Eigen::Vector3d com = mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
  com_z = com.z();
  return com.head<2>();
}

nlohmann::json vec2_json(const Vec2& v) { return nlohmann::json::array({v.x() + 0.0, v.y() + 0.0}); }

/// The URDF joint or link behind a JSON pointer of the imported document: a chain joint's
/// source, a leg's foot link, else the base link.
std::string urdf_element(const nlohmann::json& doc, const std::string& pointer, const std::string& base_link) {
  unsigned leg = 0, joint = 0;
  const bool in_leg = std::sscanf(pointer.c_str(), "/legs/%u", &leg) == 1 && leg < doc["legs"].size();
  if (in_leg && std::sscanf(pointer.c_str(), "/legs/%*u/kinematics/joints/%u", &joint) == 1 && joint < 3)
    return "joint " + doc["legs"][leg]["kinematics"]["joints"][joint].value("source", std::string());
  if (in_leg) return "link " + doc["imported_from"]["feet"].value(doc["legs"][leg]["name"].get<std::string>(), std::string());
  return "link " + base_link;
}

}  // namespace

std::array<std::string, 3> role_names(const std::vector<std::array<std::string, 3>>& names) {
  std::array<std::string, 3> roles;
  for (std::size_t k = 0; k < 3; ++k) {
    std::string suffix = names.front()[k];
    for (const auto& n : names) {
      std::size_t m = 0;
      while (m < suffix.size() && m < n[k].size() && suffix[suffix.size() - 1 - m] == n[k][n[k].size() - 1 - m]) ++m;
      suffix = suffix.substr(suffix.size() - m);
    }
    const bool whole = std::all_of(names.begin(), names.end(), [&](const auto& n) { return n[k] == suffix; });
    if (!whole) {
      const bool boundary = std::all_of(names.begin(), names.end(), [&](const auto& n) {
        return n[k].size() > suffix.size() && separator(n[k][n[k].size() - suffix.size() - 1]);
      });
      if (!boundary) {
        const auto cut = std::find_if(suffix.begin(), suffix.end(), separator);
        suffix = cut == suffix.end() ? std::string() : std::string(cut, suffix.end());
      }
    }
    while (!suffix.empty() && separator(suffix.front())) suffix.erase(suffix.begin());
    roles[k] = suffix;
  }
  const bool usable = std::all_of(roles.begin(), roles.end(), [](const std::string& r) { return !r.empty(); }) &&
                      roles[0] != roles[1] && roles[1] != roles[2] && roles[0] != roles[2];
  if (!usable) roles = {"joint1", "joint2", "joint3"};
  return roles;
}

UrdfImport import_urdf_text(const std::string& xml, const std::string& file, const UrdfImportOptions& opt) {
  UrdfStructure s = read_urdf_structure(xml, file, opt.feet);
  const PerLeg<std::size_t> index = leg_ids(s, file);
  std::vector<std::array<std::string, 3>> names;
  for (const UrdfLeg& l : s.legs) names.push_back({l.chain.sources[0], l.chain.sources[1], l.chain.sources[2]});
  const std::array<std::string, 3> roles = role_names(names);
  UrdfImport out;
  out.ignored_links = s.ignored_links;
  ChainAreaParams area = opt.area;
  area.height_range = opt.height_range_m;
  nlohmann::json legs = nlohmann::json::array();
  nlohmann::json feet = nlohmann::json::object();
  for (LegId id : kAllLegs) {
    UrdfLeg& leg = s.legs[index[id]];
    leg.chain.chain.base_height = opt.height_m;
    for (std::size_t k = 0; k < 3; ++k) leg.chain.chain.joints[k].name = roles[k];
    out.areas[id] = derive_chain_area(leg.chain.chain, area);
    out.foot_links[id] = leg.foot_link;
    if (out.areas[id].vertices_B.size() < 3)
      throw ConfigError(file, "link " + leg.foot_link,
                        "leg " + std::string(leg_name(id)) + " has no reachable area at base height " + format_double(opt.height_m, "%g") +
                            " m" + (opt.height_range_m ? " over the whole --height-range" : "") + ": " + out.areas[id].failure);
    nlohmann::json vertices = nlohmann::json::array();
    for (const Vec2& v : out.areas[id].vertices_B) vertices.push_back(vec2_json(v));
    legs.push_back({{"name", std::string(leg_name(id))},
                    {"pivot", vec2_json(leg.chain.chain.joints[0].origin_xyz.head<2>())},
                    {"reachable_area", {{"type", "polygon"}, {"vertices", vertices}}},
                    {"kinematics", chain_config_json(leg.chain)}});
    feet[std::string(leg_name(id))] = leg.foot_link;
  }
  double mass = 0.0, com_z = 0.0;
  const Vec2 com = stance_com(file, s, index, out.areas, opt.height_m, mass, com_z);
  nlohmann::json source{{"urdf", std::filesystem::path(file).filename().string()}, {"robot", s.robot_name},
                        {"base_link", s.base_link}, {"height", opt.height_m}, {"feet", feet}, {"crawlsim", version()}};
  if (opt.height_range_m) source["height_range"] = {opt.height_range_m->x(), opt.height_range_m->y()};
  nlohmann::json doc{{"name", s.robot_name.empty() ? std::string("imported") : s.robot_name},
                     {"description", "Imported from the URDF " + source["urdf"].get<std::string>() + " (robot '" + s.robot_name +
                                         "') with the base link " + format_double(opt.height_m, "%g") +
                                         " m above the ground; areas derived from the legs' kinematics."},
                     {"imported_from", source},
                     {"legs", legs},
                     {"transfer", {{"foot_speed", opt.foot_speed}, {"clearance", opt.clearance}}}};
  nlohmann::json body{{"com", vec2_json(com)}, {"com_height", opt.height_m + com_z}};
  if (mass > 0.0) body["mass"] = mass;
  doc["body"] = body;
  doc["initial_stance"] = {{"feet", "centre"}};
  if (opt.com_offset_m) doc["initial_stance"]["com_offset"] = vec2_json(*opt.com_offset_m);
  try {
    parse_robot(doc, file);
  } catch (const ConfigError& e) {
    const bool stance = e.pointer().rfind("/initial_stance", 0) == 0;
    throw ConfigError(file, stance ? std::string("--com-offset") : urdf_element(doc, e.pointer(), s.base_link),
                      std::string("the imported robot is not usable: ") + (stance ? "its initial stance: " : e.pointer() + ": ") + e.problem());
  }
  out.robot = doc;
  return out;
}

UrdfImport import_urdf_file(const std::string& path, const UrdfImportOptions& options) {
  return import_urdf_text(read_input_file(path, kMaxUrdfBytes), path, options);
}

}  // namespace crawlsim
