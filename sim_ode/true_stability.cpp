#include "sim_ode/true_stability.h"

#include <array>
#include <vector>

#include "gait_controller/static_stability.h"

namespace hexapod::sim {

bool FootOnGround(const RobotDescription& robot, const Truth& truth, int leg) {
  return truth.foot_contact[leg] ||
         truth.foot_position[leg].z() - robot.foot_radius_m <= kOnGroundClearanceM;
}

Eigen::Vector3d CentreOfMass(const RobotDescription& robot, const OdeModel& model) {
  Eigen::Vector3d sum = robot.body_mass_kg * model.BodyPose().position;
  double mass = robot.body_mass_kg;
  const std::array<double, 3> link_mass = {robot.coxa.mass_kg, robot.femur.mass_kg,
                                           robot.tibia.mass_kg};
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int link = 0; link < 3; ++link) {
      sum += link_mass[link] * model.LinkPose(leg, link).position;
      mass += link_mass[link];
    }
  return sum / mass;
}

double TrueStabilityMargin(const Simulator& sim, int failed_leg) {
  const RobotDescription& robot = sim.robot();
  const Truth& truth = sim.observation().truth;
  std::vector<Eigen::Vector2d> support;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (leg != failed_leg && FootOnGround(robot, truth, leg))
      support.push_back(truth.foot_position[leg].head<2>());
  return gait::StaticStabilityMargin(support, CentreOfMass(robot, sim.model()).head<2>());
}

}  // namespace hexapod::sim
