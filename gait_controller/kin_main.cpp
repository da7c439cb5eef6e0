// hexapod-kin: the Table I kinematics from the command line, JSON on stdout.
//
//   hexapod-kin fk LEG T1 T2 T3        foot position and foot-frame rotation in the centre frame
//   hexapod-kin jacobian LEG T1 T2 T3  d foot / d theta (3x3)
//   hexapod-kin ik LEG X Y Z           closed-form inverse (knee-up branch)
//   hexapod-kin geometry               link lengths, joint limits, home and rest poses
//   hexapod-kin urdf                   the description as URDF (XML, not JSON) on stdout
//
// LEG is the paper's leg number 1..6; angles in radians, positions in metres.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bus/flags.h"
#include "robot_model/description.h"
#include "robot_model/joint_names.h"
#include "robot_model/kinematics.h"
#include "robot_model/urdf.h"

namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json Mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}
json Arr(const std::array<double, 3>& a) { return json::array({a[0], a[1], a[2]}); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-kin: forward kinematics, Jacobian, inverse kinematics and geometry of the robot "
      "description (the paper's Table I, corrected last row). JSON on stdout. LEG is 1..6 (leg 1 "
      "points along +x), angles in radians, positions in metres in the centre frame. `urdf` "
      "prints the description as URDF instead: hexapod-kin urdf > tigerbug.urdf"};
  app.require_subcommand(1);
  std::string config = hexapod::DefaultConfigPath();
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  int leg = 1;
  std::vector<double> values;

  auto* fk = app.add_subcommand(
      "fk", "foot position and foot-frame rotation for joint angles T1 T2 T3 (rad)");
  auto* jac = app.add_subcommand("jacobian",
                                 "3x3 Jacobian d(foot)/d(theta) at joint angles T1 T2 T3 (rad)");
  auto* ik = app.add_subcommand(
      "ik",
      "joint angles for a foot position X Y Z (m); reachable=false if out of reach or limits");
  auto* geo = app.add_subcommand(
      "geometry", "link lengths L1..L6 (m), joint limits, home and rest joint angles (rad)");
  auto* urdf = app.add_subcommand(
      "urdf",
      "the description as URDF (links, joints, limits, masses, inertias, collision and visual "
      "shapes) for RViz, Gazebo, MuJoCo; joint values are Theta1..3 of Table I");
  for (auto* sub : {fk, jac, ik}) {
    sub->add_option("LEG", leg, "leg number 1..6")
        ->required()
        ->check(hexapod::bus::FiniteRange(1, 6));
    sub->add_option("VALUES", values, sub == ik ? "X Y Z (m)" : "T1 T2 T3 (rad)")
        ->required()
        ->expected(3);
  }
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  for (double v : values) {
    if (!std::isfinite(v)) {
      std::cerr << "hexapod-kin: values must be finite numbers\n";
      return 2;
    }
  }
  hexapod::RobotDescription robot;
  try {
    robot = hexapod::LoadRobotDescription(config);
  } catch (const hexapod::ConfigError& e) {
    std::cerr << "hexapod-kin: " << e.what() << "\n";
    return 2;
  }
  if (urdf->parsed()) {
    std::cout << hexapod::RobotUrdf(robot);
    return 0;
  }
  const hexapod::LegKinematics kin(robot, leg - 1);
  // The joints of T1 T2 T3 that lie outside the description's limits (FK is still computed:
  // the geometry is defined there, the robot cannot reach it).
  auto limits = [&] {
    json outside = json::array();
    for (int j = 0; j < 3; ++j)
      if (values[j] < robot.joint_min_rad[j] || values[j] > robot.joint_max_rad[j])
        outside.push_back(hexapod::kJointKindNames[j]);
    return outside;
  };
  json out;
  if (fk->parsed()) {
    const hexapod::JointVector q(values[0], values[1], values[2]);
    const Eigen::Isometry3d f = kin.FootFrame(q);
    const json outside = limits();
    out = {{"leg", leg},
           {"foot", Vec(kin.FootPosition(q))},
           {"rotation", Mat(f.linear())},
           {"within_limits", outside.empty()},
           {"outside_limits", outside}};
  } else if (jac->parsed()) {
    const hexapod::JointVector q(values[0], values[1], values[2]);
    const json outside = limits();
    out = {{"leg", leg},
           {"jacobian", Mat(kin.Jacobian(q))},
           {"within_limits", outside.empty()},
           {"outside_limits", outside}};
  } else if (ik->parsed()) {
    const auto r = kin.InverseKinematics(Eigen::Vector3d(values[0], values[1], values[2]));
    out = {{"leg", leg}, {"joints", Vec(r.q)}, {"reachable", r.reachable}};
  } else if (geo->parsed()) {
    json links;
    for (int i = 1; i <= 6; ++i) links["L" + std::to_string(i)] = robot.L(i);
    out = {{"name", robot.name},
           {"links_m", links},
           {"foot_radius_m", robot.foot_radius_m},
           {"joint_min_rad", Arr(robot.joint_min_rad)},
           {"joint_max_rad", Arr(robot.joint_max_rad)},
           {"home_rad", Arr(robot.home_rad)},
           {"rest_rad", Arr(robot.rest_rad)}};
  }
  std::cout << out.dump() << "\n";
  return 0;
}
