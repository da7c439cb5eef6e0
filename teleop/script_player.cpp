#include "teleop/script_player.h"

#include <algorithm>

namespace hexapod::teleop {

ScriptPlayer::ScriptPlayer(const CommandScript& script, double period_s)
    : script_(script), schedule_(period_s, 0) {}

teleop_cmd_t ScriptPlayer::CommandOf(int step) const {
  return step < 0 ? NeutralCommand() : script_.steps[static_cast<size_t>(step)].command;
}

int ScriptPlayer::StepIndexAt(double t_s) const {
  int index = -1;
  for (size_t i = 0; i < script_.steps.size() && script_.steps[i].t_s <= t_s; ++i)
    index = static_cast<int>(i);
  return index;
}

std::vector<teleop_cmd_t> ScriptPlayer::Advance(double t_s) {
  std::vector<teleop_cmd_t> out;
  if (done_) return out;
  const int index = StepIndexAt(std::min(t_s, script_.end_s));
  const bool ended = t_s >= script_.end_s && !first_;
  if (first_ || (index == last_ && !ended)) {
    if (!first_ && !schedule_.Due(t_s, false)) return out;
    out.push_back(CommandOf(index));  // the step in force, again at the fixed rate
  } else {
    for (int i = last_ + 1; i <= index; ++i) out.push_back(CommandOf(i));
  }
  if (!out.empty()) schedule_.Published(t_s);
  last_ = index;
  first_ = false;
  done_ = ended;
  return out;
}

double ScriptPlayer::NextWake(double t_s) const {
  return std::min({schedule_.NextDue(false), NextStepTime(script_, t_s), script_.end_s});
}

}  // namespace hexapod::teleop
