#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "bus/lcm_shell.h"
#include "teleop/keyboard.h"  // DescribeCommand
#include "teleop/publish_schedule.h"
#include "teleop/runners.h"
#include "teleop/sdl_gamepad.h"
#include "teleop/virtual_gamepad_script.h"

namespace hexapod::teleop {

int RunGamepad(RunContext& ctx, const std::string& device, const std::string& controller_db,
               const std::string& virtual_file) {
  std::optional<VirtualGamepadScript> vscript;
  if (!virtual_file.empty()) vscript = LoadVirtualGamepadScript(virtual_file);
  DeviceSelector selector = device.empty() ? DeviceSelector{} : DeviceSelector::Parse(device);
  selector.virtual_only = vscript.has_value();
  SdlGamepads pads(selector, controller_db, ctx.log);
  if (pads.mappings_added() > 0)
    ctx.log("added " + std::to_string(pads.mappings_added()) + " controller mappings from " +
            controller_db);
  std::unique_ptr<VirtualGamepad> feeder;
  if (vscript) feeder = std::make_unique<VirtualGamepad>(*vscript);
  if (!feeder && !pads.connected()) {
    ctx.log("no gamepad found (looking for " + selector.Describe() + "); SDL sees:\n  " +
            pads.ListDevices() +
            "  waiting for one to be plugged in; meanwhile publishing neutral commands with "
            "connected=false. No gamepad? Use --keyboard or --script FILE.");
  }

  WallClock clock(ctx.stop);
  MapperState state = InitialMapperState(ctx.limits);
  PublishSchedule schedule(ctx.period_s, ctx.min_interval_s);
  teleop_cmd_t last_cmd{};
  gamepad_t last_raw{};
  bool published_any = false;
  double last_map_s = 0;
  while (!ctx.stop()) {
    const bool plugged_or_unplugged = pads.Pump();
    const GamepadState pad = pads.Read();
    if (!published_any) clock.Start();  // time zero = the first message (teleop_clock.h)
    const double t = clock.Now();
    state = MapGamepad(ctx.mapping, state, pad, t - last_map_s);
    last_map_s = t;
    const gamepad_t raw = ToGamepadMessage(pad, pads.device_name());
    bool changed =
        !published_any || !SameContent(state.command, last_cmd) || !SameRaw(raw, last_raw);
    // An unplugged pad (neutral: the robot must stop) and a new e-stop skip the --max-rate cap.
    const bool urgent =
        plugged_or_unplugged || (state.command.mode_request == teleop_cmd_t::MODE_ESTOP &&
                                 last_cmd.mode_request != teleop_cmd_t::MODE_ESTOP);
    if (urgent || schedule.Due(t, changed)) {
      const int64_t utime = bus::WallTimeMicros();
      ctx.pub->Gamepad(raw, utime);
      ctx.pub->Teleop(state.command, utime);
      schedule.Published(t);
      if (!ctx.quiet && published_any && !SameContent(state.command, last_cmd) &&
          state.command.mode_request != last_cmd.mode_request)
        ctx.log("mode request: " + DescribeCommand(state.command));
      last_cmd = state.command;
      last_raw = raw;
      published_any = true;
      changed = false;
    }
    // The virtual pad's events are applied after publishing, so the first message goes out
    // at clock zero (before attaching takes its few ms) and script time = message time.
    if (feeder) {
      if (feeder->Ended(t)) break;
      const double now = clock.Now();
      if (feeder->NextEventTime() <= now) {
        feeder->AdvanceTo(now);
        continue;  // read and publish what it changed at once
      }
    }
    double wake = schedule.NextDue(changed);
    if (feeder)
      wake =
          std::min({wake, feeder->NextEventTime(),
                    vscript->has_end ? vscript->end_s : std::numeric_limits<double>::infinity()});
    const double wait_s = wake - clock.Now();
    pads.Wait(wait_s <= 0 ? 0 : std::min(100, static_cast<int>(std::ceil(wait_s * 1000))));
  }
  PublishGoodbye(ctx, state.command);
  return 0;
}

}  // namespace hexapod::teleop
