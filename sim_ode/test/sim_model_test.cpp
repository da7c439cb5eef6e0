// Tests sim_ode/sim_model.cpp: the ODE model agrees with the Table I kinematics
// (robot_model/kinematics.h, the function behind `hexapod-kin fk`): joint zero, sign and
// axes, foot centres, masses, and the standing height.

#include "sim_ode/sim_model.h"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "robot_model/kinematics.h"
#include "tests/support/child_process.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

PerJoint RandomPose(std::mt19937_64& rng) {
  PerJoint q{};
  for (int i = 0; i < kNumJoints; ++i) {
    std::uniform_real_distribution<double> u(Robot().joint_min_rad[i % 3],
                                             Robot().joint_max_rad[i % 3]);
    q[i] = u(rng);
  }
  return q;
}

JointVector LegOf(const PerJoint& q, int leg) {
  return JointVector(q[JointIndex(leg, 0)], q[JointIndex(leg, 1)], q[JointIndex(leg, 2)]);
}

// Foot centre in the body's centre frame, from the simulated world poses.
Eigen::Vector3d FootInBody(const OdeModel& m, int leg) {
  const Pose b = m.BodyPose();
  return b.orientation.conjugate() * (m.FootCentre(leg) - b.position);
}

Pose SomeBodyPose() {
  Pose p;
  p.position = Eigen::Vector3d(0.3, -0.2, 0.5);  // well above the ground: no contacts
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  return p;
}

TEST(SimModelTest, PlacedPoseReadsBackAsTableIAngles) {
  // Geometric: teleport to random angles, ODE's hinge angles and foot spheres must agree with
  // the kinematics to rounding (1e-9: a few hundred ulps of the chained transforms).
  std::mt19937_64 rng(7);
  const RobotKinematics kin(Robot());
  OdeModel model(Robot(), SimConfig{}, SomeBodyPose(), UniformPose(Robot().home_rad));
  for (int trial = 0; trial < 200; ++trial) {
    const PerJoint q = RandomPose(rng);
    model.Teleport(SomeBodyPose(), q);
    for (int i = 0; i < kNumJoints; ++i)
      ASSERT_NEAR(model.JointAngle(i), q[i], 1e-9) << "joint " << i;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d fk = kin.leg(leg).FootPosition(LegOf(q, leg));
      ASSERT_LT((FootInBody(model, leg) - fk).norm(), 1e-9)
          << "leg " << leg + 1 << " trial " << trial;
    }
  }
}

// `hexapod-kin fk LEG T1 T2 T3` (gait_controller/kin_main.cpp), the command line face of
// the same kinematics: its foot position as JSON.
Eigen::Vector3d KinCliFoot(int leg, const JointVector& q) {
  auto number = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  const test::RunResult r =
      test::Run({std::string(HEXAPOD_BIN_DIR) + "/hexapod-kin", "--config", HEXAPOD_DEFAULT_CONFIG,
                 "fk", std::to_string(leg + 1), number(q[0]), number(q[1]), number(q[2])});
  EXPECT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  return Eigen::Vector3d(j["foot"][0].get<double>(), j["foot"][1].get<double>(),
                         j["foot"][2].get<double>());
}

TEST(SimModelTest, FeetAgreeWithHexapodKinFk) {
  // Each simulated foot centre equals `hexapod-kin fk` for the same joint angles
  // (1e-9 m: JSON carries 17 significant digits, the rest is rounding in the chains).
  std::mt19937_64 rng(3);
  OdeModel model(Robot(), SimConfig{}, SomeBodyPose(), UniformPose(Robot().home_rad));
  for (int trial = 0; trial < 10; ++trial) {
    const PerJoint q = RandomPose(rng);
    model.Teleport(SomeBodyPose(), q);
    for (int leg = 0; leg < kNumLegs; ++leg)
      EXPECT_LT((FootInBody(model, leg) - KinCliFoot(leg, LegOf(q, leg))).norm(), 1e-9)
          << "leg " << leg + 1 << " trial " << trial;
  }
}

TEST(SimModelTest, DrivenJointsMoveFeetWhereForwardKinematicsSays) {
  // Dynamic: hold the body fixed in the air, drive every hinge with its motor to random
  // targets and let ODE move the links through the joints. Then the foot sphere must sit at
  // FK(the hinge angles ODE measures): this checks each joint's anchor, axis and sign, not
  // only our placement code. 1e-6 m: ODE's joint constraints drift by less than that at
  // ERP 0.2 and CFM 1e-9 once the links are at rest.
  std::mt19937_64 rng(11);
  const RobotKinematics kin(Robot());
  SimConfig config;
  OdeModel model(Robot(), config, SomeBodyPose(), UniformPose(Robot().home_rad));
  model.SetBodyFixed(true);
  for (int trial = 0; trial < 10; ++trial) {
    const PerJoint target = RandomPose(rng);
    for (int step = 0; step < 3000; ++step) {
      for (int i = 0; i < kNumJoints; ++i) {
        const double v = std::clamp(20.0 * (target[i] - model.JointAngle(i)), -6.0, 6.0);
        model.SetMotor(i, v, 1.4);
      }
      model.Step(0.001);
    }
    PerJoint measured{};
    for (int i = 0; i < kNumJoints; ++i) {
      measured[i] = model.JointAngle(i);
      EXPECT_NEAR(measured[i], target[i], 2e-3) << "joint " << i << " did not reach its target";
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d fk = kin.leg(leg).FootPosition(LegOf(measured, leg));
      EXPECT_LT((FootInBody(model, leg) - fk).norm(), 1e-6)
          << "leg " << leg + 1 << " trial " << trial;
    }
  }
}

TEST(SimModelTest, PositiveAnglesTurnTheWayTableISays) {
  // Independent of FK: + hip moves leg 1's foot towards +y, + knee raises it, + ankle moves it out.
  OdeModel model(Robot(), SimConfig{}, Pose{}, UniformPose(Robot().home_rad));
  PerJoint q = UniformPose(Robot().home_rad);
  model.Teleport(Pose{}, q);
  const Eigen::Vector3d p0 = model.FootCentre(0);
  q[0] += 0.1;
  model.Teleport(Pose{}, q);
  EXPECT_GT(model.FootCentre(0).y(), p0.y() + 0.01);
  q[0] -= 0.1;
  q[1] += 0.1;
  model.Teleport(Pose{}, q);
  EXPECT_GT(model.FootCentre(0).z(), p0.z() + 0.005);
  q[1] -= 0.1;
  q[2] += 0.1;
  model.Teleport(Pose{}, q);
  EXPECT_GT(model.FootCentre(0).x(), p0.x() + 0.005);
}

TEST(SimModelTest, StandingHeightPutsFeetOnTheGround) {
  const PerJoint home = UniformPose(Robot().home_rad);
  const double h = StandingHeight(Robot(), home);
  // config/tigerbug.toml: feet 0.1143 m below the centre, foot radius 0.020 m.
  EXPECT_NEAR(h, 0.1143 + 0.020, 2e-4);
  Pose p;
  p.position.z() = h;
  OdeModel model(Robot(), SimConfig{}, p, home);
  for (int leg = 0; leg < kNumLegs; ++leg)
    EXPECT_NEAR(model.FootCentre(leg).z(), Robot().foot_radius_m, 1e-12);
  // Resting: the coxa brackets under the plate (hip axis L2 below the centre, capsule radius)
  // reach lower than the feet and the plate.
  EXPECT_NEAR(StandingHeight(Robot(), UniformPose(Robot().rest_rad)),
              Robot().L(2) + Robot().coxa.radius_m, 1e-12);
}

TEST(SimModelTest, FallingRobotLandsOnItsFeetAndWeighsItsMass) {
  // Joints locked by stiff motors at home, dropped from 5 mm: after settling, the vertical
  // contact forces on the six feet add up to m g (within 1%: residual bounce and ODE's CFM).
  const PerJoint home = UniformPose(Robot().home_rad);
  Pose p;
  p.position.z() = StandingHeight(Robot(), home) + 0.005;
  OdeModel model(Robot(), SimConfig{}, p, home);
  for (int step = 0; step < 2000; ++step) {
    for (int i = 0; i < kNumJoints; ++i)
      model.SetMotor(i, 20.0 * (home[i] - model.JointAngle(i)), 1.4);
    model.Step(0.001);
  }
  double fz = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(model.Foot(leg).in_contact) << "leg " << leg + 1;
    fz += model.Foot(leg).force.z();
  }
  EXPECT_NEAR(fz, Robot().TotalMassKg() * 9.81, 0.01 * Robot().TotalMassKg() * 9.81);
  EXPECT_FALSE(model.NonFootContact());
}

TEST(SimModelTest, TwoModelsCoexist) {
  // dInitODE2/dCloseODE are counted: destroying one model leaves the other usable.
  auto a = std::make_unique<OdeModel>(Robot(), SimConfig{}, SomeBodyPose(),
                                      UniformPose(Robot().home_rad));
  {
    OdeModel b(Robot(), SimConfig{}, SomeBodyPose(), UniformPose(Robot().rest_rad));
    b.Step(0.001);
  }
  a->Step(0.001);
  EXPECT_TRUE(a->BodyPose().position.allFinite());
}

TEST(SimModelTest, TheFootIsTheLowestPointOverTheWalkingWorkspace) {
  // The foot sphere must be what touches the ground. The foot segment L6 is perpendicular to
  // the tibia, so when the foot comes in towards the body the tibia leans and the bend (the
  // tibia capsule's lower end) drops below the foot centre; it stays above the sphere's
  // underside while tibia.radius + L6 sin(lean) < foot_radius. Checked over every foot
  // position walking asks for (the home stance + up to one stride in any horizontal
  // direction: a stance that has not been re-centred after direction changes), the body
  // raised or lowered to its limits, and tilted to its roll and pitch limits, in the world.
  // With the first description's 12 mm foot this failed by 6 mm (the tibia of leg 4 landed
  // on the ground in forward walking, walking_test).
  const RobotDescription& r = Robot();
  const RobotKinematics kin(r);
  double worst = 1;
  int poses = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d home =
        kin.leg(leg).FootPosition(JointVector(r.home_rad[0], r.home_rad[1], r.home_rad[2]));
    for (double dz : {-r.body_limit_translation_m[2], 0.0, r.body_limit_translation_m[2]}) {
      for (int a = 0; a < 48; ++a) {
        for (double f : {0.25, 0.5, 0.75, 1.0}) {
          const double d = f * r.gait.stride_m, ang = 2 * M_PI * a / 48;
          const Eigen::Vector3d foot =
              home + Eigen::Vector3d(d * std::cos(ang), d * std::sin(ang), dz);
          const auto ik = kin.leg(leg).InverseKinematics(foot);
          ASSERT_TRUE(ik.reachable) << "leg " << leg + 1 << " foot " << foot.transpose();
          const internal::LegGeometry g = internal::ComputeLegGeometry(r, leg, ik.q);
          const double rl = r.body_limit_rotation_rad[0], pl = r.body_limit_rotation_rad[1];
          for (double roll : {-rl, 0.0, rl}) {
            for (double pitch : {-pl, 0.0, pl}) {
              const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                               .toRotationMatrix();
              const double sole = (tilt * g.foot).z() - r.foot_radius_m;
              const double link =
                  std::min((tilt * g.anchor[2]).z(), (tilt * g.bend).z()) - r.tibia.radius_m;
              worst = std::min(worst, link - sole);
              ++poses;
              EXPECT_GT(link, sole + 1e-3) << "leg " << leg + 1 << " foot " << foot.transpose()
                                           << " roll " << roll << " pitch " << pitch;
            }
          }
        }
      }
    }
  }
  std::printf("%d poses: the tibia and foot segment clear the sole by %.2f mm or more\n", poses,
              1e3 * worst);
}

}  // namespace
}  // namespace hexapod::sim
