#pragma once

// The TigerBug rigid-body model in ODE, built only from the robot description.
//
// Bodies. The body is a cylinder (body.radius, body.thickness, body.mass, body.inertia) whose
// origin is the centre frame C of robot_model/kinematics.h (+x at leg 1, +z up). Each leg has
// three links, each a capsule from one joint axis to the next, with its mass spread along it
// (ODE wants the centre of mass at a body's origin, so each link body sits at its capsule's
// midpoint, +x along the link):
//   coxa  hip axis -> knee axis    (L3, links.coxa)
//   femur knee axis -> ankle axis  (L4, links.femur)
//   tibia ankle axis -> foot bend  (L5, links.tibia), plus the rigid foot segment L6 back
//         towards the body and a sphere of geometry.foot_radius centred where
//         LegKinematics::FootPosition puts the foot.
//
// Joints (hinges), with psi = Theta_L + Theta1, r = [cos psi, sin psi, 0] (radial) and
// t = [-sin psi, cos psi, 0] (tangential):
//   hip   at RotZ(Theta_L)[L1, 0, -L2], axis +z: + turns the leg counter-clockwise;
//   knee  at hip + L3 r, axis -t: + raises the femur;
//   ankle at knee + L4 (r cos Theta2 + z sin Theta2), axis -t: + swings the foot outwards.
// The angle ODE reports for each hinge equals the Table I joint angle (zero where Table I
// has it): the model is assembled at all-zero angles, the hinges are created there, and then
// every link is moved to the start pose.
//
// Contacts: the ground is the plane z = 0 of the world, or the terrain given (boxes, a
// slope, rough ground: terrain/terrain.h). Every geom of the robot touches it
// (not each other), with Coulomb friction ground.friction (ODE's friction pyramid scaled by
// the normal force), restitution ground.restitution, and a spring-damper softness from the
// sim config. Contact forces on the feet are read back through dJointFeedback.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "robot_model/description.h"
#include "robot_model/joint_command.h"
#include "robot_model/kinematics.h"
#include "sim_ode/sim_config.h"
#include "terrain/terrain.h"

namespace hexapod::sim {

/// A rigid pose in the world: position (m) and orientation (unit quaternion, body to world).
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// Contact of one foot with the ground after the last physics step.
struct FootContact {
  bool in_contact = false;
  int points = 0;                                   // contact points this step
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world frame, ground on foot
  /// m/s, world: the foot's sliding velocity over the ground at its contact points (the
  /// velocity of the foot's material point there, less its part along the normal), mean
  /// over the points, after the step; 0 without contact. A rolling foot does not slide.
  Eigen::Vector3d slip_velocity = Eigen::Vector3d::Zero();
};

namespace internal {

/// Where the three link bodies of one leg and its joints are, in the centre frame C, for
/// joint angles q. Link frames: origin at the capsule midpoint, +x along the link, +y = t.
struct LegGeometry {
  std::array<Eigen::Isometry3d, 3> link;           // coxa, femur, tibia
  std::array<Eigen::Vector3d, 3> anchor;           // hip, knee, ankle joint points
  std::array<Eigen::Vector3d, 3> axis;             // unit axes (positive rotation = positive angle)
  Eigen::Vector3d bend = Eigen::Vector3d::Zero();  // end of the tibia, start of the foot segment
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();  // foot sphere centre
};
LegGeometry ComputeLegGeometry(const RobotDescription& robot, int leg, const JointVector& q);

}  // namespace internal

/// The ODE world of one robot. Owns every ODE object it creates. Not copyable. Calls
/// dInitODE2 / dCloseODE itself (ODE counts them), so several models may coexist in one
/// process; they must be used from one thread at a time.
class OdeModel {
 public:
  /// Builds the robot with its body at `body_pose` (world) and joints at `q`, on `terrain`
  /// (sim_ode/terrain_geoms.h; the default is the plane z = 0).
  OdeModel(const RobotDescription& robot, const SimConfig& config, const Pose& body_pose,
           const PerJoint& q, const Terrain& terrain = {});
  ~OdeModel();
  OdeModel(const OdeModel&) = delete;
  OdeModel& operator=(const OdeModel&) = delete;

  /// Moves every body to the pose given by `body_pose` and `q`, at rest (zero velocities).
  void Teleport(const Pose& body_pose, const PerJoint& q);
  /// Fixes the body in space (ODE kinematic body) or releases it. For tests.
  void SetBodyFixed(bool fixed);

  /// Sets joint j's velocity motor: target rate (rad/s), the largest torque (N m) it may
  /// use to reach it, and its softness (rad/s per N m: the rate it loses per unit of torque,
  /// a DC motor's torque-speed line, solved implicitly as the row's CFM; 0 = rigid). Takes
  /// effect from the next Step.
  void SetMotor(int joint, double velocity_rad_s, double max_torque_nm, double softness = 0);

  /// Advances the world by `dt` seconds: collision, one ODE step, contact feedback.
  void Step(double dt);
  /// Steps that were solved twice: first with the servo rows unbounded, which is exact as
  /// long as no servo needs more than its torque limit, then again with the limits because
  /// one did (sim_model.cpp, "servo rows").
  int64_t ResolvedSteps() const;

  double JointAngle(int joint) const;  // rad, Table I convention
  double JointRate(int joint) const;   // rad/s
  /// Torque the servo's motor applied about the joint axis during the last step, N m;
  /// positive drives the angle up. (A mechanical stop's reaction is not included.)
  double JointTorque(int joint) const;

  Pose BodyPose() const;
  Eigen::Vector3d BodyLinearVelocity() const;   // m/s, world
  Eigen::Vector3d BodyAngularVelocity() const;  // rad/s, world
  /// Foot sphere centre in the world, m.
  Eigen::Vector3d FootCentre(int leg) const;
  const FootContact& Foot(int leg) const { return feet_[leg]; }
  /// True when a geom other than a foot touched the ground in the last step.
  bool NonFootContact() const { return non_foot_contact_; }
  bool BodyContact() const { return body_contact_; }  // the body plate itself
  int ContactPoints() const { return contact_points_; }
  /// Pose of link `link` (0 coxa, 1 femur, 2 tibia) of `leg` in the world.
  Pose LinkPose(int leg, int link) const;

 private:
  void CollideAndStep(double dt);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::array<FootContact, kNumLegs> feet_{};
  bool non_foot_contact_ = false;
  bool body_contact_ = false;
  int contact_points_ = 0;
};

/// Body height (m, body centre above the ground) at which the robot with joints `q` and a
/// level body touches the ground: the lowest of its geoms (feet, link capsules, the body
/// plate) rests on the ground. Standing, that is the feet; resting, the plate or the coxa
/// brackets under it.
double StandingHeight(const RobotDescription& robot, const PerJoint& q);

}  // namespace hexapod::sim
