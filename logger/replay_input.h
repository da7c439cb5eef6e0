#pragma once

// Replay's view of a log: every event, owned, in log order, and the messages replay uses,
// decoded once (read, the first step of replay). Pure.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bus/robot_channels.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/gait_status_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "logger/log_event.h"

namespace hexapod::logger {

/// An event that owns its bytes.
struct LoggedEvent {
  int64_t log_utime = 0;
  std::string channel;
  std::vector<uint8_t> data;
};

/// A decoded message and the index of its event in the log.
template <class T>
struct Indexed {
  size_t index;
  T msg;
};

/// What replay needs of a logged gait status: which tick it was and when.
struct StatusStamp {
  int64_t tick = 0;
  int64_t utime = 0;
};

struct ReplayInput {
  std::vector<Indexed<teleop_cmd_t>> teleops;
  std::vector<Indexed<joint_state_t>> states;
  std::vector<Indexed<imu_t>> imus;
  std::vector<Indexed<joint_cmd_t>> cmds;
  std::vector<Indexed<StatusStamp>> statuses;  // the decodable ones
  std::optional<gait_config_t> gait_config;    // the first decodable HEXAPOD_GAIT_CONFIG
  std::vector<size_t> undecodable_cmds;        // events on HEXAPOD_JOINT_CMD that do not decode
  int64_t other_controller_cmds = 0;           // commands of another controller than the one
                                               // replayed (IndexLog)
};

/// Decodes the events replay uses, of one controller: the first to publish a status, else the
/// first to command. Undecodable teleop, state and status events are left out
/// (the controller's shell counted them as rejects); undecodable joint commands are listed.
/// `ch`: the robot whose channels to use (bus/robot_channels.h; the default robot's bare names).
ReplayInput IndexLog(const std::vector<LoggedEvent>& events,
                     const bus::RobotChannels& ch = bus::RobotChannels());

}  // namespace hexapod::logger
