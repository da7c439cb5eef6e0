#include "gait_controller/script_runner.h"

#include <cmath>

namespace hexapod::gait {

int64_t RunScript(
    const teleop::CommandScript& script, ControllerLcm& controller, const ScriptRunOptions& options,
    const std::function<void(int64_t, const joint_cmd_t&, const gait_status_t&)>& on_tick) {
  const double rate = controller.config().core.control_rate_hz;
  const RobotDescription& robot = controller.controller().core().kinematics().robot();
  // The start pose, as a simulator would report it.
  joint_state_t start{};
  start.source = joint_state_t::SOURCE_SIM;
  start.tick = -1;
  start.cmd_tick = -1;
  const auto& pose = options.start_standing ? robot.home_rad : robot.rest_rad;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) {
      start.position[JointIndex(i, j)] = pose[j];
      start.valid[JointIndex(i, j)] = true;
    }
  controller.OnJointState(start);
  const int64_t last = static_cast<int64_t>(std::floor(script.end_s * rate + 1e-9));
  for (int64_t tick = 0; tick <= last; ++tick) {
    const double t = tick / rate;
    teleop_cmd_t cmd = teleop::CommandAt(script, t + 1e-9);
    cmd.sender = "script";
    cmd.seq = tick + 1;
    cmd.utime = static_cast<int64_t>(std::llround(t * 1e6));
    controller.OnTeleop(cmd);
    const joint_cmd_t out = controller.Tick(tick, cmd.utime);
    on_tick(tick, out, controller.Status());
  }
  return last + 1;
}

}  // namespace hexapod::gait
