// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/robot/leg_kinematics.hpp"
#include "crawlsim/robot/moving_mass_params.hpp"
#include "crawlsim/robot/reachable_area.hpp"
#include "crawlsim/robot/three_dof_leg.hpp"

namespace crawlsim {

/// @brief The leg transfer of paper Sec. 2 / Fig. 3: a rectangular profile (lift, move,
/// land) at one foot speed, so a transfer over a horizontal distance x [m] takes
/// (x + 2·clearance) / foot_speed [s].
struct TransferProfile {
  double foot_speed = 5.0;  ///< V1 = V2 = V3 [m/s]
  double clearance = 0.1;   ///< ground clearance [m]
  /// t_step [s] for the eq. (1)–(5) theory when given (the paper rounds (0.51 + 0.2)/5 to 0.14);
  /// otherwise vmax derives it from the profile and the stroke.
  std::optional<double> theory_t_step;

  double duration(double distance) const { return (distance + 2.0 * clearance) / foot_speed; }
};

/// @brief One leg: its pivot on the body and its reachable area, both in frame B [m].
struct LegModel {
  LegId id = LegId::LF;
  Vec2 pivot_B{0.0, 0.0};
  ReachableArea area;
  Vec2 initial_foot_B{0.0, 0.0};  ///< initial stance (Fig. 14)
  /// With a motion-frame start: the point the start foot circles, initial_foot_B + o; the foot
  /// for direction α is start_pivot_B − R(α)·o, so directions 180° apart give feet mirrored
  /// through the pivots exactly (robot_config sets it, with_stance moves it with a perturbation).
  Vec2 start_pivot_B{0.0, 0.0};
  /// The 3-DOF leg of Fig. 2b when the area was derived from one (kept for the joint
  /// kinematics along a run, docs/model.md "Actuator requirements").
  std::optional<ThreeDofLegParams> three_dof;
  /// A joint model given as such (any LegKinematics); when empty, `joint_model` is the
  /// ThreeDofLeg of `three_dof`.
  std::shared_ptr<const LegKinematics> kinematics;
  /// The base's height above the ground [m] a `kinematics` chain was given for.
  std::optional<double> chain_base_height;

  /// The leg's joint model, if it has one: `kinematics`, else the 3-DOF leg of `three_dof`.
  std::shared_ptr<const LegKinematics> joint_model() const;
};

/// @brief The body's mass properties for the statics of Fig. 4 (`body` in the robot config).
/// The paper gives none; without a mass no forces or torques are computed.
struct BodyMass {
  std::optional<double> mass_kg;  ///< [kg]
  double com_height_m = 0.0;      ///< height of the CoM above the ground [m]
};

/// @brief The robot of paper Sec. 2: a rigid body plate with four massless legs.
/// The body frame B has x forward, y left; com_B is the CoM in B, which the motions move.
struct RobotModel {
  std::string name;
  std::array<LegModel, kLegCount> legs;
  Vec2 com_B{0.0, 0.0};
  TransferProfile transfer;
  double safety_margin = 0.0;  ///< erodes every support polygon [m]
  BodyMass body;
  MovingMassParams moving_mass;  ///< commanded motions: the body as a planar rigid body
  ImpedanceParams controller;    ///< commanded motions: the controller that drives it

  /// Fig. 14's initial condition read in the motion frame (`initial_stance.frame: "motion"`,
  /// docs/model.md "Initial stance"): when set, a run starts from the area centres shifted so
  /// that the CoM starts at this offset [m] from the feet's centroid, x along the direction of
  /// motion at the start and y to its left; the legs' initial_foot_B are that stance for
  /// forward motion (plus any perturbation of a start, kept as it is).
  std::optional<Vec2> start_com_offset_motion;

  /// True when some leg has a joint model (LegModel::joint_model): joint angles, speeds and
  /// torques can be computed. has_three_dof_legs is the former name, kept for its callers.
  bool has_leg_kinematics() const;
  bool has_three_dof_legs() const { return has_leg_kinematics(); }
  /// The joint names of the legs' models, each once, in the order of the first leg naming them.
  std::vector<std::string> joint_names() const;
  /// The feet a run moving along `direction_B` [rad] at the start begins with, in B [m]:
  /// initial_foot_B, turned to that direction for a motion-frame initial condition.
  std::array<Vec2, kLegCount> initial_feet_B(double direction_B) const;
  /// How far [m] a forward-stance foot of `leg` at foot_B stays inside its reachable area when
  /// the stance turns to any direction of motion: the turned feet lie on the circle of radius |o|
  /// around foot_B + o (o = start_com_offset_motion), so this is that point's inner distance less
  /// |o|; ≥ 0 iff the foot is in reach for every direction. Without an offset: the inner distance.
  double turned_reach_slack(LegId leg, const Vec2& foot_B) const;
  /// The same for the CoM over forward-stance feet: the support margin around com_B − o less |o|
  /// and the safety margin; ≥ 0 iff the CoM is supported for every direction.
  double turned_support_slack(const std::vector<Vec2>& feet_B) const;

  /// The moving mass [kg]: moving_mass.mass_kg, else body.mass, else 1 kg (the commanded
  /// motion does not depend on it: the controller's gains and limits scale with it).
  double moving_mass_kg() const;
  /// Its yaw inertia [kg·m²]: as given, else m·ρ² with ρ² the mean squared distance of the leg
  /// pivots from the CoM over 3 (a uniform plate whose corners are the pivots).
  double moving_mass_yaw_inertia() const;

  const LegModel& leg(LegId id) const { return legs[static_cast<std::size_t>(index(id))]; }
  /// Stroke: the reachable area's extent along body x [m] (l_step of eq. 2–5; same for all legs
  /// of the default robot, the minimum over legs otherwise).
  double stroke_x() const;
  /// d of eq. (4): front legs' rearmost minus rear legs' foremost x [m] (the worse side).
  double gap_d() const;
};

}  // namespace crawlsim
