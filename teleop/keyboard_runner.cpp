#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <string>

#include "bus/channels.h"
#include "bus/gait_activity.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "teleop/keyboard.h"
#include "teleop/publish_schedule.h"
#include "teleop/runners.h"

namespace hexapod::teleop {

namespace {

// Raw terminal: no line buffering, no echo, Ctrl-C as a key; output processing kept.
class RawTerminal {
 public:
  explicit RawTerminal(int fd) : fd_(fd) {
    if (!isatty(fd_) || tcgetattr(fd_, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~(ICANON | ECHO | ISIG | IEXTEN);
    raw.c_iflag &= ~(IXON | ICRNL);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = tcsetattr(fd_, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) tcsetattr(fd_, TCSANOW, &saved_);
  }
  bool active() const { return active_; }

 private:
  int fd_;
  termios saved_{};
  bool active_ = false;
};

}  // namespace

int RunKeyboard(RunContext& ctx) {
  RawTerminal terminal(STDIN_FILENO);
  if (!terminal.active())
    ctx.log("stdin is not a terminal: reading keys from it as they come (no raw mode)");
  std::cerr << "hexapod-teleop keyboard mode, publishing on " << ctx.pub->teleop_channel()
            << "\r\n";
  std::string help = KeyboardHelp();
  for (size_t p = 0; (p = help.find('\n', p)) != std::string::npos; p += 2)
    help.replace(p, 1, "\r\n");
  std::cerr << help << std::flush;

  WallClock clock(ctx.stop);
  clock.Start();
  KeyboardState state = InitialKeyboardState(ctx.limits);
  PublishSchedule schedule(ctx.period_s, ctx.min_interval_s);
  teleop_cmd_t last_cmd{};
  bool published_any = false;
  double last_s = 0;
  std::string last_status;
  // The controller's state, shown after the command (the robot's answer to the keys).
  std::string robot = "robot: no controller status yet";
  bus::Inbox<gait_status_t> statuses(*ctx.lcm, ctx.gait_status_channel,
                                     [&](const gait_status_t& s) {
                                       robot = "robot: " + bus::GaitActivity(s);
                                       if (!s.reason.empty()) robot += " (" + s.reason + ")";
                                     });
  while (!ctx.stop() && !state.quit) {
    const double t = clock.Now();
    AdvanceKeyboard(ctx.mapping, t - last_s, &state);
    last_s = t;
    bool changed = !published_any || !SameContent(state.command, last_cmd);
    if (schedule.Due(t, changed)) {
      ctx.pub->Teleop(state.command, bus::WallTimeMicros());
      schedule.Published(t);
      last_cmd = state.command;
      published_any = true;
      changed = false;
    }
    const std::string status = DescribeCommand(state.command) + "  | " + robot;
    if (status != last_status) {
      std::cerr << "\r\033[K" << status << std::flush;
      last_status = status;
    }
    const double wait_s = schedule.NextDue(changed) - clock.Now();
    pollfd fds[2] = {{STDIN_FILENO, POLLIN, 0}, {ctx.lcm->getFileno(), POLLIN, 0}};
    const int ready = poll(fds, 2, wait_s <= 0 ? 0 : static_cast<int>(std::ceil(wait_s * 1000)));
    if (ready > 0 && (fds[1].revents & POLLIN)) ctx.lcm->handleTimeout(0);
    const pollfd& pfd = fds[0];
    if (ready <= 0 || !(pfd.revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL))) continue;
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL) && !(pfd.revents & POLLIN)) break;
    unsigned char buf[64];
    const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
    if (n == 0) break;  // end of input (terminal closed): stop the robot and leave
    for (ssize_t i = 0; i < n; ++i) {
      switch (ApplyKey(ctx.mapping, buf[i], &state)) {
        case KeyResult::kHelp:
          std::cerr << "\r\n" << help << std::flush;
          last_status.clear();
          break;
        case KeyResult::kIgnored:
          if (state.estop_latched) {
            std::cerr << "\r\033[KE-STOP latched: motion keys ignored, R resets\r\n";
            last_status.clear();
          }
          break;
        case KeyResult::kUnknown:
          std::cerr << "\r\033[Kunknown key " << static_cast<int>(buf[i]) << " ('?' for help)\r\n";
          last_status.clear();
          break;
        default:
          break;
      }
    }
  }
  std::cerr << "\r\n" << std::flush;
  PublishGoodbye(ctx, state.command);
  return 0;
}

}  // namespace hexapod::teleop
