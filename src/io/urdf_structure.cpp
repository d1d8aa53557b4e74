// SPDX-License-Identifier: MIT
#include "crawlsim/io/urdf_structure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/limits.hpp"
#include "urdf_inertia.hpp"

namespace crawlsim {

namespace {

/// Collects urdfdom's messages instead of letting it print them.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || ++count > kKept) return;
    if (!errors.empty()) errors += "; ";
    errors += text.size() > 2 * limits::kMaxNameLength ? text.substr(0, 2 * limits::kMaxNameLength) + "..." : text;
  }
  /// urdfdom's first errors, joined: the first says what is wrong, the next ones where
  /// ("Malformed parent origin element for joint [LF_hip]").
  std::string errors;

 private:
  static constexpr int kKept = 3;
  int count = 0;
};


const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

struct Walk {
  const urdf::ModelInterface& model;
  const std::string& file;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw ConfigError(file, where, what); }
};

bool bounded(const urdf::Vector3& v, double bound) {
  return std::abs(v.x) <= bound && std::abs(v.y) <= bound && std::abs(v.z) <= bound;
}

/// Every number of the model inside the bounds of docs/configs.md ("Bounds"), so that every
/// derived one stays finite: origins within ±kMaxLength, finite axes and limits, masses
/// 0 … kMaxBodyMass, inertia entries within ±kMaxInertia.
void check_numbers(const Walk& w) {
  const std::string length = " within ±" + format_double(limits::kMaxLength, "%g") + " m";
  for (const auto& [name, j] : w.model.joints_) {
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    if (!bounded(o.position, limits::kMaxLength)) w.fail("joint " + name, "its origin xyz must be finite," + length);
    if (!std::isfinite(o.rotation.x + o.rotation.y + o.rotation.z + o.rotation.w)) w.fail("joint " + name, "its origin rpy must be finite");
    if (!bounded(j->axis, 1e3)) w.fail("joint " + name, "its axis must be finite, within ±1000");
    if (j->limits && !(std::isfinite(j->limits->lower) && std::isfinite(j->limits->upper)))
      w.fail("joint " + name, "its limits must be finite");
  }
  for (const auto& [name, l] : w.model.links_) {
    if (!l->inertial) continue;
    const urdf::Inertial& in = *l->inertial;
    const std::string where = "link " + name;
    if (!(in.mass >= 0.0 && in.mass <= limits::kMaxBodyMass))
      w.fail(where, "its mass must be " + limits::range_text(0.0, limits::kMaxBodyMass) + " kg");
    for (const double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
      if (!(std::abs(v) <= limits::kMaxInertia))
        w.fail(where, "its inertia entries must be " + limits::range_text(-limits::kMaxInertia, limits::kMaxInertia) + " kg m^2");
    if (!(in.ixx >= 0.0 && in.iyy >= 0.0 && in.izz >= 0.0)) w.fail(where, "its moments of inertia ixx, iyy, izz must not be negative");
    if (!bounded(in.origin.position, limits::kMaxLength)) w.fail(where, "its inertial origin must be finite," + length);
  }
}

/// More than `limit` occurrences of `tag` in `xml` (an upper bound of its elements, counted
/// before parsing: urdfdom's tree of a deeper chain is built and destroyed recursively).
void check_count(const std::string& xml, const std::string& file, const std::string& tag, const char* what) {
  std::size_t n = 0;
  for (std::size_t at = xml.find(tag); at != std::string::npos; at = xml.find(tag, at + tag.size())) ++n;
  if (n > limits::kMaxUrdfElements)
    throw ConfigError(file, "", "holds " + std::to_string(n) + " " + what + ", more than " + std::to_string(limits::kMaxUrdfElements));
}

/// The links fixed to the root, with their poses in B.
/// The base link: the root, or its only child when the root is a massless `world` placeholder
/// joined to it by a fixed or floating joint.
urdf::LinkConstSharedPtr base_link(const urdf::ModelInterface& model) {
  const auto root = model.getRoot();
  if (root->inertial || root->child_joints.size() != 1) return root;
  const auto& j = root->child_joints.front();
  if (j->type != urdf::Joint::FIXED && j->type != urdf::Joint::FLOATING) return root;
  const auto child = model.getLink(j->child_link_name);
  return child ? child : root;
}

std::map<std::string, Eigen::Isometry3d> base_group(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& base) {
  std::map<std::string, Eigen::Isometry3d> group{{base->name, Eigen::Isometry3d::Identity()}};
  std::vector<urdf::LinkConstSharedPtr> todo{base};
  while (!todo.empty()) {
    const auto link = todo.back();
    todo.pop_back();
    for (const auto& j : link->child_joints)
      if (j->type == urdf::Joint::FIXED)
        if (const auto child = model.getLink(j->child_link_name)) {
          group[child->name] = group[link->name] * origin_of(j->parent_to_joint_origin_transform);
          todo.push_back(child);
        }
  }
  return group;
}

/// Depth (joints from the base group) of every link below `joint`, and the deepest ones.
std::vector<std::string> deepest_below(const urdf::ModelInterface& model, const urdf::JointConstSharedPtr& joint) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> todo{{model.getLink(joint->child_link_name), 1}};
  std::vector<std::string> deepest;
  int best = 0;
  while (!todo.empty()) {
    const auto [link, depth] = todo.back();
    todo.pop_back();
    if (!link) continue;
    if (depth > best) best = depth, deepest.clear();
    if (depth == best) deepest.push_back(link->name);
    for (const auto& j : link->child_joints) todo.emplace_back(model.getLink(j->child_link_name), depth + 1);
  }
  std::sort(deepest.begin(), deepest.end());
  return deepest;
}

/// The joints from the base group down to `foot`, outermost last.
std::vector<urdf::JointConstSharedPtr> path_to(const Walk& w, const std::map<std::string, Eigen::Isometry3d>& group,
                                               const std::string& foot) {
  std::vector<urdf::JointConstSharedPtr> path;
  auto link = w.model.getLink(foot);
  while (link && !group.count(link->name)) {
    if (!link->parent_joint) w.fail("link " + foot, "is not below the base link");
    path.push_back(link->parent_joint);
    link = w.model.getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

UrdfLeg read_leg(const Walk& w, const std::map<std::string, Eigen::Isometry3d>& group, const std::string& foot,
                 std::map<std::string, std::pair<int, Eigen::Isometry3d>>& segment_of, int leg_index) {
  UrdfLeg leg;
  leg.foot_link = foot;
  const auto path = path_to(w, group, foot);
  Eigen::Isometry3d acc = group.at(path.front()->parent_link_name);
  int k = 0;
  for (const auto& j : path) {
    const std::string where = "joint " + j->name;
    if (j->type == urdf::Joint::FIXED) {
      acc = acc * origin_of(j->parent_to_joint_origin_transform);
      segment_of[j->child_link_name] = {k == 0 ? -1 : 3 * leg_index + k - 1, acc};
      continue;
    }
    if (j->type != urdf::Joint::REVOLUTE)
      w.fail(where, std::string("is ") + type_name(j->type) + " on the way to foot " + foot +
                        ": a leg is a chain of three revolute joints with limits");
    if (k == 3) w.fail(where, "is a fourth revolute joint on the way to foot " + foot + ": a leg has exactly three");
    if (!j->limits) w.fail(where, "has no <limit>: a leg joint needs its lower and upper limits");
    const double lo = j->limits->lower, hi = j->limits->upper;
    if (!(std::abs(lo) <= limits::kMaxAngle && std::abs(hi) <= limits::kMaxAngle))
      w.fail(where, "limits must lie within ±2π rad");
    if (!(lo < hi)) w.fail(where, "lower limit must be smaller than the upper one");
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-9) || !axis.allFinite()) w.fail(where, "has a zero axis");
    acc = acc * origin_of(j->parent_to_joint_origin_transform);
    if (!(acc.translation().cwiseAbs().maxCoeff() <= limits::kMaxLength))
      w.fail(where, "lies more than " + format_double(limits::kMaxLength, "%g") + " m from its parent revolute joint or the base");
    ChainJoint& cj = leg.chain.chain.joints[static_cast<std::size_t>(k)];
    cj.name = j->name;
    leg.chain.sources[static_cast<std::size_t>(k)] = j->name;
    cj.origin_xyz = acc.translation();
    cj.origin_rpy = rpy_of(acc.linear());
    cj.axis = axis.normalized();
    cj.limits = Eigen::Vector2d(lo, hi);
    segment_of[j->child_link_name] = {3 * leg_index + k, Eigen::Isometry3d::Identity()};
    acc = Eigen::Isometry3d::Identity();
    ++k;
  }
  if (k != 3)
    w.fail("link " + foot, "is reached through " + std::to_string(k) + " revolute joint" + (k == 1 ? "" : "s") +
                               " from the base: a leg has exactly three");
  leg.chain.chain.foot = acc.translation();
  if (!(leg.chain.chain.foot.cwiseAbs().maxCoeff() <= limits::kMaxLength))
    w.fail("link " + foot, "lies more than " + format_double(limits::kMaxLength, "%g") + " m from the leg's last joint");
  return leg;
}

std::vector<std::string> find_feet(const Walk& w, const std::string& base_name, const std::map<std::string, Eigen::Isometry3d>& group,
                                   const std::optional<std::vector<std::string>>& named) {
  if (named) {
    for (const std::string& f : *named) {
      if (!w.model.getLink(f)) w.fail("--feet", "no link named '" + f + "' in the URDF");
      if (group.count(f)) w.fail("--feet", "link '" + f + "' is fixed to the base, not a foot");
    }
    return *named;
  }
  std::vector<std::string> feet, chains;
  for (const auto& [name, pose] : group)
    for (const auto& j : w.model.getLink(name)->child_joints) {
      if (j->type == urdf::Joint::FIXED) continue;
      chains.push_back(j->name);
      const auto deepest = deepest_below(w.model, j);
      if (deepest.size() != 1)
        w.fail("joint " + j->name, "the chain below it ends in " + std::to_string(deepest.size()) + " links equally deep (" +
                                       deepest.front() + ", " + deepest[1] + "): name the feet with --feet");
      feet.push_back(deepest.front());
    }
  if (feet.size() != 4) {
    std::string list;
    for (const std::string& c : chains) list += (list.empty() ? "" : ", ") + c;
    w.fail("link " + base_name, "found " + std::to_string(feet.size()) + " legs (chains from the base" +
                                                  (list.empty() ? std::string() : " through " + list) + "), expected 4" + (feet.size() > 4 ? std::string(": name the four feet with --feet") : std::string()));
  }
  return feet;
}

}  // namespace

UrdfStructure read_urdf_structure(const std::string& xml, const std::string& file,
                                  const std::optional<std::vector<std::string>>& feet_option) {
  check_count(xml, file, "<link", "links");
  check_count(xml, file, "<joint", "joints");
  urdf::ModelInterfaceSharedPtr model;
  std::string error;
  {
    CapturedLog log;
    model = urdf::parseURDF(xml);
    error = log.errors;
  }
  if (!model || !model->getRoot()) throw ConfigError(file, "", "not a valid URDF" + (error.empty() ? std::string() : ": " + error));
  const Walk w{*model, file};
  check_numbers(w);
  const auto base = base_link(*model);
  const auto group = base_group(*model, base);
  const std::vector<std::string> feet = find_feet(w, base->name, group, feet_option);
  UrdfStructure out;
  out.robot_name = model->getName();
  out.base_link = base->name;
  std::map<std::string, std::pair<int, Eigen::Isometry3d>> segment_of;
  for (const auto& [name, pose] : group) segment_of[name] = {-1, pose};
  std::set<std::string> on_chain;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    out.legs.push_back(read_leg(w, group, feet[i], segment_of, static_cast<int>(i)));
    for (const auto& j : path_to(w, group, feet[i]))
      if (!on_chain.insert(j->name).second) w.fail("joint " + j->name, "lies on the way to two feet");
  }
  fold_inertials(*model, segment_of, out);
  return out;
}

}  // namespace crawlsim
