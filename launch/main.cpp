// hexapod-launch PROFILE: starts the processes of a machine role and keeps them running.
// Thin shell: profiles are parsed in profile.cpp, the processes supervised in supervisor.cpp.

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bus/flags.h"
#include "launch/profile.h"
#include "launch/supervisor.h"
#include "robot_model/data_files.h"

namespace {

std::atomic<int> g_signal{0};
void OnSignal(int sig) { g_signal.store(sig); }

void Emit(const std::string& name, const std::string& line) {
  const std::string out = "[" + name + "] " + line + "\n";
  (void)!write(STDOUT_FILENO, out.data(), out.size());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hexapod::launch;
  CLI::App app{
      "hexapod-launch: start the processes of a machine role (share/hexapod/profiles/*.toml), "
      "prefix their output, restart crashed ones with back-off, stop them in order on "
      "Ctrl-C/SIGTERM (publishers first, loggers last)."};
  std::string profile_arg, profiles_dir = hexapod::DataFile("profiles");
  std::vector<std::string> var_args;
  bool dry_run = false;
  app.add_option("profile", profile_arg, "Profile name (below) or path to a .toml file")
      ->required();
  std::string teleop_choice;
  app.add_option("--teleop", teleop_choice,
                 "the input of the profile's teleop: gamepad (the profiles' default), keyboard "
                 "(this terminal) or script=FILE (a command script; with a lockstep simulator "
                 "it follows the simulator's time)");
  LaunchBus bus;
  hexapod::bus::AddLcmUrlFlag(app, &bus.lcm_url);
  hexapod::bus::AddRobotFlag(app, &bus.robot);
  app.add_option("--key", bus.key_path,
                 "signing key (hexapod-key new), handed to the processes with auth = true")
      ->check(CLI::ExistingFile);
  app.add_option("--auth", bus.auth, "handed on with --key: required or off")
      ->check(CLI::IsMember({"required", "off"}));
  app.add_option("--var", var_args, "KEY=VALUE for {KEY} placeholders in the profile (repeatable)");
  app.add_option("--profiles-dir", profiles_dir, "Where profile names are looked up")
      ->capture_default_str();
  app.add_flag("--dry-run", dry_run, "Print the commands and exit");
  std::string profiles_help = "Profiles (in " + profiles_dir + "):";
  for (const auto& [name, description] : ProfileDescriptions(profiles_dir))
    profiles_help +=
        "\n  " + name + std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') + description;
  app.footer(profiles_help);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;

  std::map<std::string, std::string> vars;
  for (const auto& v : var_args) {
    auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "hexapod-launch: --var wants KEY=VALUE, got '" << v << "'\n";
      return 2;
    }
    vars[v.substr(0, eq)] = v.substr(eq + 1);
  }
  std::string path = profile_arg.find('/') != std::string::npos || profile_arg.ends_with(".toml")
                         ? profile_arg
                         : profiles_dir + "/" + profile_arg + ".toml";
  Profile profile;
  try {
    profile = LoadProfile(path, vars, {{"data_dir", hexapod::DataDir()}});
    if (!teleop_choice.empty()) ChooseTeleop(teleop_choice, &profile);
  } catch (const ProfileError& e) {
    std::cerr << "hexapod-launch: " << e.what() << "\n";
    return 2;
  }
  if (dry_run) {
    for (const auto& p : profile.processes) {
      std::cout << p.name << ":";
      for (const auto& a : p.command) std::cout << " " << a;
      for (const auto& a : BusArgsFor(p, bus)) std::cout << " " << a;
      std::cout << "\n";
    }
    return 0;
  }
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return Supervise(
      profile, bus, [] { return g_signal.load(); }, Emit);
}
