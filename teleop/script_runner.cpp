#include "teleop/script_player.h"
#include "teleop/runners.h"

namespace hexapod::teleop {

int RunScript(RunContext& ctx, const CommandScript& script, TeleopClock& clock) {
  ScriptPlayer player(script, ctx.period_s);
  if (!clock.Start()) return 0;  // script time zero = the first message
  while (!player.done()) {
    const double t = clock.Now();
    for (const teleop_cmd_t& cmd : player.Advance(t)) ctx.pub->Teleop(cmd, clock.Utime());
    if (player.done() || !clock.WaitUntil(player.NextWake(t))) break;
  }
  return 0;
}

}  // namespace hexapod::teleop
