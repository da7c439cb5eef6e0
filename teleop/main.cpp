// hexapod-teleop: drives the robot from a gamepad (SDL2 GameController), the terminal
// keyboard, a timed command script, or a virtual gamepad fed from a file. Publishes
// HEXAPOD_TELEOP (teleop_cmd_t) and, for gamepads, HEXAPOD_GAMEPAD (gamepad_t) at a fixed
// rate and at once on change. The logic is in mapping.h / keyboard.h / publish_schedule.h;
// this file parses flags, wires LCM and SDL, and loops.

#include <poll.h>
#include <sched.h>
#include <termios.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "bus/flags.h"
#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "hexapod/gamepad_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "robot_model/description.h"
#include "teleop/command_script.h"
#include "teleop/keyboard.h"
#include "teleop/mapping.h"
#include "teleop/publish_schedule.h"
#include "teleop/sdl_gamepad.h"
#include "teleop/sim_clock.h"
#include "teleop/virtual_gamepad_script.h"

namespace hexapod::teleop {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::atomic<bool> g_hangup{false};
void OnHangup(int) { g_hangup.store(true); }
bool Stop() { return bus::StopRequested() || g_hangup.load(); }

void Log(const std::string& s) { std::cerr << "hexapod-teleop: " << s << "\n" << std::flush; }

std::string DefaultSender() {
  char host[256] = "host";
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  return "teleop-" + std::string(host) + "-" + std::to_string(getpid());
}

// Seconds on the monotonic clock since the loop's time zero. The loops restart it just before
// their first message, so that script time and the publisher's utime agree from the first
// message on (a process delayed between start-up and its first message shifts nothing).
class Clock {
 public:
  Clock() : t0_(bus::MonotonicMicros()) {}
  void Restart() { t0_ = bus::MonotonicMicros(); }
  double Now() const { return (bus::MonotonicMicros() - t0_) / 1e6; }
  // Sleeps until Now() >= t_s (absolute, so sleeps do not accumulate error).
  void SleepUntil(double t_s) const {
    const int64_t target_us = t0_ + static_cast<int64_t>(std::ceil(t_s * 1e6));
    timespec ts{static_cast<time_t>(target_us / 1000000),
                static_cast<long>(target_us % 1000000) * 1000};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !Stop()) {
    }
  }

 private:
  int64_t t0_;
};

// Stamps and publishes both channels; one sequence counter per channel.
class Publisher {
 public:
  Publisher(lcm::LCM& lcm, std::string sender) : lcm_(lcm), sender_(std::move(sender)) {}

  void Teleop(teleop_cmd_t cmd, int64_t utime) {
    cmd.utime = utime;
    cmd.seq = teleop_seq_++;
    cmd.sender = sender_;
    if (lcm_.publish(channels::kTeleop, &cmd) != 0) ++publish_errors_;
  }
  void Gamepad(gamepad_t raw, int64_t utime) {
    raw.utime = utime;
    raw.seq = gamepad_seq_++;
    raw.sender = sender_;
    if (lcm_.publish(channels::kGamepad, &raw) != 0) ++publish_errors_;
  }
  int64_t teleop_count() const { return teleop_seq_; }
  int64_t publish_errors() const { return publish_errors_; }

 private:
  lcm::LCM& lcm_;
  std::string sender_;
  int64_t teleop_seq_ = 0;
  int64_t gamepad_seq_ = 0;
  int64_t publish_errors_ = 0;
};

struct Context {
  lcm::LCM* lcm = nullptr;
  Publisher* pub = nullptr;
  MappingConfig mapping;
  GaitLimits limits;
  double period_s = 0.02;
  double min_interval_s = 0.005;
  bool quiet = false;
};

// Interactive modes end by asking for nothing and giving up the driver lock.
void PublishGoodbye(Context& ctx, teleop_cmd_t last) {
  MakeNeutral(&last);
  last.mode_request = teleop_cmd_t::MODE_RELEASE;
  ctx.pub->Teleop(last, bus::WallTimeMicros());
}

int RunGamepad(Context& ctx, const std::string& device, const std::string& controller_db,
               const std::string& virtual_file) {
  std::optional<VirtualGamepadScript> vscript;
  if (!virtual_file.empty()) vscript = LoadVirtualGamepadScript(virtual_file);
  DeviceSelector selector = device.empty() ? DeviceSelector{} : DeviceSelector::Parse(device);
  selector.virtual_only = vscript.has_value();
  SdlGamepads pads(selector, controller_db, Log);
  if (pads.mappings_added() > 0)
    Log("added " + std::to_string(pads.mappings_added()) + " controller mappings from " +
        controller_db);
  std::unique_ptr<VirtualGamepad> feeder;
  if (vscript) feeder = std::make_unique<VirtualGamepad>(*vscript);
  if (!feeder && !pads.connected()) {
    Log("no gamepad found (looking for " + selector.Describe() + "); SDL sees:\n  " +
        pads.ListDevices() +
        "  waiting for one to be plugged in; meanwhile publishing neutral commands with "
        "connected=false. No gamepad? Use --keyboard or --script FILE.");
  }

  Clock clock;
  MapperState state = InitialMapperState(ctx.limits);
  PublishSchedule schedule(ctx.period_s, ctx.min_interval_s);
  teleop_cmd_t last_cmd{};
  gamepad_t last_raw{};
  bool published_any = false;
  double last_map_s = 0;
  while (!Stop()) {
    const bool plugged_or_unplugged = pads.Pump();
    const GamepadState pad = pads.Read();
    if (!published_any) clock.Restart();  // time zero = the first message (see Clock)
    const double t = clock.Now();
    state = MapGamepad(ctx.mapping, state, pad, t - last_map_s);
    last_map_s = t;
    const gamepad_t raw = ToGamepadMessage(pad, pads.device_name());
    bool changed =
        !published_any || !SameContent(state.command, last_cmd) || !SameRaw(raw, last_raw);
    // An unplugged pad (neutral: the robot must stop) and a new e-stop skip the --max-rate cap.
    const bool urgent =
        plugged_or_unplugged || (state.command.mode_request == teleop_cmd_t::MODE_ESTOP &&
                                 last_cmd.mode_request != teleop_cmd_t::MODE_ESTOP);
    if (urgent || schedule.Due(t, changed)) {
      const int64_t utime = bus::WallTimeMicros();
      ctx.pub->Gamepad(raw, utime);
      ctx.pub->Teleop(state.command, utime);
      schedule.Published(t);
      if (!ctx.quiet && published_any && !SameContent(state.command, last_cmd) &&
          state.command.mode_request != last_cmd.mode_request)
        Log("mode request: " + DescribeCommand(state.command));
      last_cmd = state.command;
      last_raw = raw;
      published_any = true;
      changed = false;
    }
    // The virtual pad's events are applied after publishing, so the first message goes out
    // at clock zero (before attaching takes its few ms) and script time = message time.
    if (feeder) {
      if (feeder->Ended(t)) break;
      const double now = clock.Now();
      if (feeder->NextEventTime() <= now) {
        feeder->AdvanceTo(now);
        continue;  // read and publish what it changed at once
      }
    }
    double wake = schedule.NextDue(changed);
    if (feeder)
      wake = std::min({wake, feeder->NextEventTime(), vscript->has_end ? vscript->end_s : kInf});
    const double wait_s = wake - clock.Now();
    pads.Wait(wait_s <= 0 ? 0 : std::min(100, static_cast<int>(std::ceil(wait_s * 1000))));
  }
  PublishGoodbye(ctx, state.command);
  return 0;
}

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

int RunKeyboard(Context& ctx) {
  RawTerminal terminal(STDIN_FILENO);
  if (!terminal.active())
    Log("stdin is not a terminal: reading keys from it as they come (no raw mode)");
  std::cerr << "hexapod-teleop keyboard mode, publishing on " << channels::kTeleop << "\r\n";
  std::string help = KeyboardHelp();
  for (size_t p = 0; (p = help.find('\n', p)) != std::string::npos; p += 2)
    help.replace(p, 1, "\r\n");
  std::cerr << help << std::flush;

  const Clock clock;
  KeyboardState state = InitialKeyboardState(ctx.limits);
  PublishSchedule schedule(ctx.period_s, ctx.min_interval_s);
  teleop_cmd_t last_cmd{};
  bool published_any = false;
  double last_s = 0;
  std::string last_status;
  while (!Stop() && !state.quit) {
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
    const std::string status = DescribeCommand(state.command);
    if (status != last_status) {
      std::cerr << "\r\033[K" << status << std::flush;
      last_status = status;
    }
    const double wait_s = schedule.NextDue(changed) - clock.Now();
    pollfd pfd{STDIN_FILENO, POLLIN, 0};
    const int ready = poll(&pfd, 1, wait_s <= 0 ? 0 : static_cast<int>(std::ceil(wait_s * 1000)));
    if (ready <= 0) continue;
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

// Index of the step in force at t_s (-1 before the first).
int StepIndexAt(const CommandScript& script, double t_s) {
  int index = -1;
  for (size_t i = 0; i < script.steps.size() && script.steps[i].t_s <= t_s; ++i)
    index = static_cast<int>(i);
  return index;
}

// Publishes every step from last+1 up to `index` (so none is skipped, even when two steps
// fall within one wake-up), or repeats the current one when the period is due.
// Returns the index published last.
int PublishSteps(Context& ctx, const CommandScript& script, int last, int index, bool first,
                 double t, int64_t utime, PublishSchedule* schedule) {
  auto command = [&](int i) { return i < 0 ? NeutralCommand() : script.steps[i].command; };
  if (first || index == last) {
    if (!first && !schedule->Due(t, false)) return last;
    ctx.pub->Teleop(command(index), utime);
  } else {
    for (int i = last + 1; i <= index; ++i) ctx.pub->Teleop(command(i), utime);
  }
  schedule->Published(t);
  return index;
}

int RunScriptWall(Context& ctx, const CommandScript& script) {
  Clock clock;
  PublishSchedule schedule(ctx.period_s, 0);
  int last = -1;
  bool first = true;
  while (!Stop()) {
    if (first) clock.Restart();  // script time zero = the first message
    const double t = clock.Now();
    const int index = StepIndexAt(script, std::min(t, script.end_s));
    if (t >= script.end_s && !first) {
      // A step at the end time itself is still sent once.
      if (index != last)
        PublishSteps(ctx, script, last, index, false, t, bus::WallTimeMicros(), &schedule);
      break;
    }
    last = PublishSteps(ctx, script, last, index, first, t, bus::WallTimeMicros(), &schedule);
    first = false;
    clock.SleepUntil(std::min({schedule.NextDue(false), NextStepTime(script, t), script.end_s}));
  }
  return 0;
}

int RunScriptSim(Context& ctx, const CommandScript& script) {
  SimClock sim;
  int64_t not_sim = 0, backwards = 0, malformed = 0;
  struct Handler {
    SimClock* sim;
    int64_t *not_sim, *backwards, *malformed;
    bool fresh = false;
    int64_t accepted = 0;
    void On(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      joint_state_t m;
      if (bus::SafeDecode(rbuf, &m) != bus::DecodeStatus::kOk) {
        ++*malformed;
        return;
      }
      switch (sim->Accept(m.source, m.utime)) {
        case SimClock::Offer::kAccepted:
          fresh = true;
          ++accepted;
          break;
        case SimClock::Offer::kNotSim:
          ++*not_sim;
          break;
        case SimClock::Offer::kBackwards:
          ++*backwards;
          break;
      }
    }
  } handler{&sim, &not_sim, &backwards, &malformed};
  // A plain function, not a member: UBSan rejects LCM's member-function dispatch.
  auto on_state = [](const lcm::ReceiveBuffer* rbuf, const std::string& channel, Handler* h) {
    h->On(rbuf, channel);
  };
  lcm::Subscription* sub = ctx.lcm->subscribeFunction(
      channels::kJointState,
      static_cast<void (*)(const lcm::ReceiveBuffer*, const std::string&, Handler*)>(on_state),
      &handler);
  Log("--sim-clock: following the simulator's time (HEXAPOD_JOINT_STATE, source SIM)");

  PublishSchedule schedule(ctx.period_s, 0);
  int last = -1;
  bool first = true;
  int64_t waited_ms = 0;
  while (!Stop()) {
    if (!bus::HandleFor(*ctx.lcm, 100)) {
      waited_ms += 100;
      if (!sim.started() && waited_ms == 2000) Log("waiting for the simulator's clock...");
      continue;
    }
    if (!handler.fresh) continue;
    handler.fresh = false;
    const double t = sim.ElapsedS();
    const int index = StepIndexAt(script, std::min(t, script.end_s));
    if (t >= script.end_s && !first) {
      if (index != last)
        PublishSteps(ctx, script, last, index, false, t, sim.now_utime(), &schedule);
      break;
    }
    last = PublishSteps(ctx, script, last, index, first, t, sim.now_utime(), &schedule);
    first = false;
  }
  ctx.lcm->unsubscribe(sub);
  Log("followed " + std::to_string(handler.accepted) + " simulator states");
  if (not_sim + backwards + malformed > 0)
    Log("ignored joint states: " + std::to_string(not_sim) + " not from the simulator, " +
        std::to_string(backwards) + " with time going backwards, " + std::to_string(malformed) +
        " malformed");
  return 0;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "hexapod-teleop: drive the hexapod from an Xbox 360-style gamepad (SDL2 GameController),\n"
      "the terminal keyboard, a timed command script, or a virtual gamepad fed from a file.\n"
      "Publishes HEXAPOD_TELEOP (teleop_cmd_t) and, with a gamepad, HEXAPOD_GAMEPAD\n"
      "(gamepad_t) at a fixed rate and at once on change. Layout and key table:\n"
      "teleop/README.md.",
      "hexapod-teleop"};
  std::string lcm_url, config_path = DefaultConfigPath(), mapping_path = DefaultMappingPath();
  std::string device, controller_db, sender = DefaultSender(), script_path, virtual_path;
  double rate_hz = 50, max_rate_hz = 200;
  bool keyboard = false, sim_clock = false, list_devices = false, quiet = false, realtime = false;
  hexapod::bus::AddLcmUrlFlag(app, &lcm_url);
  app.add_option("--config", config_path,
                 "robot description TOML: start values and limits of stride and foot height")
      ->capture_default_str();
  app.add_option("--mapping", mapping_path, "button/axis mapping TOML ($HEXAPOD_TELEOP_MAPPING)")
      ->capture_default_str();
  app.add_option("--device", device,
                 "gamepad to use: SDL device INDEX (see --list-devices) or a NAME substring "
                 "(case-insensitive); default: the first game controller");
  app.add_option("--controller-db", controller_db,
                 "extra SDL controller mappings (gamecontrollerdb.txt format), added to SDL's "
                 "database with SDL_GameControllerAddMappingsFromFile");
  app.add_option("--rate", rate_hz, "fixed publish rate, Hz (also publishes at once on change)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 1000.0));
  app.add_option("--max-rate", max_rate_hz,
                 "cap on the publish rate when the input changes continuously, Hz (>= --rate)")
      ->capture_default_str()
      ->check(hexapod::bus::FiniteRange(1.0, 5000.0));
  app.add_option("--sender", sender, "sender id in every message")->capture_default_str();
  auto* kb =
      app.add_flag("--keyboard", keyboard, "drive from this terminal's keyboard (raw stdin)");
  auto* sc = app.add_option("--script", script_path,
                            "play a timed command file (teleop/command_script.h format) and exit");
  auto* vg = app.add_option("--virtual-gamepad", virtual_path,
                            "attach an SDL virtual gamepad fed from FILE "
                            "(teleop/virtual_gamepad_script.h format); exits at its 'end'");
  auto* sim = app.add_flag("--sim-clock", sim_clock,
                           "with --script: follow the simulator's time (HEXAPOD_JOINT_STATE "
                           "utime, source SIM) instead of the wall clock");
  auto* ld = app.add_flag("--list-devices", list_devices, "list the joysticks SDL sees and exit");
  app.add_flag("--quiet", quiet, "no log lines about mode requests");
  app.add_flag("--realtime", realtime,
               "run under SCHED_FIFO (priority 10) when permitted, so a loaded computer does not "
               "delay the heartbeat; a warning (and normal scheduling) otherwise");
  kb->excludes(sc)->excludes(vg)->excludes(ld);
  sc->excludes(vg)->excludes(ld);
  vg->excludes(ld);
  sim->needs(sc);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  if (max_rate_hz < rate_hz) {
    std::cerr << "hexapod-teleop: error: --max-rate (" << max_rate_hz << ") must be >= --rate ("
              << rate_hz << ")\n";
    return 2;
  }
  if (sender.empty() || sender.size() > 128) {
    std::cerr << "hexapod-teleop: error: --sender must be 1..128 characters\n";
    return 2;
  }
  if (!device.empty() && (keyboard || !script_path.empty())) {
    std::cerr
        << "hexapod-teleop: error: --device applies to gamepads, not to --keyboard/--script\n";
    return 2;
  }

  Context ctx;
  std::optional<CommandScript> script;
  try {
    const RobotDescription robot = LoadRobotDescription(config_path);
    ctx.mapping = LoadMappingConfig(mapping_path);
    ctx.limits =
        MakeGaitLimits(ctx.mapping, robot.gait.stride_m, robot.gait.foot_height_m, robot.gait.name);
    if (!script_path.empty()) {
      script = LoadCommandScript(script_path);
      for (const std::string& w : ScriptWarnings(*script, script_path, robot.gait.stride_m))
        std::cerr << "hexapod-teleop: warning: " << w << "\n";
    }
    if (!virtual_path.empty()) LoadVirtualGamepadScript(virtual_path);  // fail before LCM
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop: error: " << e.what() << "\n";
    return 2;
  }
  ctx.period_s = 1.0 / rate_hz;
  ctx.min_interval_s = 1.0 / max_rate_hz;
  ctx.quiet = quiet;

  if (list_devices) {
    SdlGamepads pads(DeviceSelector{}, controller_db, [](const std::string&) {});
    std::cout << pads.ListDevices();
    return 0;
  }

  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(lcm_url));
  Publisher pub(*lcm, sender);
  ctx.lcm = lcm.get();
  ctx.pub = &pub;
  bus::InstallStopHandlers();
  std::signal(SIGHUP, OnHangup);
  std::signal(SIGPIPE, SIG_IGN);
  if (realtime) {
    sched_param sp{};
    sp.sched_priority = 10;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      Log(std::string("--realtime: cannot use SCHED_FIFO (") + std::strerror(errno) +
          "); running with normal scheduling");
  }
  if (!quiet) Log("sender '" + sender + "', " + std::to_string(rate_hz) + " Hz");

  int rc = 0;
  if (keyboard) {
    rc = RunKeyboard(ctx);
  } else if (script) {
    rc = sim_clock ? RunScriptSim(ctx, *script) : RunScriptWall(ctx, *script);
  } else {
    rc = RunGamepad(ctx, device, controller_db, virtual_path);
  }
  if (pub.publish_errors() > 0) Log(std::to_string(pub.publish_errors()) + " publish errors (LCM)");
  return rc;
}

}  // namespace
}  // namespace hexapod::teleop

int main(int argc, char** argv) {
  try {
    return hexapod::teleop::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hexapod-teleop: error: " << e.what() << "\n";
    return 1;
  }
}
