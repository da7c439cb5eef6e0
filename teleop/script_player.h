#pragma once

// Plays a command script: which commands to publish at each script time. Every step is
// published once when its time comes (none skipped, even when two fall between two
// wake-ups), the step in force is repeated at the fixed rate (the controller's deadman
// heartbeat), and a step at the end time itself is still sent. Pure: times are arguments, in
// seconds from the first message; the runner (teleop/runners.h) owns the clock.

#include <vector>

#include "hexapod/teleop_cmd_t.hpp"
#include "teleop/command_script.h"
#include "teleop/publish_schedule.h"

namespace hexapod::teleop {

class ScriptPlayer {
 public:
  ScriptPlayer(const CommandScript& script, double period_s);

  /// The commands to publish at script time t_s, in order; empty when none is due. The first
  /// call publishes the command in force (neutral before the first step).
  std::vector<teleop_cmd_t> Advance(double t_s);
  /// True once the script's end has passed (Advance then returns nothing).
  bool done() const { return done_; }
  /// The earliest script time after t_s at which Advance may have something to publish.
  double NextWake(double t_s) const;

 private:
  teleop_cmd_t CommandOf(int step) const;
  int StepIndexAt(double t_s) const;  // the step in force at t_s, -1 before the first

  const CommandScript& script_;
  PublishSchedule schedule_;
  int last_ = -1;  // the step published last
  bool first_ = true;
  bool done_ = false;
};

}  // namespace hexapod::teleop
