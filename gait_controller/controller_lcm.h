#pragma once

// Translation between the controller core's structs (controller_io.h) and the bus messages,
// field by field (Drake keeps LCM out of its controllers the same way): no socket, no clock.
// Also the controller's settings as published on HEXAPOD_GAIT_CONFIG.

#include <string>

#include "gait_controller/controller.h"
#include "gait_controller/controller_config.h"
#include "gait_controller/controller_io.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"

namespace hexapod::gait {

TeleopInput FromLcm(const teleop_cmd_t& m);
JointMeasurement FromLcm(const joint_state_t& m);
ImuMeasurement FromLcm(const imu_t& m);
joint_cmd_t ToLcm(const JointTargets& t);
gait_status_t ToLcm(const ControllerStatus& s);

/// The controller as the bus sees it: messages in, messages out, through the translators
/// above. What the process, the offline runner, replay and the in-process tests drive.
class ControllerLcm {
 public:
  ControllerLcm(const RobotDescription& robot, const ControllerConfig& config)
      : core_(robot, config) {}
  void OnTeleop(const teleop_cmd_t& m) { core_.OnTeleop(FromLcm(m)); }
  void OnJointState(const joint_state_t& m) { core_.OnJointState(FromLcm(m)); }
  void OnImu(const imu_t& m) { core_.OnImu(FromLcm(m)); }
  void CountReject(const std::string& reason) { core_.CountReject(reason); }
  void OnJointCommandHeard(const joint_cmd_t& m) { core_.OnJointCommandHeard(m.controller_id); }
  joint_cmd_t Tick(int64_t tick, int64_t utime, int64_t state_tick = -1) {
    return ToLcm(core_.Tick(tick, utime, state_tick));
  }
  gait_status_t Status() const { return ToLcm(core_.Status()); }

  const Controller& controller() const { return core_; }
  bool started() const { return core_.started(); }
  const ControllerConfig& config() const { return core_.config(); }
  int64_t reject_total() const { return core_.reject_total(); }

 private:
  Controller core_;
};

/// The settings as published on HEXAPOD_GAIT_CONFIG (utime, tick, description fields and
/// lockstep are the caller's to fill).
gait_config_t ConfigMessage(const ControllerConfig& config);
/// The settings a HEXAPOD_GAIT_CONFIG message names, applied over *config (the rest, e.g. the
/// gait and rate limits, comes from the description). *config must have been built for the
/// message's control rate (FromDescription with gait.control_rate_hz set to it). Returns
/// false, leaving *config as it was, and says why when a value is out of range or the rate
/// differs.
bool ApplyConfigMessage(const gait_config_t& msg, ControllerConfig* config, std::string* why);

}  // namespace hexapod::gait
