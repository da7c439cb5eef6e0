// hexapod-servo-emu: a fake DYNAMIXEL bus of XL430-W250 servos on a pseudo-terminal, for
// testing hexapod-servo (or any Protocol 2.0 client) over a real tty path. Prints the
// slave path on stdout ("slave /dev/pts/N"); --link makes a stable symlink to it.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bus/flags.h"
#include "robot_model/description.h"
#include "servo_driver/emulator/dynamic_load.h"
#include "servo_driver/emulator/pty_emulator.h"
#include "servo_driver/emulator/static_load.h"

namespace hexapod::servo::emu {
namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }

// "1-18" or "1,2,5-7".
std::vector<uint8_t> ParseIds(const std::string& text) {
  std::vector<uint8_t> ids;
  std::set<int> seen;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    const size_t dash = part.find('-');
    const int lo = std::stoi(part.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : std::stoi(part.substr(dash + 1));
    if (lo < 0 || hi > 252 || lo > hi) throw std::invalid_argument("bad id range '" + part + "'");
    for (int id = lo; id <= hi; ++id) {
      if (!seen.insert(id).second)
        throw std::invalid_argument("duplicate id " + std::to_string(id));
      ids.push_back(static_cast<uint8_t>(id));
    }
  }
  if (ids.empty()) throw std::invalid_argument("no ids");
  return ids;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "hexapod-servo-emu: emulated DYNAMIXEL XL430-W250 servos on a pseudo-terminal.\n"
      "Answers Ping, Read, Write, Sync Read, Sync Write, Bulk Read and Reboot from each servo's\n"
      "control table, moves each servo towards its goal (the XL430 model of servo_model/), trips\n"
      "the Bus Watchdog, and injects faults (flags below, or commands on --control: silent ID,\n"
      "answer ID, mute LEG, unmute LEG, bad-crc ID [N], short ID [N], hw-error ID BITS,\n"
      "garbage HEX..., unplug, replug, dump PATH). Prints 'slave PATH' on stdout once the pty\n"
      "is open."};
  std::string link, control, state_file, ids_text = "1-18", config, calibration, load = "static";
  int start_ticks = 2048, spread = 0;
  double duration_s = 0;
  std::vector<int> silent, bad_crc;
  std::vector<std::string> hw_errors;
  app.add_option("--link", link, "make PATH a symlink to the pty's slave (replaced on replug)");
  app.add_option("--control", control, "create a FIFO at PATH and read commands from it");
  app.add_option("--state-file", state_file, "write every servo's state as JSON here every 0.1 s");
  app.add_option("--ids", ids_text, "servo ids, e.g. 1-18 or 1,2,7-9")->capture_default_str();
  app.add_option("--config", config,
                 "robot description TOML: its [servo] section sets the servo model (default: "
                 "$HEXAPOD_CONFIG or config/tigerbug.toml)");
  app.add_option("--calibration", calibration,
                 "servo calibration TOML: which servo drives which joint, for --load and "
                 "--start-pose (default: $HEXAPOD_SERVO_CALIBRATION or the shipped "
                 "calibration.toml)");
  app.add_option("--load", load,
                 "the torque on the servos: 'static' = the robot's weight on the feet that are "
                 "down at the present positions (static_load.h), 'dynamic' = the same with "
                 "the standing feet held where they landed (dynamic_load.h), 'none' = unloaded")
      ->check(CLI::IsMember({"static", "dynamic", "none"}))
      ->capture_default_str();
  std::string gains = "factory";
  app.add_option("--gains", gains,
                 "position loop gains at power-up: 'factory' (P 640, I 0, D 4000, FF 0) or "
                 "'description' (the --config's [servo] gains, as if set up with them)")
      ->check(CLI::IsMember({"factory", "description"}))
      ->capture_default_str();
  CLI::Option* ticks_option =
      app.add_option("--start-ticks", start_ticks, "present position of every servo at power-up")
          ->capture_default_str()
          ->check(hexapod::bus::FiniteRange(0, 4095));
  CLI::Option* spread_option =
      app.add_option("--spread", spread,
                     "ticks: servo id n starts at start-ticks + spread * ((n mod 5) - 2), a "
                     "deterministic scatter like a robot lying on the floor")
          ->capture_default_str()
          ->check(hexapod::bus::FiniteRange(0, 1000));
  std::string start_pose;
  app.add_option("--start-pose", start_pose,
                 "the servos of the --calibration power up at the --config's pose: 'home' "
                 "(standing, the simulator's start) or 'rest' (sitting); the other ids at "
                 "--start-ticks")
      ->check(CLI::IsMember({"home", "rest"}))
      ->excludes(ticks_option)
      ->excludes(spread_option);
  app.add_option("--silent", silent, "servo ids cut off the bus from the start")
      ->check(hexapod::bus::FiniteRange(0, 252));
  app.add_option("--bad-crc", bad_crc, "servo ids whose every reply has a wrong CRC")
      ->check(hexapod::bus::FiniteRange(0, 252));
  app.add_option("--hw-error", hw_errors, "ID:BITS, a hardware error present from the start");
  app.add_option("--duration", duration_s, "s, exit after this long (0 = until signalled)")
      ->check(hexapod::bus::FiniteRange(0.0, 1e9));
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  const RobotDescription robot =
      LoadRobotDescription(config.empty() ? DefaultConfigPath() : config);
  ServoModel model;
  model.servo = servo_model::Params::FromDescription(robot, 0);
  model.initial_ticks = start_ticks;
  model.servo_gains_at_power_up = gains == "description";
  const std::vector<uint8_t> ids = ParseIds(ids_text);
  const bool calibrated = load != "none" || !start_pose.empty();
  const Calibration cal =
      calibrated
          ? LoadCalibration(calibration.empty() ? DefaultCalibrationPath() : calibration, robot)
          : Calibration{};
  std::vector<int> initial;
  for (uint8_t id : ids) {
    const int joint = start_pose.empty() ? -1 : cal.JointOfId(id);
    if (joint >= 0) {
      const auto& pose = start_pose == "home" ? robot.home_rad : robot.rest_rad;
      initial.push_back(cal.joints[joint].RadToTicks(pose[joint % kJointsPerLeg]));
    } else {
      initial.push_back(std::clamp(start_ticks + spread * ((id % 5) - 2), 0, 4095));
    }
  }
  EmulatedServos bus(ids, model, MonotonicUs(), initial);
  if (load == "static") bus.SetLoadModel(std::make_shared<StaticLoad>(robot, cal));
  if (load == "dynamic") bus.SetLoadModel(std::make_shared<DynamicLoad>(robot, cal));
  for (int id : silent) {
    if (Faults* f = bus.FaultsOf(static_cast<uint8_t>(id))) f->silent = true;
  }
  for (int id : bad_crc) {
    if (Faults* f = bus.FaultsOf(static_cast<uint8_t>(id))) f->bad_crc = -1;
  }
  for (const std::string& spec : hw_errors) {
    const size_t colon = spec.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--hw-error wants ID:BITS, got " + spec);
    EmulatedServo* s = bus.Servo(static_cast<uint8_t>(std::stoi(spec.substr(0, colon))));
    if (!s) throw std::invalid_argument("--hw-error: no servo " + spec.substr(0, colon));
    s->InjectHardwareError(static_cast<uint8_t>(std::stoul(spec.substr(colon + 1), nullptr, 0)));
  }

  PtyEmulator emulator(std::move(bus), link, control, state_file);
  std::string error;
  if (!emulator.Start(&error)) {
    std::fprintf(stderr, "hexapod-servo-emu: %s\n", error.c_str());
    return 1;
  }
  std::printf("slave %s\n", emulator.slave_path().c_str());
  std::fflush(stdout);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::atomic<bool> stop{false};
  std::thread timer;
  if (duration_s > 0) {
    timer = std::thread([&] {
      const int64_t end = MonotonicUs() + static_cast<int64_t>(duration_s * 1e6);
      while (!g_stop.load() && MonotonicUs() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      g_stop.store(true);
    });
  }
  std::thread watcher([&] {
    while (!g_stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    stop.store(true);
  });
  emulator.Run(stop);
  watcher.join();
  if (timer.joinable()) timer.join();
  return 0;
}

}  // namespace
}  // namespace hexapod::servo::emu

int main(int argc, char** argv) {
  try {
    return hexapod::servo::emu::Main(argc, argv);
  } catch (const hexapod::ConfigError& e) {
    std::fprintf(stderr, "hexapod-servo-emu: configuration error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-servo-emu: error: %s\n", e.what());
    return 1;
  }
}
