// The in-process lockstep loop of one mission (sweep/mission.h).
#include "sweep/mission.h"

#include <cmath>

#include "gait_controller/controller_lcm.h"
#include "sim_ode/sim_lcm.h"

namespace hexapod::sweep {

MissionMetrics RunMission(const MissionSetup& setup,
                          const std::function<void(const TickView&)>& observer) {
  sim::Simulator sim(setup.robot, setup.sim, setup.start);
  gait::ControllerLcm controller(setup.robot, setup.controller);
  MetricsRecorder recorder(setup.robot, sim);
  const double duration_s = setup.duration_s > 0 ? setup.duration_s : setup.script.end_s;
  // Tick n runs while its start time is inside the duration.
  const int64_t ticks = static_cast<int64_t>(std::ceil(duration_s / sim.period_s() - 1e-9));
  for (int64_t n = 0; n < ticks; ++n) {
    joint_state_t state = sim::ToJointState(sim.observation());
    state.seq = n;
    controller.OnJointState(state);
    teleop_cmd_t teleop = teleop::CommandAt(setup.script, sim.time_s() + 1e-9);
    teleop.sender = "script";
    teleop.seq = n + 1;
    teleop.utime = sim::SimMicros(sim.time_s());
    controller.OnTeleop(teleop);
    const joint_cmd_t cmd = controller.Tick(n, teleop.utime, n);
    if (controller.started() &&
        sim.ApplyCommand(sim::FromLcm(cmd)) == sim::CommandResult::kRejected)
      recorder.OnRejectedCommand();
    sim.StepPeriod();
    const gait_status_t status = controller.Status();
    recorder.OnTick(sim, teleop, status);
    if (observer) observer(TickView{n, sim, teleop, status});
  }
  return recorder.Finish(sim);
}

}  // namespace hexapod::sweep
