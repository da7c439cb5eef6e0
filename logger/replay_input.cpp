#include "logger/replay_input.h"

#include "bus/channels.h"
#include "bus/decode.h"

namespace hexapod::logger {
namespace {

template <class T>
bool Decode(const LoggedEvent& ev, T* msg) {
  return bus::DecodeMessage(ev.data.data(), static_cast<int64_t>(ev.data.size()), msg) ==
         bus::DecodeStatus::kOk;
}

}  // namespace

ReplayInput IndexLog(const std::vector<LoggedEvent>& events, const bus::RobotChannels& ch) {
  ReplayInput in;
  const std::string teleop = ch(channels::kTeleop), joint_state = ch(channels::kJointState),
                    gait_status = ch(channels::kGaitStatus), joint_cmd = ch(channels::kJointCmd),
                    gait_config = ch(channels::kGaitConfig), imu = ch(channels::kImu);
  // One controller's run is replayed: the one whose status comes first (a controller publishes
  // one every tick; a program that only sends joint commands, such as hexapod-pose-cmd or a
  // played-back log, publishes none), else the first to command. The commands and statuses
  // of any other are left out and counted.
  std::vector<Indexed<joint_cmd_t>> cmds;
  std::vector<std::pair<int64_t, Indexed<StatusStamp>>> statuses;  // with their controller id
  int64_t replayed_id = 0;
  gait_status_t status;  // decoded into again and again: its strings and arrays are reused
  for (size_t index = 0; index < events.size(); ++index) {
    const LoggedEvent& e = events[index];
    if (e.channel == teleop) {
      teleop_cmd_t m;
      if (Decode(e, &m)) in.teleops.push_back({index, std::move(m)});
    } else if (e.channel == joint_state) {
      joint_state_t m;
      if (Decode(e, &m)) in.states.push_back({index, m});
    } else if (e.channel == imu) {
      imu_t m;
      if (Decode(e, &m)) in.imus.push_back({index, m});
    } else if (e.channel == gait_status) {
      if (Decode(e, &status)) {
        if (replayed_id == 0) replayed_id = status.controller_id;
        statuses.push_back({status.controller_id, {index, {status.tick, status.utime}}});
      }
    } else if (e.channel == joint_cmd) {
      joint_cmd_t m;
      if (Decode(e, &m)) {
        cmds.push_back({index, std::move(m)});
      } else {
        in.undecodable_cmds.push_back(index);
      }
    } else if (e.channel == gait_config && !in.gait_config) {
      gait_config_t m;
      if (Decode(e, &m)) in.gait_config = std::move(m);
    }
  }
  if (replayed_id == 0 && !cmds.empty()) replayed_id = cmds.front().msg.controller_id;
  for (auto& c : cmds) {
    if (c.msg.controller_id == replayed_id) {
      in.cmds.push_back(std::move(c));
    } else {
      ++in.other_controller_cmds;
    }
  }
  for (auto& [id, stamp] : statuses) {
    // Statuses of old logs carry no id (0): all of them are the one controller's.
    if (id == replayed_id || id == 0) in.statuses.push_back(stamp);
  }
  return in;
}

}  // namespace hexapod::logger
