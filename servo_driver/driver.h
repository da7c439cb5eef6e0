#pragma once

// The servo driver's logic: start-up and bumpless takeover, the command/feedback cycle,
// and the safety rules. Pure: no clock (time is passed in, microseconds on a monotonic
// clock), no LCM (plain structs; servo_lcm.h translates). The bus is a ServoBus.
//
// Cycle (one call of Cycle()):
//   - port closed: try to (re)open it every retry interval; publish nothing valid.
//   - start-up (after open, after e-stop release, after a timeout torque-off, after a
//     watchdog trip or a servo coming back): ping every id (missing ones reported; with
//     require_all_servos the driver waits for them), reboot servos that reported a hardware
//     error, set Return Delay Time, read present positions, goal := present (clamped to the
//     limits), torque on (verified), arm the Bus Watchdog; then hold there until commands
//     come and ramp from there to the commanded pose over ramp_time_s.
//   - running: a Sync Write of goal positions when there is a new command or the ramp /
//     speed limit moved the goal; a Sync Read of present load, velocity and position of
//     every responding servo every cycle; every status_every_n_cycles cycles a Sync Read of
//     Hardware Error Status, Bus Watchdog, input voltage and temperature, and a ping of
//     lost servos.
// Safety:
//   - goals are clamped to the calibrated limits and move at most max_speed_rad_s;
//   - no fresh command for command_timeout_s -> hold the last goal (default) or torque off;
//   - a command with torque_enable = false (e-stop) -> torque off at once, until a command
//     with torque_enable = true arrives, which re-runs start-up (bumpless);
//   - a hardware error (alert bit or Hardware Error Status) or a servo that misses
//     lost_after_missed feedback replies in a row -> reported, then fault_action: report
//     (keep going), hold (stop following commands, keep torque) or torque_off; hold and
//     torque_off latch until an e-stop is sent and released (start-up then reboots the
//     servos that reported hardware errors);
//   - the port lost -> reported, reopened every retry_interval_s, start-up again;
//   - a feedback value is marked valid only when its reply passed every check this cycle.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot_model/description.h"
#include "robot_model/joint_command.h"
#include "servo_driver/bus_client.h"
#include "servo_driver/calibration.h"
#include "servo_driver/servo_bus.h"

namespace hexapod::servo {

enum class TimeoutAction { kHold, kTorqueOff };
enum class FaultAction { kReport, kHold, kTorqueOff };

struct DriverConfig {
  double ramp_time_s = 2.0;         // takeover ramp from the present pose to the command
  double command_timeout_s = 0.25;  // no fresh command for this long -> timeout_action
  TimeoutAction timeout_action = TimeoutAction::kHold;
  FaultAction fault_action = FaultAction::kHold;
  double max_speed_rad_s = 0;      // goal speed limit; 0 = the servo's no-load speed
  int status_every_n_cycles = 10;  // slow reads (errors, voltage, temperature) period
  int lost_after_missed = 5;       // consecutive missed feedback replies -> servo lost
  int bus_watchdog_20ms = 25;      // Bus Watchdog time in 20 ms units, 0 = not armed
  int return_delay_2us = 0;        // Return Delay Time to set (2 us units), -1 = leave
  double retry_interval_s = 0.5;   // reopen the port / ping missing servos this often
  bool require_all_servos = true;  // start-up waits until every id answers
};

/// Parses "hold" / "torque_off" (and "report" for FaultAction); throws std::invalid_argument.
TimeoutAction ParseTimeoutAction(const std::string& text);
FaultAction ParseFaultAction(const std::string& text);

struct JointFeedback {
  int64_t cmd_tick = -1;  // tick of the last command written, -1 when none
  // Bus microseconds from the end of the Sync Write that first applied command cmd_tick to
  // the end of the Sync Read request that sampled these positions; -1 when none.
  int64_t sample_offset_us = -1;
  // The bus clock (ServoBus::NowUs) at the end of that Sync Read request: when the
  // positions were sampled; -1 when none were read.
  int64_t sampled_us = -1;
  std::array<double, kNumJoints> position{};  // radians
  std::array<double, kNumJoints> velocity{};  // rad/s
  std::array<double, kNumJoints> effort{};    // N*m
  std::array<bool, kNumJoints> valid{};       // read and checked this cycle
};

enum class DriverState { kStarting, kRamping, kTracking, kHolding, kTorqueOff, kEstop };
/// The servo_status_t spelling: "starting", "ramping", "tracking", "holding", "torque_off",
/// "estop".
const char* StateName(DriverState state);

struct ServoHealth {
  uint8_t id = 0;
  bool responding = false;  // answered its last feedback read (or ping)
  bool lost = false;        // dropped from the reads after lost_after_missed misses
  double temperature_c = 0;
  double voltage_v = 0;
  double load = 0;         // fraction of stall torque, -1..1
  int hardware_error = 0;  // Hardware Error Status bits
  int bus_watchdog = 0;    // as read: -1 = tripped
  int missed = 0;          // consecutive missed feedback replies
};

struct DriverStatus {
  bool port_open = false;
  bool torque_enabled = false;
  DriverState state = DriverState::kStarting;
  std::array<ServoHealth, kNumJoints> servos{};  // joint order
  BusCounters counters;
  int64_t cycles = 0;
  double cycle_rate_hz = 0;
  int64_t commands_received = 0;
  int64_t commands_rejected = 0;  // non-finite or beyond the description's limits, summed
  int64_t rejected_non_finite = 0;
  int64_t rejected_outside_limits = 0;
  int64_t commands_clamped = 0;  // accepted, some joint clamped to its limits
  bool fault_latched = false;
  std::string last_event;
};

struct CycleOutput {
  JointFeedback feedback;
  bool status_due = false;  // publish the status now (slow-read cycle or something happened)
  std::vector<std::string> events;  // what happened since the last cycle, for the log
};

class ServoDriver {
 public:
  /// `bus` must outlive the driver. `timing` sizes the reply timeouts (its return delay is
  /// updated from what the servos report).
  ServoDriver(const RobotDescription& robot, const Calibration& calibration,
              const DriverConfig& config, ServoBus& bus, const BusTiming& timing);

  /// A command from the controller received at `now_us`. Returns false when rejected
  /// (non-finite position while torque_enable is true); an e-stop is always accepted.
  bool OnCommand(const JointCommand& command, int64_t now_us);

  /// One bus cycle at `now_us` (monotonic, non-decreasing).
  CycleOutput Cycle(int64_t now_us);

  const DriverStatus& status() const { return status_; }
  /// True when the next Cycle() also does the slow reads (every status_every_n_cycles).
  bool NextCycleIsSlow() const { return (status_.cycles + 1) % config_.status_every_n_cycles == 0; }
  const DriverConfig& config() const { return config_; }

 private:
  enum class Phase { kClosed, kStartUp, kRunning };

  void Event(const std::string& text);
  void EnterStartUp(int64_t now_us, const std::string& why);
  bool StartUp(int64_t now_us);
  void Run(int64_t now_us, double dt_s, CycleOutput* out);
  void ReadFeedback(CycleOutput* out);
  void SlowRead(int64_t now_us);
  void HandleAlerts();
  void NoteHardwareError(int joint, int bits);
  void Fault(const std::string& why);
  void TorqueOff(DriverState state, const std::string& why);
  bool WriteGoals(const std::array<double, kNumJoints>& goals);
  std::vector<uint8_t> ActiveIds() const;
  bool Fresh(int64_t now_us) const;

  RobotDescription robot_;
  Calibration cal_;
  DriverConfig config_;
  ServoBus& bus_;
  BusClient client_;
  DriverStatus status_;

  Phase phase_ = Phase::kClosed;
  int64_t next_retry_us_ = 0;
  int64_t last_cycle_us_ = -1;
  int64_t rate_window_start_us_ = -1;
  int64_t rate_window_cycles_ = 0;
  std::string last_open_error_;
  std::vector<std::string> events_;

  // Commands.
  bool have_command_ = false;
  JointCommand command_;
  int64_t command_rx_us_ = 0;
  bool new_command_ = false;
  bool estop_requested_ = false;
  int64_t last_written_tick_ = -1;
  int64_t last_written_tick_us_ = 0;  // bus clock: when last_written_tick_ was first applied

  // Goals and ramp, joint radians.
  std::array<double, kNumJoints> goal_{};
  std::array<double, kNumJoints> ramp_from_{};
  int64_t ramp_start_us_ = 0;
  bool timed_out_ = false;
  bool restart_requested_ = false;
  std::string restart_reason_;
};

}  // namespace hexapod::servo
