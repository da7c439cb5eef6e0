#include "servo_driver/servo_options.h"

#include <cstdlib>
#include <string>

#include "servo_driver/serial_bus.h"

namespace hexapod::servo {

void AddServoFlags(CLI::App& app, Options* o) {
  app.add_option("--port", o->port, "serial device of the servo bus (e.g. /dev/ttyUSB0, a pty)")
      ->required();
  app.add_option("--baud", o->baud,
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
  app.add_option("--calibration", o->calibration,
                 "servo calibration TOML (default: $HEXAPOD_SERVO_CALIBRATION or "
                 "servo_driver/config/calibration.toml)");
  app.add_option("--config", o->config,
                 "robot description TOML (default: $HEXAPOD_CONFIG or config/tigerbug.toml)");
  bus::AddBusFlags(app, &o->bus);
  bus::AddAuthFlags(app, &o->bus);
  bus::AddTakeoverFlag(app, &o->bus);
  app.add_option("--rate", o->rate_hz,
                 "timed bus cycles per second between commands (an accepted command starts a "
                 "cycle as soon as the bus is free); 0 = back to back, as fast as the bus "
                 "allows; else 1 to 2000")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.0, 2000.0))
      ->check(
          [](const std::string& s) {
            const double hz = std::strtod(s.c_str(), nullptr);  // FiniteRange checked it
            return hz == 0 || hz >= 1 ? std::string() : std::string("0, or at least 1 Hz");
          },
          "0 or 1..2000");
  app.add_option("--ramp-time", o->driver.ramp_time_s,
                 "s, takeover ramp from the present pose to the commanded one")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.0, 60.0));
  app.add_option("--command-timeout", o->driver.command_timeout_s,
                 "s without a fresh command before the timeout action")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.001, 60.0));
  app.add_option("--timeout-action", o->timeout_action,
                 "on command timeout: hold (keep the last goal, torque on) or torque_off")
      ->capture_default_str()
      ->check(CLI::IsMember({"hold", "torque_off"}));
  app.add_option("--fault-action", o->fault_action,
                 "on a hardware error or a lost servo: report, hold or torque_off (hold and "
                 "torque_off latch until an e-stop is sent and released)")
      ->capture_default_str()
      ->check(CLI::IsMember({"report", "hold", "torque_off"}));
  app.add_option("--max-speed", o->driver.max_speed_rad_s,
                 "rad/s, goal speed limit per joint; 0 = the servo's no-load speed")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.0, 100.0));
  app.add_option("--status-every", o->driver.status_every_n_cycles,
                 "cycles between slow reads (hardware error, watchdog, voltage, temperature) "
                 "and HEXAPOD_SERVO_STATUS messages")
      ->capture_default_str()
      ->check(bus::FiniteRange(1, 100000));
  app.add_option("--lost-after", o->driver.lost_after_missed,
                 "consecutive missed feedback replies before a servo counts as lost")
      ->capture_default_str()
      ->check(bus::FiniteRange(1, 100000));
  app.add_option("--watchdog", o->driver.bus_watchdog_20ms,
                 "servo Bus Watchdog time in 20 ms units (0 = not armed): the servos stop by "
                 "themselves when the driver goes quiet this long")
      ->capture_default_str()
      ->check(bus::FiniteRange(0, 127));
  app.add_option("--return-delay", o->driver.return_delay_2us,
                 "servo Return Delay Time to set, 2 us units (-1 = leave it)")
      ->capture_default_str()
      ->check(bus::FiniteRange(-1, 254));
  app.add_option("--retry-interval", o->driver.retry_interval_s,
                 "s between attempts to reopen a lost port or reach missing servos")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.01, 60.0));
  app.add_flag("--allow-missing", o->allow_missing,
               "start without servos that do not answer (default: wait for all 18)");
  app.add_option("--reply-margin-us", o->reply_margin_us,
                 "us added to the computed wire time of every reply timeout")
      ->capture_default_str()
      ->check(bus::FiniteRange(int64_t{100}, int64_t{1000000}));
  app.add_option("--duration", o->duration_s, "s, exit after this long (0 = run until signalled)")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.0, 1e9));
  app.add_flag("--stats", o->stats, "print the measured cycle cost and rate on exit");
  app.add_flag("--quiet", o->quiet, "do not log events to stderr");
  app.add_option("--identify", o->identify,
                 "identify the servo model of these joints and exit: servo ids or names, "
                 "e.g. 1,2,5 or leg1.hip,leg1_knee (each moves alone, unloaded, by up to "
                 "--identify-step from where it stands; see README.md)");
  app.add_option("--identify-out", o->identify_out,
                 "write --identify's TOML [servo] fragment here (default: stdout)");
  app.add_option("--identify-step", o->plan.large_step_rad,
                 "rad, --identify's large step (the loop must saturate on it: no-load speed)")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.05, 1.5));
  app.add_option("--identify-small-step", o->plan.small_step_rad,
                 "rad, --identify's small steps (P gain) and reversal")
      ->capture_default_str()
      ->check(bus::FiniteRange(0.005, 0.2));
}

void FinishOptions(Options* o) {
  o->driver.require_all_servos = !o->allow_missing;
  o->driver.timeout_action = ParseTimeoutAction(o->timeout_action);
  o->driver.fault_action = ParseFaultAction(o->fault_action);
}

}  // namespace hexapod::servo
