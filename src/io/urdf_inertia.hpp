// SPDX-License-Identifier: MIT
// The URDF importer's mass bookkeeping (urdfdom types: kept out of include/).
#pragma once

#include <map>
#include <string>
#include <utility>

#include <Eigen/Geometry>
#include <urdf_model/model.h>

#include "crawlsim/io/urdf_structure.hpp"

namespace crawlsim {

/// A URDF pose (position, quaternion) as a transform.
Eigen::Isometry3d origin_of(const urdf::Pose& p);

/// URDF roll–pitch–yaw (R = Rz(yaw)·Ry(pitch)·Rx(roll)) of a rotation [rad].
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r);

/// Every link's inertial, folded into the segment that carries it: the body (segment −1, frame B)
/// or joint k of leg i (segment 3i + k, that joint's frame). `segment_of` maps the links already
/// placed to their segment and pose in its frame; any other link is placed below its nearest
/// placed ancestor at zero joint angles and listed in `out.ignored_links`.
void fold_inertials(const urdf::ModelInterface& model, std::map<std::string, std::pair<int, Eigen::Isometry3d>>& segment_of,
                    UrdfStructure& out);

}  // namespace crawlsim
