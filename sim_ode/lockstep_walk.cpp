#include "sim_ode/lockstep_walk.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gait_controller/controller_lcm.h"
#include "robot_model/attitude.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/true_stability.h"

namespace hexapod::sim {

joint_cmd_t LockstepTick(Simulator& sim, gait::ControllerLcm& controller, int64_t n,
                         teleop_cmd_t teleop, int64_t* rejected) {
  joint_state_t state = ToJointState(sim.observation());
  state.seq = n;
  controller.OnJointState(state);
  imu_t imu = ToImu(sim.observation());
  imu.seq = n;
  controller.OnImu(imu);
  teleop.seq = n + 1;
  controller.OnTeleop(teleop);
  const joint_cmd_t cmd = controller.Tick(n, SimMicros(sim.time_s()), n);
  if (controller.started() && sim.ApplyCommand(FromLcm(cmd)) == CommandResult::kRejected)
    ++*rejected;
  sim.StepPeriod();
  return cmd;
}

LockstepWalk WalkInLockstep(const RobotDescription& robot, const LockstepWalkOptions& o) {
  Simulator sim(robot, LoadSimConfig(DefaultSimConfigPath()));
  gait::ControllerConfig config = gait::ControllerConfig::FromDescription(robot);
  config.core.gait.name = o.gait;
  gait::ControllerLcm controller(robot, config);
  const double rate = robot.gait.control_rate_hz;
  const int64_t fail_tick = std::llround(o.fail_at_s * rate);
  const int64_t steady_tick = std::llround((o.fail_at_s + o.steady_s) * rate);
  const int64_t end_tick = std::llround(o.end_s * rate);
  const int failed = o.failed_leg;
  LockstepWalk r;
  r.fail_tick = failed >= 0 ? fail_tick : -1;
  double x_steady = 0;
  int64_t walking_ticks = 0, swings = 0;
  for (int64_t n = 0; n < end_tick; ++n) {
    if (failed >= 0 && n == fail_tick) sim.FailLeg(failed);
    teleop_cmd_t t{};
    t.sender = "lockstep-walk";
    t.walk_m[0] = n >= 10 ? robot.gait.stride_m : 0;  // neutral first: arms the driver
    LockstepTick(sim, controller, n, t, &r.rejected_commands);
    const gait_status_t st = controller.Status();
    const Truth& truth = sim.observation().truth;
    if (n == steady_tick) x_steady = truth.body.position.x();
    if (st.walking && r.switch_tick < 0) ++walking_ticks;
    if (st.walking && st.k == 0 && r.switch_tick < 0) ++swings;
    if (failed >= 0) {
      if (r.switch_tick < 0 && st.gait_name == "five-" + std::to_string(failed + 1))
        r.switch_tick = n;
      r.failure = st.leg_failure[failed];
    }
    if (n < fail_tick) continue;
    const Eigen::Vector3d up = truth.body.orientation * Eigen::Vector3d::UnitZ();
    const double tilt = Tilt(truth.body.orientation);
    r.max_tilt_rad = std::max(r.max_tilt_rad, tilt);
    r.lowest_body_m =
        std::min(r.lowest_body_m, truth.body.position.z() - robot.body_thickness_m / 2 * up.z() -
                                      robot.body_radius_m * std::sin(tilt));
    if (failed < 0 || r.switch_tick >= 0)
      r.lowest_margin_m = std::min(r.lowest_margin_m, TrueStabilityMargin(sim, failed));
  }
  r.speed_m_s = (sim.observation().truth.body.position.x() - x_steady) /
                (static_cast<double>(end_tick - steady_tick) / rate);
  r.gait = controller.Status().gait_name;
  const gait::GaitTable* table = gait::GaitByName(o.gait);
  r.cycle_ticks = swings > 0 && table ? table->num_phases() * walking_ticks / swings : 0;
  r.link_contacts = sim.statistics().non_foot_contact_steps;
  return r;
}

}  // namespace hexapod::sim
