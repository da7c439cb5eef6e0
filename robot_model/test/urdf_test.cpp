// Tests robot_model/urdf.cpp through `hexapod-kin urdf`: check_urdf (urdfdom) accepts the
// document; urdfdom reads back the description's links, limits and masses; and the URDF's
// forward kinematics, computed by orocos-kdl from urdfdom's model, put every foot where
// `hexapod-kin fk` does (1e-9 m) and give Table I's frame F2 (rows 1-6) for random angles.

#include "robot_model/urdf.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "robot_model/description.h"
#include "robot_model/joint_names.h"
#include "robot_model/kinematics.h"

namespace hexapod {
namespace {

const std::string kBin = HEXAPOD_BIN_DIR;

int RunCommand(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  const int s = pclose(p);
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG);
  return d;
}

// `hexapod-kin urdf` of the shipped description, once.
const std::string& UrdfText() {
  static const std::string text = [] {
    std::string out;
    EXPECT_EQ(RunCommand(kBin + "/hexapod-kin urdf", &out), 0) << out;
    return out;
  }();
  return text;
}

KDL::Frame ToKdl(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// urdfdom's model as a KDL tree, joint by joint as kdl_parser builds it (not packaged here).
void AddChildren(const urdf::LinkConstSharedPtr& link, KDL::Tree* tree) {
  for (const urdf::LinkSharedPtr& child : link->child_links) {
    const urdf::JointSharedPtr& j = child->parent_joint;
    const KDL::Frame origin = ToKdl(j->parent_to_joint_origin_transform);
    const KDL::Vector axis(j->axis.x, j->axis.y, j->axis.z);
    const KDL::Joint joint =
        j->type == urdf::Joint::FIXED
            ? KDL::Joint(j->name, KDL::Joint::None)
            : KDL::Joint(j->name, origin.p, origin.M * axis, KDL::Joint::RotAxis);
    ASSERT_TRUE(tree->addSegment(KDL::Segment(child->name, joint, origin), link->name));
    AddChildren(child, tree);
  }
}

KDL::Chain LegChain(int leg) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(UrdfText());
  EXPECT_TRUE(model);
  KDL::Tree tree(model->getRoot()->name);
  AddChildren(model->getRoot(), &tree);
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain("base_link", "leg" + std::to_string(leg) + "_foot", chain));
  return chain;
}

KDL::Frame UrdfFoot(const KDL::Chain& chain, const JointVector& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray joints(chain.getNrOfJoints());
  for (int j = 0; j < 3; ++j) joints(j) = q[j];
  KDL::Frame f;
  EXPECT_GE(fk.JntToCart(joints, f), 0);
  return f;
}

TEST(UrdfTest, CheckUrdfAcceptsIt) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("urdf_test_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(file) << UrdfText();
  std::string out;
  const int rc = RunCommand("check_urdf " + file.string(), &out);
  std::filesystem::remove(file);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("Successfully Parsed XML"), std::string::npos) << out;
  EXPECT_NE(out.find("root Link: base_link has 6 child(ren)"), std::string::npos) << out;
}

TEST(UrdfTest, CarriesTheDescriptionsLinksLimitsAndMasses) {
  const RobotDescription& d = Robot();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(UrdfText());
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), d.name);
  EXPECT_EQ(model->links_.size(), 1u + 4 * kNumLegs);
  EXPECT_EQ(model->joints_.size(), 4u * kNumLegs);
  for (int leg = 1; leg <= kNumLegs; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const auto joint = model->getJoint(JointName(3 * (leg - 1) + j));
      ASSERT_TRUE(joint);
      EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
      EXPECT_EQ(joint->limits->lower, d.joint_min_rad[j]);
      EXPECT_EQ(joint->limits->upper, d.joint_max_rad[j]);
      EXPECT_EQ(joint->limits->effort, d.servo.stall_torque_nm);
      EXPECT_EQ(joint->limits->velocity, d.servo.no_load_speed_rad_s);
    }
    const auto foot = model->getLink("leg" + std::to_string(leg) + "_foot");
    ASSERT_TRUE(foot && foot->collision);
    ASSERT_EQ(foot->collision->geometry->type, urdf::Geometry::SPHERE);
    EXPECT_EQ(static_cast<const urdf::Sphere&>(*foot->collision->geometry).radius, d.foot_radius_m);
  }
  double mass = 0;
  for (const auto& [name, link] : model->links_) {
    if (link->inertial) mass += link->inertial->mass;
    EXPECT_TRUE(link->visual && link->collision) << name;
  }
  EXPECT_NEAR(mass, d.TotalMassKg(), 1e-12);
  const auto& body = *model->getLink("base_link")->inertial;
  EXPECT_EQ(body.ixx, d.body_inertia_kg_m2[0]);
  EXPECT_EQ(body.izz, d.body_inertia_kg_m2[2]);
}

TEST(UrdfTest, FeetAreWhereHexapodKinFkPutsThem) {
  const RobotDescription& d = Robot();
  std::mt19937 rng(20);
  std::vector<JointVector> poses = {JointVector::Zero(),
                                    {d.home_rad[0], d.home_rad[1], d.home_rad[2]},
                                    {d.rest_rad[0], d.rest_rad[1], d.rest_rad[2]},
                                    {d.joint_min_rad[0], d.joint_min_rad[1], d.joint_min_rad[2]},
                                    {d.joint_max_rad[0], d.joint_max_rad[1], d.joint_max_rad[2]}};
  for (int i = 0; i < 3; ++i) {
    JointVector q;
    for (int j = 0; j < 3; ++j)
      q[j] = std::uniform_real_distribution<double>(d.joint_min_rad[j], d.joint_max_rad[j])(rng);
    poses.push_back(q);
  }
  double worst = 0;
  for (int leg = 1; leg <= kNumLegs; ++leg) {
    const KDL::Chain chain = LegChain(leg);
    ASSERT_EQ(chain.getNrOfJoints(), 3u);
    for (const JointVector& q : poses) {
      char args[160];
      std::snprintf(args, sizeof args, " fk %d %.17g %.17g %.17g", leg, q[0], q[1], q[2]);
      std::string out;
      ASSERT_EQ(RunCommand(kBin + "/hexapod-kin" + args, &out), 0) << out;
      const nlohmann::json fk = nlohmann::json::parse(out);
      const KDL::Frame f = UrdfFoot(chain, q);
      for (int k = 0; k < 3; ++k) {
        const double err = std::abs(f.p(k) - fk["foot"][k].get<double>());
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << "leg " << leg << args;
      }
    }
  }
  std::printf("largest foot difference over %zu poses x 6 legs: %.3g m\n", poses.size(), worst);
}

TEST(UrdfTest, TheFootLinkIsTableIsFrameF2) {
  const RobotDescription& d = Robot();
  std::mt19937 rng(6);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegKinematics kin(d, leg);
    const KDL::Chain chain = LegChain(leg + 1);
    for (int i = 0; i < 200; ++i) {
      JointVector q;
      for (int j = 0; j < 3; ++j) q[j] = std::uniform_real_distribution<double>(-3, 3)(rng);
      const auto rows = kin.TableRows(q);
      Eigen::Isometry3d f2 = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 6; ++r) f2 = f2 * DhTransform(rows[r]);
      const KDL::Frame f = UrdfFoot(chain, q);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(f.p(r), f2.translation()[r], 1e-12);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.M(r, c), f2.linear()(r, c), 1e-12);
      }
    }
  }
}

TEST(UrdfTest, CapsuleInertiaIsASolidCapsules) {
  // A thin one is a rod: m l^2 / 12 across it, almost nothing about its axis.
  const CapsuleInertia rod = CapsuleInertiaOf(2.0, 1e-9, 3.0);
  EXPECT_NEAR(rod.transverse, 2.0 * 9.0 / 12.0, 1e-8);
  EXPECT_NEAR(rod.axial, 0.0, 1e-12);
  // Length 0 is a solid sphere: 2/5 m r^2 about every axis.
  const CapsuleInertia ball = CapsuleInertiaOf(2.0, 0.5, 0.0);
  EXPECT_NEAR(ball.axial, 0.4 * 2.0 * 0.25, 1e-12);
  EXPECT_NEAR(ball.transverse, 0.4 * 2.0 * 0.25, 1e-12);
}

}  // namespace
}  // namespace hexapod
