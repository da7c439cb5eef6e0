#pragma once

// The channel names of one robot, so that several robots share a LAN without seeing each
// other's messages: the default robot ("") uses the bare names of channels.h (old logs,
// lcm-spy and the docs stay right); robot "a" uses "a/HEXAPOD_TELEOP" and so on. Every
// subscription is to one robot's names, so a process never handles another robot's
// messages, whatever multicast group or port they travel on (LCM 1.3.1's receive socket binds
// INADDR_ANY: another group on the same port reaches it). Pure.

#include <stdexcept>
#include <string>

#include "bus/channels.h"

namespace hexapod::bus {

/// A robot name: 1 to 32 of [a-z0-9_-], or "" for the default robot.
inline bool IsValidRobotName(const std::string& name) {
  if (name.size() > 32) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  }
  return true;
}

class RobotChannels {
 public:
  /// Throws std::invalid_argument for a name that is not valid.
  explicit RobotChannels(std::string robot = "") : robot_(std::move(robot)) {
    if (!IsValidRobotName(robot_)) {
      throw std::invalid_argument("robot name '" + robot_ +
                                  "': 1 to 32 of a-z, 0-9, '_' and '-' (or none)");
    }
    prefix_ = robot_.empty() ? "" : robot_ + "/";
  }
  /// This robot's name of channel `base` (one of channels.h).
  std::string operator()(const std::string& base) const { return prefix_ + base; }
  /// A regular expression matching every channel of this robot (for the logger).
  std::string AllPattern() const { return prefix_ + channels::kAllPattern; }
  /// The base name of `channel` when it is one of this robot's, else "".
  std::string BaseOf(const std::string& channel) const {
    if (channel.compare(0, prefix_.size(), prefix_) != 0) return "";
    const std::string base = channel.substr(prefix_.size());
    return base.find('/') == std::string::npos ? base : "";
  }
  const std::string& robot() const { return robot_; }

 private:
  std::string robot_;
  std::string prefix_;
};

}  // namespace hexapod::bus
