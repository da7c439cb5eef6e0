#pragma once

// Runs the Controller over a command script with no bus: the core of hexapod-gait-offline,
// also used by tests. Script time t maps to tick round(t * rate); one teleop message per
// tick (sender "script", seq = tick + 1), the command in force at that tick's time.

#include <functional>

#include "gait_controller/controller_lcm.h"
#include "teleop/command_script.h"

namespace hexapod::gait {

struct ScriptRunOptions {
  bool start_standing = false;  // start from a measured home pose instead of the rest pose
};

/// Calls `on_tick(tick, command, status)` after every tick, from tick 0 to the script's end.
/// Returns the number of ticks run.
int64_t RunScript(
    const teleop::CommandScript& script, ControllerLcm& controller, const ScriptRunOptions& options,
    const std::function<void(int64_t, const joint_cmd_t&, const gait_status_t&)>& on_tick);

}  // namespace hexapod::gait
