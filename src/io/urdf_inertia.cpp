// SPDX-License-Identifier: MIT
#include "urdf_inertia.hpp"

#include <cmath>
#include <vector>

namespace crawlsim {

namespace {

struct Piece {
  double m;
  Eigen::Vector3d c;
  Eigen::Matrix3d I;
};

LinkInertial combined(const std::vector<Piece>& pieces) {
  LinkInertial out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Piece& p : pieces) out.mass_kg += p.m, moment += p.m * p.c;
  if (!(out.mass_kg > 0.0)) return LinkInertial{};
  out.com = moment / out.mass_kg;
  for (const Piece& p : pieces) {
    const Eigen::Vector3d d = p.c - out.com;
    out.inertia += p.I + p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}


std::pair<int, Eigen::Isometry3d> place(const urdf::ModelInterface& model, const urdf::Link& link,
                                        std::map<std::string, std::pair<int, Eigen::Isometry3d>>& segment_of) {
  if (const auto it = segment_of.find(link.name); it != segment_of.end()) return it->second;
  std::vector<const urdf::Joint*> up;
  const urdf::Link* l = &link;
  while (!segment_of.count(l->name) && l->parent_joint) {
    up.push_back(l->parent_joint.get());
    const auto parent = model.getLink(l->parent_joint->parent_link_name);
    if (!parent) break;
    l = parent.get();
  }
  std::pair<int, Eigen::Isometry3d> at = segment_of.count(l->name) ? segment_of.at(l->name) : std::make_pair(-1, Eigen::Isometry3d::Identity());
  for (auto j = up.rbegin(); j != up.rend(); ++j) at.second = at.second * origin_of((*j)->parent_to_joint_origin_transform);
  segment_of[link.name] = at;
  return at;
}

}  // namespace

Eigen::Isometry3d origin_of(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (r(2, 1) != 0.0 || r(2, 2) != 0.0) return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
  return Eigen::Vector3d(0.0, pitch, std::atan2(-r(0, 1), r(1, 1)));
}

void fold_inertials(const urdf::ModelInterface& model, std::map<std::string, std::pair<int, Eigen::Isometry3d>>& segment_of,
                    UrdfStructure& out) {
  const std::map<std::string, std::pair<int, Eigen::Isometry3d>> placed = segment_of;
  std::map<int, std::vector<Piece>> pieces;
  for (const auto& [name, link] : model.links_) {
    if (!placed.count(name)) out.ignored_links.push_back(name);
    const auto [segment, pose] = place(model, *link, segment_of);
    if (!link->inertial || !(link->inertial->mass > 0.0)) continue;
    const urdf::Inertial& in = *link->inertial;
    const Eigen::Isometry3d t = pose * origin_of(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    pieces[segment].push_back({in.mass, t.translation(), t.linear() * I * t.linear().transpose()});
  }
  out.body = combined(pieces[-1]);
  for (std::size_t i = 0; i < out.legs.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (const auto it = pieces.find(static_cast<int>(3 * i + k)); it != pieces.end())
        out.legs[i].chain.chain.joints[k].link = combined(it->second);
}

}  // namespace crawlsim
