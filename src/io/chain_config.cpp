// SPDX-License-Identifier: MIT
#include "crawlsim/io/chain_config.hpp"

#include <cmath>

#include "crawlsim/io/limits.hpp"

namespace crawlsim {

namespace {

Eigen::Vector3d vec3(const JsonNode& n, double bound) {
  if (n.array_size() != 3) n.fail("expected [x, y, z]");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = n.at(i).as_number_in(-bound, bound);
  return v;
}

LinkInertial read_link(const JsonNode& n) {
  n.allow_only({"mass", "com", "inertia"});
  LinkInertial l;
  l.mass_kg = n.number_in("mass", 0.0, limits::kMaxBodyMass);
  if (n.has("com")) l.com = vec3(n.at("com"), limits::kMaxLength);
  if (n.has("inertia")) {
    const JsonNode in = n.at("inertia");
    if (in.array_size() != 6) in.fail("expected [ixx, ixy, ixz, iyy, iyz, izz]");
    double v[6];
    for (std::size_t i = 0; i < 6; ++i) v[i] = in.at(i).as_number_in(-limits::kMaxInertia, limits::kMaxInertia);
    l.inertia << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    if (!(v[0] >= 0.0 && v[3] >= 0.0 && v[5] >= 0.0)) in.fail("the moments of inertia ixx, iyy, izz must not be negative");
  }
  return l;
}

ChainJoint read_joint(const JsonNode& n, std::string& source) {
  n.allow_only({"name", "source", "origin", "rpy", "axis", "limits", "link"});
  ChainJoint j;
  j.name = n.string("name");
  if (j.name.empty() || j.name.size() > limits::kMaxNameLength) n.at("name").fail("a joint name of 1 to " + std::to_string(limits::kMaxNameLength) + " characters");
  if (n.has("source")) source = n.string("source");
  j.origin_xyz = vec3(n.at("origin"), limits::kMaxLength);
  if (n.has("rpy")) j.origin_rpy = vec3(n.at("rpy"), limits::kMaxAngle);
  j.axis = vec3(n.at("axis"), 1e3);
  if (!(j.axis.norm() > 1e-9)) n.at("axis").fail("the axis must not be zero");
  j.axis.normalize();
  const JsonNode lim = n.at("limits");
  if (lim.array_size() != 2) lim.fail("expected [lower, upper] in rad");
  j.limits = Eigen::Vector2d(lim.at(std::size_t{0}).as_number_in(-limits::kMaxAngle, limits::kMaxAngle),
                             lim.at(std::size_t{1}).as_number_in(-limits::kMaxAngle, limits::kMaxAngle));
  if (!(j.limits.x() < j.limits.y())) lim.fail("lower must be smaller than upper");
  if (n.has("link")) j.link = read_link(n.at("link"));
  return j;
}

/// Written without negative zeros (−0.0 + 0.0 is +0.0).
nlohmann::json vec_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

}  // namespace

ChainConfig read_chain_config(const JsonNode& node) {
  node.allow_only({"type", "joints", "foot", "base_height"});
  node.one_of("type", {"chain"});
  ChainConfig c;
  const JsonNode joints = node.at("joints");
  if (joints.array_size() != 3) joints.fail("a chain leg has exactly 3 revolute joints, found " + std::to_string(joints.array_size()));
  for (std::size_t k = 0; k < 3; ++k) {
    c.chain.joints[k] = read_joint(joints.at(k), c.sources[k]);
    for (std::size_t i = 0; i < k; ++i)
      if (c.chain.joints[i].name == c.chain.joints[k].name) joints.at(k).at("name").fail("joint name used twice in this leg");
  }
  c.chain.foot = vec3(node.at("foot"), limits::kMaxLength);
  c.chain.base_height = node.number_in("base_height", 1e-6, limits::kMaxLength);
  return c;
}

nlohmann::json chain_config_json(const ChainConfig& config) {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t k = 0; k < 3; ++k) {
    const ChainJoint& j = config.chain.joints[k];
    nlohmann::json o{{"name", j.name}};
    if (!config.sources[k].empty()) o["source"] = config.sources[k];
    o["origin"] = vec_json(j.origin_xyz);
    o["rpy"] = vec_json(j.origin_rpy);
    o["axis"] = vec_json(j.axis);
    o["limits"] = {j.limits.x(), j.limits.y()};
    if (j.link) {
      const Eigen::Matrix3d& I = j.link->inertia;
      o["link"] = {{"mass", j.link->mass_kg}, {"com", vec_json(j.link->com)},
                   {"inertia", {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)}}};
    }
    joints.push_back(o);
  }
  return {{"type", "chain"}, {"joints", joints}, {"foot", vec_json(config.chain.foot)}, {"base_height", config.chain.base_height}};
}

}  // namespace crawlsim
