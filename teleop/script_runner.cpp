#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "teleop/runners.h"
#include "teleop/script_player.h"

namespace hexapod::teleop {

int RunScript(RunContext& ctx, const CommandScript& script, TeleopClock& clock) {
  ScriptPlayer player(script, ctx.period_s);
  if (!clock.Start()) return 0;  // script time zero = the first message
  double next_report_s = ctx.report_period_s > 0 ? 0 : std::numeric_limits<double>::infinity();
  while (!player.done()) {
    const double t = clock.Now();
    for (const teleop_cmd_t& cmd : player.Advance(t)) ctx.pub->Teleop(cmd, clock.Utime());
    if (t >= next_report_s) {  // for scripts that wait on the run (viewer/make_pictures.sh)
      std::printf("t=%.3f\n", t);
      std::fflush(stdout);
      next_report_s +=
          ctx.report_period_s * (1 + std::floor((t - next_report_s) / ctx.report_period_s));
    }
    if (player.done() || !clock.WaitUntil(std::min(player.NextWake(t), next_report_s))) break;
  }
  return 0;
}

}  // namespace hexapod::teleop
