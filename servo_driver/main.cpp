// hexapod-servo: carries HEXAPOD_JOINT_CMD to 18 DYNAMIXEL servos over a serial port and
// publishes their feedback on HEXAPOD_JOINT_STATE (source = hardware) and their health on
// HEXAPOD_SERVO_STATUS. The logic is ServoDriver (driver.h); this file parses flags, wires
// LCM and the serial port, and paces the loop. See servo_driver/README.md.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>
#include <vector>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/publisher.h"
#include "robot_model/description.h"
#include "servo_driver/calibration.h"
#include "servo_driver/driver.h"
#include "servo_driver/serial_bus.h"
#include "servo_driver/servo_lcm.h"

namespace hexapod::servo {
namespace {

struct Options {
  std::string port;
  int baud = 1000000;
  std::string calibration;
  std::string config;
  std::string lcm_url;
  double rate_hz = 100.0;
  double duration_s = 0;
  std::string timeout_action = "hold";
  std::string fault_action = "hold";
  int64_t reply_margin_us = 4000;
  bool stats = false;
  bool quiet = false;
  DriverConfig driver;
};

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
  app.add_option("--port", o.port, "serial device of the servo bus (e.g. /dev/ttyUSB0, a pty)")
      ->required();
  app.add_option("--baud", o.baud,
                 "bus baud rate: 9600, 57600, 115200, 1000000, 2000000, "
                 "3000000 or 4000000")
      ->capture_default_str()
      ->check([](const std::string& s) {
        try {
          return SupportedBaud(std::stoi(s)) ? std::string() : "unsupported baud rate " + s;
        } catch (const std::exception&) {
          return "not a number: " + s;
        }
      });
  app.add_option("--calibration", o.calibration,
                 "servo calibration TOML (default: $HEXAPOD_SERVO_CALIBRATION or "
                 "servo_driver/config/calibration.toml)");
  app.add_option("--config", o.config,
                 "robot description TOML (default: $HEXAPOD_CONFIG or config/tigerbug.toml)");
  hexapod::bus::AddLcmUrlFlag(app, &o.lcm_url);
  app.add_option("--rate", o.rate_hz, "bus cycles per second; 0 = as fast as the bus allows")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.0, 2000.0));
  app.add_option("--ramp-time", o.driver.ramp_time_s,
                 "s, takeover ramp from the present pose to the commanded one")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.0, 60.0));
  app.add_option("--command-timeout", o.driver.command_timeout_s,
                 "s without a fresh command before the timeout action")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.001, 60.0));
  app.add_option("--timeout-action", o.timeout_action,
                 "on command timeout: hold (keep the last goal, torque on) or torque_off")
      ->capture_default_str()
      ->check(CLI::IsMember({"hold", "torque_off"}));
  app.add_option("--fault-action", o.fault_action,
                 "on a hardware error or a lost servo: report, hold or torque_off (hold and "
                 "torque_off latch until an e-stop is sent and released)")
      ->capture_default_str()
      ->check(CLI::IsMember({"report", "hold", "torque_off"}));
  app.add_option("--max-speed", o.driver.max_speed_rad_s,
                 "rad/s, goal speed limit per joint; 0 = the servo's no-load speed")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.0, 100.0));
  app.add_option("--status-every", o.driver.status_every_n_cycles,
                 "cycles between slow reads (hardware error, watchdog, voltage, temperature) "
                 "and HEXAPOD_SERVO_STATUS messages")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1, 100000));
  app.add_option("--lost-after", o.driver.lost_after_missed,
                 "consecutive missed feedback replies before a servo counts as lost")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1, 100000));
  app.add_option("--watchdog", o.driver.bus_watchdog_20ms,
                 "servo Bus Watchdog time in 20 ms units (0 = not armed): the servos stop by "
                 "themselves when the driver goes quiet this long")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0, 127));
  app.add_option("--return-delay", o.driver.return_delay_2us,
                 "servo Return Delay Time to set, 2 us units (-1 = leave it)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(-1, 254));
  app.add_option("--retry-interval", o.driver.retry_interval_s,
                 "s between attempts to reopen a lost port or reach missing servos")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.01, 60.0));
  bool allow_missing = false;
  app.add_flag("--allow-missing", allow_missing,
               "start without servos that do not answer (default: wait for all 18)");
  app.add_option("--reply-margin-us", o.reply_margin_us,
                 "us added to the computed wire time of every reply timeout")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(int64_t{100}, int64_t{1000000}));
  app.add_option("--duration", o.duration_s, "s, exit after this long (0 = run until signalled)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  app.add_flag("--stats", o.stats, "print the measured cycle cost and rate on exit");
  app.add_flag("--quiet", o.quiet, "do not log events to stderr");
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  o.driver.require_all_servos = !allow_missing;
  o.driver.timeout_action = ParseTimeoutAction(o.timeout_action);
  o.driver.fault_action = ParseFaultAction(o.fault_action);

  const RobotDescription robot =
      LoadRobotDescription(o.config.empty() ? DefaultConfigPath() : o.config);
  const Calibration cal =
      LoadCalibration(o.calibration.empty() ? DefaultCalibrationPath() : o.calibration, robot);

  SerialBus serial(o.port, o.baud);
  BusTiming timing;
  timing.baud = o.baud;
  timing.margin_us = o.reply_margin_us;
  ServoDriver driver(robot, cal, o.driver, serial, timing);

  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(o.lcm_url));
  bus::Inbox<joint_cmd_t> commands(*lcm, channels::kJointCmd, [&](const joint_cmd_t& m) {
    driver.OnCommand(FromLcm(m), bus::MonotonicMicros());
  });
  bus::NumberedPublisher<joint_state_t> states(*lcm, channels::kJointState);
  bus::NumberedPublisher<servo_status_t> statuses(*lcm, channels::kServoStatus);
  bus::InstallStopHandlers();

  const int64_t period_us = o.rate_hz > 0 ? static_cast<int64_t>(1e6 / o.rate_hz) : 0;
  const int64_t start_us = bus::MonotonicMicros();
  bus::Pacer pacer(period_us);
  std::vector<int64_t> cost_us;  // Cycle() + publishing, per running cycle
  int64_t running_since_us = 0, running_until_us = 0;
  std::string latency_note;

  while (!bus::StopRequested()) {
    const int64_t now = bus::MonotonicMicros();
    if (o.duration_s > 0 && now - start_us >= o.duration_s * 1e6) break;
    const int64_t t0 = bus::MonotonicMicros();
    const CycleOutput out = driver.Cycle(t0);
    const int64_t wall = bus::WallTimeMicros();
    // Every cycle, also while the port is lost (then every joint is invalid): silence
    // would look like a dead driver.
    states.Publish(ToJointState(out.feedback, wall));
    if (out.status_due) {
      statuses.Publish(ToServoStatus(driver.status(), o.port, wall, commands.undecodable()));
    }
    const int64_t t1 = bus::MonotonicMicros();
    if (o.stats && driver.status().state != DriverState::kStarting) {
      if (cost_us.empty()) running_since_us = t0;
      cost_us.push_back(t1 - t0);
      running_until_us = t1;
    }
    if (!o.quiet) {
      for (const auto& e : out.events) Log(e);
      if (serial.latency_note() != latency_note) {
        latency_note = serial.latency_note();
        if (!latency_note.empty()) Log("low latency: " + latency_note);
      }
    }
    // Wait for the next cycle, handling commands as they come. Without a port there is
    // nothing to pace against: idle at 100 Hz at most.
    pacer.set_period_us(driver.status().port_open ? period_us : std::max<int64_t>(period_us, 10000));
    pacer.WaitAndHandle(*lcm);
  }

  if (o.stats) {
    const DriverStatus& s = driver.status();
    std::sort(cost_us.begin(), cost_us.end());
    auto pct = [&](double p) {
      return cost_us.empty() ? 0.0
                             : static_cast<double>(cost_us[std::min(
                                   cost_us.size() - 1, static_cast<size_t>(p * cost_us.size()))]);
    };
    double mean = 0;
    for (int64_t c : cost_us) mean += c;
    if (!cost_us.empty()) mean /= cost_us.size();
    const double running_s = (running_until_us - running_since_us) * 1e-6;
    const double average_hz = running_s > 0 ? (cost_us.size() - 1) / running_s : 0.0;
    std::printf(
        "hexapod-servo stats: %lld cycles, %.1f Hz average after start-up, %.1f Hz over the "
        "last second; cycle cost "
        "(Cycle + publish) mean %.0f us, median %.0f us, p99 %.0f us, max %.0f us; "
        "crc %lld, timeouts %lld, malformed %lld, status errors %lld, port errors %lld\n",
        static_cast<long long>(s.cycles), average_hz, s.cycle_rate_hz, mean, pct(0.5), pct(0.99),
        pct(1.0), static_cast<long long>(s.counters.crc_errors),
        static_cast<long long>(s.counters.timeouts), static_cast<long long>(s.counters.malformed),
        static_cast<long long>(s.counters.status_errors),
        static_cast<long long>(s.counters.port_errors));
  }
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
