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
                    gait_config = ch(channels::kGaitConfig);
  gait_status_t status;  // decoded into again and again: its strings and arrays are reused
  for (size_t index = 0; index < events.size(); ++index) {
    const LoggedEvent& e = events[index];
    if (e.channel == teleop) {
      teleop_cmd_t m;
      if (Decode(e, &m)) in.teleops.push_back({index, std::move(m)});
    } else if (e.channel == joint_state) {
      joint_state_t m;
      if (Decode(e, &m)) in.states.push_back({index, m});
    } else if (e.channel == gait_status) {
      if (Decode(e, &status)) in.statuses.push_back({index, {status.tick, status.utime}});
    } else if (e.channel == joint_cmd) {
      joint_cmd_t m;
      if (Decode(e, &m)) {
        // One controller's run: the first controller's commands (another controller on the
        // same bus, e.g. one started by mistake, is not replayed).
        if (!in.cmds.empty() && m.controller_id != in.cmds.front().msg.controller_id) {
          ++in.other_controller_cmds;
          continue;
        }
        in.cmds.push_back({index, std::move(m)});
      } else {
        in.undecodable_cmds.push_back(index);
      }
    } else if (e.channel == gait_config && !in.gait_config) {
      gait_config_t m;
      if (Decode(e, &m)) in.gait_config = std::move(m);
    }
  }
  return in;
}

}  // namespace hexapod::logger
