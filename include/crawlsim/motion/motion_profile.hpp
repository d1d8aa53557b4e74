// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "crawlsim/core/direction.hpp"
#include "crawlsim/core/paper_reference.hpp"
#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// @brief A planar rigid-body pose: the body frame B's origin in W [m] and its yaw [rad].
struct Pose2 {
  Vec2 origin_W{0.0, 0.0};
  double yaw = 0.0;
  Vec2 to_world(const Vec2& p_B) const;
  Vec2 to_body(const Vec2& p_W) const;
};

/// Motion types of the paper's Fig. 12.
enum class MotionType { Crab, Turn, CrabTurn };
std::string motion_type_name(MotionType t);
/// Parses "crab", "turn" or "crab-turn".
std::optional<MotionType> parse_motion_type(const std::string& name);

/// @brief Parameters of a motion (docs/configs.md, motion file), defaults in one place.
struct MotionSpec {
  MotionType type = MotionType::Crab;
  double speed = 0.3;       ///< CoM speed along its path [m/s]
  double crab_angle = 0.0;  ///< crab: direction of motion in B [rad]; turns: initial direction
  double radius = 2.0;      ///< turns: radius of the CoM circle [m]
  int direction = 1;        ///< turns: +1 left (counter-clockwise), −1 right
  double duration = paper::kRunDuration;  ///< run length [s] (paper Sec. 5)
};

/// @brief The body's prescribed motion (paper Sec. 5, Fig. 12), in closed form as a function
/// of the CoM path length s [m] from the start. The body starts at B = W (yaw 0).
/// Subclasses: straight crab motion, normal turn (x axis tangent), crab turn (fixed heading).
class MotionProfile {
 public:
  MotionProfile(const MotionSpec& spec, const Vec2& com_B)
      : spec_(spec), com_B_(com_B), crab_u_(unit_direction(spec.crab_angle)) {}
  virtual ~MotionProfile() = default;

  const MotionSpec& spec() const { return spec_; }
  double speed() const { return spec_.speed; }

  virtual Vec2 com_W(double s) const = 0;
  virtual Vec2 tangent_W(double s) const = 0;  ///< unit direction of the CoM velocity
  virtual double yaw(double s) const = 0;
  /// dyaw/ds [rad/m]; 0 for translations.
  virtual double yaw_rate_per_length() const = 0;
  /// True when the CoM path is a straight line (exact translates in the foothold search).
  virtual bool straight() const = 0;
  /// Direction of motion relative to the body x axis [rad] — the crab angle at s.
  virtual double crab_angle_B(double s) const = 0;

  Pose2 body_pose(double s) const;
  /// CoM path length at time t [s]: speed·t (constant speed from the start).
  virtual double path_length(double t) const { return spec_.speed * t; }

 protected:
  MotionSpec spec_;
  Vec2 com_B_;
  Vec2 crab_u_;  ///< unit_direction(spec_.crab_angle), computed once
};

/// Straight motion at a fixed crab angle (Fig. 12a).
class CrabMotion final : public MotionProfile {
 public:
  using MotionProfile::MotionProfile;
  Vec2 com_W(double s) const override;
  Vec2 tangent_W(double s) const override;
  double yaw(double) const override { return 0.0; }
  double yaw_rate_per_length() const override { return 0.0; }
  bool straight() const override { return true; }
  double crab_angle_B(double) const override { return spec_.crab_angle; }
};

/// Circular CoM path; `heading_follows` true is the normal turn (Fig. 12b, twist (v, 0, v/r)),
/// false the crab turn (Fig. 12c, fixed heading, so the crab angle sweeps).
class CircularMotion final : public MotionProfile {
 public:
  CircularMotion(const MotionSpec& spec, const Vec2& com_B, bool heading_follows)
      : MotionProfile(spec, com_B), heading_follows_(heading_follows) {}
  Vec2 com_W(double s) const override;
  Vec2 tangent_W(double s) const override;
  double yaw(double s) const override;
  double yaw_rate_per_length() const override;
  bool straight() const override { return false; }
  double crab_angle_B(double s) const override;

 private:
  bool heading_follows_;
};

std::unique_ptr<MotionProfile> make_motion(const MotionSpec& spec, const Vec2& com_B);

}  // namespace crawlsim
