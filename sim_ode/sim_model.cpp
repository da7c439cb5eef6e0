#include "sim_ode/sim_model.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim_ode/body_snapshot.h"
#include "sim_ode/terrain_geoms.h"

namespace hexapod::sim {
namespace {

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Quaterniond ToEigenQuat(const dReal* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

void ToOde(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
}

void SetBodyPose(dBodyID body, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  dBodySetPosition(body, p.x(), p.y(), p.z());
  // Via the quaternion: ODE renormalises it, so a teleported body starts exactly orthonormal.
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  dQuaternion oq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(body, oq);
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

// Capsule geoms run along their local z; our link frames run along x.
const Eigen::Matrix3d kZToX =
    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();

// The angular motor drives body1 relative to body2 about its axis; with the hinge's (negated)
// axis that is the opposite sense of the joint angle.
constexpr double kMotorSign = 1.0;

enum class GeomRole { kBody, kLink, kFoot };

}  // namespace

namespace internal {

LegGeometry ComputeLegGeometry(const RobotDescription& robot, int leg, const JointVector& q) {
  const LegKinematics kin(robot, leg);
  const double psi = kin.mount_angle() + q[0];
  const Eigen::Vector3d r(std::cos(psi), std::sin(psi), 0);
  const Eigen::Vector3d t(-std::sin(psi), std::cos(psi), 0);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);

  const Eigen::Vector3d u_femur = r * std::cos(q[1]) + z * std::sin(q[1]);
  const Eigen::Vector3d u_tibia = r * s23 - z * c23;
  const Eigen::Vector3d u_foot = -(r * c23 + z * s23);

  LegGeometry g;
  g.anchor[0] = kin.hip_position();
  g.anchor[1] = g.anchor[0] + robot.L(3) * r;
  g.anchor[2] = g.anchor[1] + robot.L(4) * u_femur;
  g.bend = g.anchor[2] + robot.L(5) * u_tibia;
  g.foot = g.bend + robot.L(6) * u_foot;
  g.axis = {z, -t, -t};

  const std::array<Eigen::Vector3d, 3> dir = {r, u_femur, u_tibia};
  const std::array<Eigen::Vector3d, 3> end = {g.anchor[1], g.anchor[2], g.bend};
  for (int i = 0; i < 3; ++i) {
    Eigen::Matrix3d rot;
    rot.col(0) = dir[i];
    rot.col(1) = t;
    rot.col(2) = dir[i].cross(t);
    g.link[i] = Eigen::Isometry3d::Identity();
    g.link[i].linear() = rot;
    g.link[i].translation() = (g.anchor[i] + end[i]) / 2;
  }
  return g;
}

}  // namespace internal

struct OdeModel::Impl {
  RobotDescription robot;
  SimConfig config;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  std::unique_ptr<TerrainGeoms> ground;  // the plane z = 0 unless a terrain is given
  dJointGroupID contact_group = nullptr;
  dBodyID body = nullptr;
  std::array<std::array<dBodyID, 3>, kNumLegs> links{};
  std::array<dJointID, kNumJoints> hinges{};
  // Each servo is an angular motor (1 bounded row) beside its hinge (5 unbounded rows). A
  // hinge with its own motor counts as a bounded joint in dWorldStep, which then pushes all
  // its rows through the slow pivoting LCP path; apart, the hinge rows are factorised at once.
  std::array<dJointID, kNumJoints> motors{};
  std::array<dJointFeedback, kNumJoints> motor_feedback{};
  std::array<double, kNumJoints> motor_limit_nm{};  // the servos' torque limits (SetMotor)
  // Servo rows: dWorldStep factorises the rows bounded by +-infinity at once, with the
  // hinges', and pays two triangular solves over the whole system per bounded row; the 18
  // servo rows cost a fifth of a step. A servo below its limit is the same constraint
  // without the bound, so each step is first solved with the servo rows unbounded; when a
  // servo then needs more than its limit, the bodies go back and the step is solved again
  // with the limits, and the following steps keep them until no servo is at its limit.
  bool servo_at_limit = false;  // in the last step
  int64_t resolved_steps = 0;   // steps solved again with the limits
  std::unique_ptr<BodySnapshot> before_step;
  std::array<dGeomID, kNumLegs> foot_geoms{};
  struct GeomInfo {
    dGeomID geom;
    GeomRole role;
    int leg;
  };
  std::vector<GeomInfo> geoms;
  std::vector<dContact> contact_buffer;
  std::vector<dJointFeedback> contact_feedback;  // capacity fixed: pointers handed to ODE
  std::vector<int> contact_leg;                  // leg of each feedback entry, -1 = not a foot
  std::vector<Eigen::Vector3d> contact_point, contact_normal;  // world, of each foot entry
  unsigned long rand_seed = 0;  // QuickStep's constraint shuffling, per model

  void AddGeom(dGeomID g, GeomRole role, int leg) { geoms.push_back({g, role, leg}); }

  void Place(const Pose& body_pose, const PerJoint& q) {
    Eigen::Isometry3d world_from_c = Eigen::Isometry3d::Identity();
    world_from_c.linear() = body_pose.orientation.normalized().toRotationMatrix();
    world_from_c.translation() = body_pose.position;
    SetBodyPose(body, world_from_c);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const JointVector ql(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
      const internal::LegGeometry g = internal::ComputeLegGeometry(robot, leg, ql);
      for (int i = 0; i < 3; ++i) SetBodyPose(links[leg][i], world_from_c * g.link[i]);
    }
  }
};

OdeModel::OdeModel(const RobotDescription& robot, const SimConfig& config, const Pose& body_pose,
                   const PerJoint& q, const Terrain& terrain)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.robot = robot;
  m.config = config;
  dInitODE2(0);
  m.world = dWorldCreate();
  dWorldSetGravity(m.world, 0, 0, -9.81);
  dWorldSetERP(m.world, config.erp);
  dWorldSetCFM(m.world, config.cfm);
  dWorldSetQuickStepNumIterations(m.world, config.quickstep_iterations);
  dWorldSetQuickStepW(m.world, config.quickstep_sor);
  dWorldSetAutoDisableFlag(m.world, config.auto_disable ? 1 : 0);
  m.space = dSimpleSpaceCreate(nullptr);
  m.ground = std::make_unique<TerrainGeoms>(terrain);  // not in the space: collided explicitly
  m.contact_group = dJointGroupCreate(0);

  // Body: cylinder about the centre frame, mass and principal inertia from the description.
  m.body = dBodyCreate(m.world);
  {
    dMass mass;
    const auto& in = robot.body_inertia_kg_m2;
    dMassSetParameters(&mass, robot.body_mass_kg, 0, 0, 0, in[0], in[1], in[2], 0, 0, 0);
    dBodySetMass(m.body, &mass);
    dGeomID g = dCreateCylinder(m.space, robot.body_radius_m, robot.body_thickness_m);
    dGeomSetBody(g, m.body);
    m.AddGeom(g, GeomRole::kBody, -1);
  }

  // Legs, assembled at all-zero joint angles with the body at the origin.
  const std::array<const LinkDescription*, 3> link_desc = {&robot.coxa, &robot.femur, &robot.tibia};
  const std::array<double, 3> link_len = {robot.L(3), robot.L(4), robot.L(5)};
  dMatrix3 z_to_x;
  ToOde(kZToX, z_to_x);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const internal::LegGeometry g = internal::ComputeLegGeometry(robot, leg, JointVector::Zero());
    for (int i = 0; i < 3; ++i) {
      dBodyID b = dBodyCreate(m.world);
      m.links[leg][i] = b;
      dMass mass;
      // The capsule's cylindrical part spans the link; its total mass is the link's.
      dMassSetCapsuleTotal(&mass, link_desc[i]->mass_kg, 1, link_desc[i]->radius_m, link_len[i]);
      dBodySetMass(b, &mass);
      dGeomID cap = dCreateCapsule(m.space, link_desc[i]->radius_m, link_len[i]);
      dGeomSetBody(cap, b);
      dGeomSetOffsetRotation(cap, z_to_x);
      m.AddGeom(cap, GeomRole::kLink, leg);
    }
    // The foot: segment L6 and the sphere, fixed to the tibia. In the tibia frame the foot
    // direction is -z (see ComputeLegGeometry) and the bend is at +L5/2 on x.
    dBodyID tibia = m.links[leg][2];
    if (robot.L(6) > 0) {
      dGeomID seg = dCreateCapsule(m.space, robot.tibia.radius_m, robot.L(6));
      dGeomSetBody(seg, tibia);
      dGeomSetOffsetPosition(seg, robot.L(5) / 2, 0, -robot.L(6) / 2);
      m.AddGeom(seg, GeomRole::kLink, leg);
    }
    dGeomID foot = dCreateSphere(m.space, robot.foot_radius_m);
    dGeomSetBody(foot, tibia);
    dGeomSetOffsetPosition(foot, robot.L(5) / 2, 0, -robot.L(6));
    m.foot_geoms[leg] = foot;
    m.AddGeom(foot, GeomRole::kFoot, leg);

    const std::array<dBodyID, 3> parent = {m.body, m.links[leg][0], m.links[leg][1]};
    for (int i = 0; i < 3; ++i) SetBodyPose(m.links[leg][i], g.link[i]);
    for (int i = 0; i < 3; ++i) {
      dJointID h = dJointCreateHinge(m.world, nullptr);
      dJointAttach(h, parent[i], m.links[leg][i]);
      dJointSetHingeAnchor(h, g.anchor[i].x(), g.anchor[i].y(), g.anchor[i].z());
      // ODE measures a hinge angle as body1 relative to body2, the opposite sense to ours: the
      // ODE axis is the negated physical axis, and then its angle is the Table I angle.
      const Eigen::Vector3d a = -g.axis[i];
      dJointSetHingeAxis(h, a.x(), a.y(), a.z());
      const double lo = robot.joint_min_rad[i] - config.joint_stop_margin_rad;
      const double hi = robot.joint_max_rad[i] + config.joint_stop_margin_rad;
      dJointSetHingeParam(h, dParamLoStop, lo);
      dJointSetHingeParam(h, dParamHiStop, hi);
      m.hinges[JointIndex(leg, i)] = h;
      dJointID motor = dJointCreateAMotor(m.world, nullptr);
      dJointAttach(motor, parent[i], m.links[leg][i]);
      dJointSetAMotorMode(motor, dAMotorUser);
      dJointSetAMotorNumAxes(motor, 1);
      dJointSetAMotorAxis(motor, 0, 1, a.x(), a.y(), a.z());  // fixed in the parent
      dJointSetAMotorParam(motor, dParamFMax, 0);
      dJointSetFeedback(motor, &m.motor_feedback[JointIndex(leg, i)]);
      m.motors[JointIndex(leg, i)] = motor;
    }
  }
  // Per robot geom: max_contacts with the plane and with each of up to kMaxTerrainPairs
  // terrain geoms (a foot on the corner of four rough cells touches four).
  constexpr int kMaxTerrainPairs = 8;
  const size_t per_geom = static_cast<size_t>(config.max_contacts) *
                          (1 + static_cast<size_t>(std::min(m.ground->size(), kMaxTerrainPairs)));
  const size_t max_points = m.geoms.size() * per_geom;
  m.contact_buffer.resize(per_geom);
  m.contact_feedback.resize(max_points);
  m.contact_leg.resize(max_points);
  m.contact_point.resize(max_points, Eigen::Vector3d::Zero());
  m.contact_normal.resize(max_points, Eigen::Vector3d::UnitZ());
  std::vector<dBodyID> bodies = {m.body};
  for (const auto& leg_links : m.links)
    bodies.insert(bodies.end(), leg_links.begin(), leg_links.end());
  m.before_step = std::make_unique<BodySnapshot>(std::move(bodies));
  m.Place(body_pose, q);
}

OdeModel::~OdeModel() {
  Impl& m = *impl_;
  dJointGroupDestroy(m.contact_group);
  m.ground.reset();
  dSpaceDestroy(m.space);  // destroys the geoms in it
  dWorldDestroy(m.world);  // destroys bodies and joints
  dCloseODE();
}

void OdeModel::Teleport(const Pose& body_pose, const PerJoint& q) { impl_->Place(body_pose, q); }

void OdeModel::SetBodyFixed(bool fixed) {
  if (fixed) {
    dBodySetKinematic(impl_->body);
    dBodySetLinearVel(impl_->body, 0, 0, 0);
    dBodySetAngularVel(impl_->body, 0, 0, 0);
  } else {
    dBodySetDynamic(impl_->body);
  }
}

void OdeModel::SetMotor(int joint, double velocity_rad_s, double max_torque_nm, double softness) {
  dJointID motor = impl_->motors.at(joint);
  dJointSetAMotorParam(motor, dParamVel, kMotorSign * velocity_rad_s);
  dJointSetAMotorParam(motor, dParamFMax, max_torque_nm);
  // ODE solves J v = vel - CFM * torque: torque = (vel - v) / CFM.
  dJointSetAMotorParam(motor, dParamCFM, softness > 0 ? softness : impl_->config.cfm);
  impl_->motor_limit_nm.at(joint) = max_torque_nm;
}

void OdeModel::Step(double dt) {
  Impl& m = *impl_;
  const bool optimistic = m.config.stepper == Stepper::kStep && !m.servo_at_limit;
  if (optimistic) {
    m.before_step->Save();
    for (int j = 0; j < kNumJoints; ++j)
      if (m.motor_limit_nm[j] > 0) dJointSetAMotorParam(m.motors[j], dParamFMax, dInfinity);
  }
  CollideAndStep(dt);
  // Torque each servo applied, against its limit (beyond it: the unbounded solve was wrong).
  auto beyond = [&](double fraction) {
    for (int j = 0; j < kNumJoints; ++j)
      if (m.motor_limit_nm[j] > 0 && std::abs(JointTorque(j)) > fraction * m.motor_limit_nm[j])
        return true;
    return false;
  };
  if (optimistic) {
    for (int j = 0; j < kNumJoints; ++j)
      if (m.motor_limit_nm[j] > 0)
        dJointSetAMotorParam(m.motors[j], dParamFMax, m.motor_limit_nm[j]);
    m.servo_at_limit = beyond(1.0);
    if (m.servo_at_limit) {
      m.before_step->Restore();
      ++m.resolved_steps;
      CollideAndStep(dt);
    }
  } else {
    m.servo_at_limit = beyond(0.999);  // still (nearly) at a limit: stay bounded
  }
}

int64_t OdeModel::ResolvedSteps() const { return impl_->resolved_steps; }

void OdeModel::CollideAndStep(double dt) {
  Impl& m = *impl_;
  size_t used = 0;
  feet_ = {};
  non_foot_contact_ = false;
  body_contact_ = false;
  dSurfaceParameters surface{};
  surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  surface.mu = m.robot.ground_friction;
  // Spring-damper contact (ODE manual, "Joint error and the ERP", "Soft constraint and CFM").
  const double kp = m.config.contact_stiffness, kd = m.config.contact_damping;
  surface.soft_erp = dt * kp / (dt * kp + kd);
  surface.soft_cfm = 1.0 / (dt * kp + kd);
  if (m.robot.ground_restitution > 0) {
    surface.mode |= dContactBounce;
    surface.bounce = m.robot.ground_restitution;
    surface.bounce_vel = 0.01;
  }
  for (const Impl::GeomInfo& info : m.geoms) {
    const int n = m.ground->Collide(info.geom, m.config.max_contacts, m.contact_buffer.data(),
                                    static_cast<int>(m.contact_buffer.size()));
    for (int i = 0; i < n; ++i) {
      dContact& c = m.contact_buffer[i];
      c.surface = surface;
      dJointID j = dJointCreateContact(m.world, m.contact_group, &c);
      dJointAttach(j, dGeomGetBody(info.geom), nullptr);
      m.contact_leg[used] = info.role == GeomRole::kFoot ? info.leg : -1;
      dJointSetFeedback(j, &m.contact_feedback[used]);
      ++used;
      if (info.role == GeomRole::kFoot) {
        feet_[info.leg].in_contact = true;
        ++feet_[info.leg].points;
        m.contact_point[used - 1] = ToEigen(c.geom.pos);
        m.contact_normal[used - 1] = ToEigen(c.geom.normal);
      } else {
        non_foot_contact_ = true;
        body_contact_ = body_contact_ || info.role == GeomRole::kBody;
      }
    }
  }
  contact_points_ = static_cast<int>(used);
  if (m.config.stepper == Stepper::kQuickStep) {
    // QuickStep shuffles its constraints with ODE's global generator: give each model its own
    // sequence so that runs are reproducible whatever else the process simulates.
    dRandSetSeed(m.rand_seed);
    dWorldQuickStep(m.world, dt);
    m.rand_seed = dRandGetSeed();
  } else {
    dWorldStep(m.world, dt);
  }
  for (size_t i = 0; i < used; ++i) {
    const int leg = m.contact_leg[i];
    if (leg < 0) continue;
    feet_[leg].force += ToEigen(m.contact_feedback[i].f1);
    const Eigen::Vector3d& p = m.contact_point[i];
    const Eigen::Vector3d& n = m.contact_normal[i];
    dVector3 v;
    dBodyGetPointVel(dGeomGetBody(m.foot_geoms[leg]), p.x(), p.y(), p.z(), v);
    const Eigen::Vector3d vel = ToEigen(v);
    feet_[leg].slip_velocity += (vel - vel.dot(n) * n) / feet_[leg].points;
  }
  dJointGroupEmpty(m.contact_group);
}

double OdeModel::JointAngle(int joint) const {
  return dJointGetHingeAngle(impl_->hinges.at(joint));
}

double OdeModel::JointRate(int joint) const {
  return dJointGetHingeAngleRate(impl_->hinges.at(joint));
}

double OdeModel::JointTorque(int joint) const {
  // What the servo itself exerts (its motor current): the angular motor's torque on the
  // child about the axis. A mechanical stop's reaction is not part of it.
  dVector3 axis;
  dJointGetHingeAxis(impl_->hinges.at(joint), axis);
  return -ToEigen(impl_->motor_feedback[joint].t2).dot(ToEigen(axis));  // ODE axis = -physical axis
}

Pose OdeModel::BodyPose() const {
  Pose p;
  p.position = ToEigen(dBodyGetPosition(impl_->body));
  p.orientation = ToEigenQuat(dBodyGetQuaternion(impl_->body));
  return p;
}

Eigen::Vector3d OdeModel::BodyLinearVelocity() const {
  return ToEigen(dBodyGetLinearVel(impl_->body));
}

Eigen::Vector3d OdeModel::BodyAngularVelocity() const {
  return ToEigen(dBodyGetAngularVel(impl_->body));
}

Eigen::Vector3d OdeModel::FootCentre(int leg) const {
  dVector3 p;
  dGeomCopyPosition(impl_->foot_geoms.at(leg), p);
  return ToEigen(p);
}

Pose OdeModel::LinkPose(int leg, int link) const {
  dBodyID b = impl_->links.at(leg).at(link);
  Pose p;
  p.position = ToEigen(dBodyGetPosition(b));
  p.orientation = ToEigenQuat(dBodyGetQuaternion(b));
  return p;
}

double StandingHeight(const RobotDescription& robot, const PerJoint& q) {
  double height = robot.body_thickness_m / 2;  // the plate's underside on the ground
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const JointVector ql(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
    const internal::LegGeometry g = internal::ComputeLegGeometry(robot, leg, ql);
    auto lowest = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
      return std::min(a.z(), b.z()) - radius;
    };
    const double low =
        std::min({lowest(g.anchor[0], g.anchor[1], robot.coxa.radius_m),
                  lowest(g.anchor[1], g.anchor[2], robot.femur.radius_m),
                  lowest(g.anchor[2], g.bend, robot.tibia.radius_m),
                  lowest(g.bend, g.foot, robot.tibia.radius_m), g.foot.z() - robot.foot_radius_m});
    height = std::max(height, -low);
  }
  return height;
}

}  // namespace hexapod::sim
