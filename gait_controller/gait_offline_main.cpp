// hexapod-gait-offline SCRIPT --csv OUT [controller flags]: runs the gait controller over a command
// script with no bus and writes one CSV row per tick per leg:
//   tick,leg,phase,lifted,x,y,z,theta1,theta2,theta3
// (foot = FK of the commanded angles in the centre frame, metres; angles radians; lifted 0/1).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "bus/enum_names.h"
#include "bus/flags.h"
#include "gait_controller/controller_flags.h"
#include "gait_controller/script_runner.h"

int main(int argc, char** argv) {
  CLI::App app{
      "hexapod-gait-offline: run the gait controller core over a command script (the format of "
      "teleop/command_script.h) with no bus, one tick per control period, and write the feet and "
      "joints as CSV: tick,leg,phase,lifted,x,y,z,theta1,theta2,theta3 (centre frame, m, rad)."};
  std::string script_path, csv_path, config = hexapod::DefaultConfigPath();
  bool start_standing = false;
  hexapod::gait::ControllerFlags flags;
  app.add_option("SCRIPT", script_path, "command script")->required();
  app.add_option("--csv", csv_path, "output CSV file ('-' for stdout)")->required();
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  app.add_flag("--start-standing", start_standing,
               "start from the home (standing) pose instead of the rest pose");
  hexapod::gait::AddControllerFlags(app, &flags);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  try {
    const hexapod::RobotDescription robot =
        hexapod::gait::WithRate(hexapod::LoadRobotDescription(config), flags);
    hexapod::gait::ControllerConfig cfg = hexapod::gait::ControllerConfig::FromDescription(robot);
    hexapod::gait::ApplyControllerFlags(app, flags, /*only_given=*/false, &cfg);
    const hexapod::teleop::CommandScript script = hexapod::teleop::LoadCommandScript(script_path);
    for (const std::string& w : hexapod::teleop::ScriptWarnings(
             script, script_path, robot.gait.stride_m, !flags.auto_stand && !start_standing))
      std::cerr << "hexapod-gait-offline: warning: " << w << "\n";
    hexapod::gait::ControllerLcm controller(robot, cfg);

    std::ofstream file;
    std::ostream* out = &std::cout;
    if (csv_path != "-") {
      file.open(csv_path);
      if (!file) {
        std::cerr << "hexapod-gait-offline: cannot write " << csv_path << "\n";
        return 2;
      }
      out = &file;
    }
    *out << "tick,leg,phase,lifted,x,y,z,theta1,theta2,theta3\n";
    char line[256];
    const int64_t ticks = hexapod::gait::RunScript(
        script, controller, {start_standing},
        [&](int64_t tick, const hexapod::joint_cmd_t& cmd, const hexapod::gait_status_t& st) {
          for (int i = 0; i < hexapod::kNumLegs; ++i) {
            std::snprintf(line, sizeof line, "%lld,%d,%d,%d,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n",
                          static_cast<long long>(tick), i + 1, st.phase, st.lifted[i] ? 1 : 0,
                          st.foot_position[3 * i], st.foot_position[3 * i + 1],
                          st.foot_position[3 * i + 2], cmd.position[3 * i], cmd.position[3 * i + 1],
                          cmd.position[3 * i + 2]);
            *out << line;
          }
        });
    const hexapod::gait_status_t st = controller.Status();
    std::cerr << "hexapod-gait-offline: " << ticks << " ticks at " << cfg.core.control_rate_hz
              << " Hz, mode " << hexapod::bus::GaitModeName(st.mode) << ", saturated joint-ticks "
              << st.saturation_count << ", rejects " << controller.reject_total() << "\n";
    if (!*out) {
      std::cerr << "hexapod-gait-offline: error writing " << csv_path << "\n";
      return 1;
    }
  } catch (const hexapod::ConfigError& e) {
    std::cerr << "hexapod-gait-offline: " << e.what() << "\n";
    return 2;
  } catch (const hexapod::teleop::ScriptError& e) {
    std::cerr << "hexapod-gait-offline: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "hexapod-gait-offline: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
