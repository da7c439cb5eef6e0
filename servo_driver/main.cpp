// hexapod-servo: carries HEXAPOD_JOINT_CMD to 18 DYNAMIXEL servos over a serial port and
// publishes their feedback on HEXAPOD_JOINT_STATE (source = hardware) and their health on
// HEXAPOD_SERVO_STATUS. The logic is ServoDriver (driver.h); joint commands pass the command
// gate first (bus/command_gate.h: signatures, one controller at a time). This file parses
// flags, wires LCM and the serial port, and paces the loop (cycle_schedule.h: a command
// starts a cycle at once). See servo_driver/README.md.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "bus/bus_auth.h"
#include "bus/channels.h"
#include "bus/command_gate.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/publisher.h"
#include "bus/robot_channels.h"
#include "robot_model/description.h"
#include "servo_driver/calibration.h"
#include "servo_driver/cycle_schedule.h"
#include "servo_driver/cycle_stats.h"
#include "servo_driver/driver.h"
#include "servo_driver/identify_command.h"
#include "servo_driver/serial_bus.h"
#include "servo_driver/servo_lcm.h"
#include "servo_driver/servo_options.h"

namespace hexapod::servo {
namespace {

void Log(const std::string& text) {
  std::fprintf(stderr, "hexapod-servo: %s\n", text.c_str());
  std::fflush(stderr);
}

int Main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "hexapod-servo: drives the 18 DYNAMIXEL servos (Protocol 2.0, XL430-W250 control table)\n"
      "from HEXAPOD_JOINT_CMD and publishes HEXAPOD_JOINT_STATE (source = hardware) and\n"
      "HEXAPOD_SERVO_STATUS. On start it pings every servo, reads where they are, enables\n"
      "torque there and ramps to the commanded pose (bumpless takeover). See\n"
      "servo_driver/README.md for the behaviours behind each flag."};
  AddServoFlags(app, &o);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  FinishOptions(&o);

  const RobotDescription robot =
      LoadRobotDescription(o.config.empty() ? DefaultConfigPath() : o.config);
  const Calibration cal =
      LoadCalibration(o.calibration.empty() ? DefaultCalibrationPath() : o.calibration, robot);
  if (!o.identify.empty()) return RunIdentifyCommand(o, robot, cal);
  const bus::RobotChannels ch(o.bus.robot);
  bus::CommandGate gate(bus::ResolveAuth(o.bus).key, std::llround(o.bus.takeover_s * 1e6),
                        ch(channels::kJointCmd));

  SerialBus serial(o.port, o.baud);
  BusTiming timing;
  timing.baud = o.baud;
  timing.margin_us = o.reply_margin_us;
  ServoDriver driver(robot, cal, o.driver, serial, timing);

  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(o.bus.lcm_url));
  const int64_t period_us = o.rate_hz > 0 ? static_cast<int64_t>(1e6 / o.rate_hz) : 0;
  CycleSchedule schedule(period_us);
  bus::Inbox<joint_cmd_t> commands(
      *lcm, ch(channels::kJointCmd),
      [&](const joint_cmd_t& m) {
        const int64_t now = bus::MonotonicMicros();
        if (gate.Admit(m, bus::WallTimeMicros(), now) && driver.OnCommand(FromLcm(m), now)) {
          schedule.OnCommand(now);
        }
      },
      [&](bus::DecodeStatus s) {
        gate.CountReject(std::string("undecodable_") + bus::DecodeStatusName(s));
      });
  bus::NumberedPublisher<joint_state_t> states(*lcm, ch(channels::kJointState));
  bus::NumberedPublisher<servo_status_t> statuses(*lcm, ch(channels::kServoStatus));
  bus::InstallStopHandlers();

  const int64_t start_us = bus::MonotonicMicros();
  CycleStats stats;
  std::string latency_note;
  int64_t holder = 0;

  while (!bus::StopRequested()) {
    const int64_t now = bus::MonotonicMicros();
    if (o.duration_s > 0 && now - start_us >= o.duration_s * 1e6) break;
    const bool slow = driver.NextCycleIsSlow();
    const int64_t t0 = bus::MonotonicMicros();
    const CycleOutput out = driver.Cycle(t0);
    const int64_t wall = bus::WallTimeMicros();
    // Stamped with the wall time of the sampling (on the bus clock), not of the publishing,
    // which comes after the slow reads on some cycles; the bus clock's sample time is a
    // model of the wire, so when it is still ahead, the publishing's. Every cycle, also
    // while the port is lost (then every joint is invalid): silence would look like a dead
    // driver.
    const int64_t sampled_wall =
        out.feedback.sampled_us < 0
            ? wall
            : wall - std::max<int64_t>(serial.NowUs() - out.feedback.sampled_us, 0);
    states.Publish(ToJointState(out.feedback, sampled_wall));
    if (out.status_due) statuses.Publish(ToServoStatus(driver.status(), o.port, wall, gate));
    if (o.stats && driver.status().state != DriverState::kStarting) {
      stats.Add(t0, bus::MonotonicMicros());
    }
    if (!o.quiet) {
      for (const auto& e : out.events) Log(e);
      if (gate.holder() != holder) {
        holder = gate.holder();
        char text[96];
        std::snprintf(text, sizeof text, "following controller %llx",
                      static_cast<unsigned long long>(holder));
        Log(text);
      }
      if (serial.latency_note() != latency_note) {
        latency_note = serial.latency_note();
        if (!latency_note.empty()) Log("low latency: " + latency_note);
      }
    }
    schedule.OnCycle(t0, bus::MonotonicMicros(), slow);
    // Wait for the next cycle, handling messages as they come; an accepted command starts it
    // at once (cycle_schedule.h). Without a port there is nothing to pace against: idle at
    // 100 Hz at most.
    if (driver.status().port_open) {
      const bool next_slow = driver.NextCycleIsSlow();
      bus::HandleUntil(*lcm, schedule.NextDue(next_slow),
                       [&] { return schedule.NextDue(next_slow) <= bus::MonotonicMicros(); });
    } else {
      bus::HandleUntil(*lcm, std::max(schedule.NextDue(false), t0 + 10000));
    }
  }
  if (o.stats) std::fputs(stats.Line(driver.status()).c_str(), stdout);
  return 0;
}

}  // namespace
}  // namespace hexapod::servo

int main(int argc, char** argv) {
  try {
    return hexapod::servo::Main(argc, argv);
  } catch (const hexapod::ConfigError& e) {
    std::fprintf(stderr, "hexapod-servo: configuration error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-servo: error: %s\n", e.what());
    return 1;
  }
}
