// hexapod-bus-fuzz: floods one channel of a running stack with hostile variants of a valid
// message (tests/fuzz/mutator.h) and watches what the stack does: every HEXAPOD_JOINT_CMD the
// controller publishes must be finite and within the joint limits, and the receivers' reject
// counters (HEXAPOD_GAIT_STATUS, HEXAPOD_SERVO_STATUS) say what they refused. Crashes are for
// the script that started the stack to see (tests/fuzz/fuzz_stack.sh). Run it only on a
// private bus (tools/netns-run).

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bus/auth.h"
#include "bus/channels.h"
#include "bus/flags.h"
#include "bus/inbox.h"
#include "bus/lcm_shell.h"
#include "bus/message_types.h"
#include "robot_model/description.h"
#include "tests/fuzz/command_check.h"
#include "tests/fuzz/mutator.h"
#include "tests/support/sample_messages.h"

namespace hexapod::fuzz {
namespace {

struct Options {
  std::string channel;
  std::string mode = "mixed";
  int64_t count = 100000;
  double rate_hz = 20000;
  uint64_t seed = 1;
  std::string sender;
  std::string config = DefaultConfigPath();
  std::string lcm_url;
  double settle_s = 1.0;
  std::string json_path;
  std::string key_path;  // sign the valid message first: mutations are then forged signatures
};

// What the fuzzer hears while it floods.
class Watcher {
 public:
  Watcher(lcm::LCM& lcm, const RobotDescription& robot, bool check_commands)
      : commands_(lcm, channels::kJointCmd,
                  [this, &robot, check_commands](const joint_cmd_t& m) {
                    if (check_commands) CheckJointCommand(m, robot, &tally_);
                  }),
        gait_(lcm, channels::kGaitStatus, [this](const gait_status_t& m) { gait_status_ = m; }),
        servo_(lcm, channels::kServoStatus, [this](const servo_status_t& m) { servo_status_ = m; }),
        check_commands_(check_commands) {}

  CommandTally tally() const {
    CommandTally t = tally_;
    if (check_commands_) t.undecodable = commands_.undecodable();
    return t;
  }
  const std::optional<gait_status_t>& gait() const { return gait_status_; }
  const std::optional<servo_status_t>& servo() const { return servo_status_; }

 private:
  CommandTally tally_;
  std::optional<gait_status_t> gait_status_;
  std::optional<servo_status_t> servo_status_;
  bus::Inbox<joint_cmd_t> commands_;
  bus::Inbox<gait_status_t> gait_;
  bus::Inbox<servo_status_t> servo_;
  bool check_commands_;
};

// A valid encoding of the type published on `channel`, with `sender` as its sender when the
// type has one and a sender is given (so that the variants impersonate the real publisher).
// With `signer`, a type that carries a signature is signed (bus/auth.h).
std::vector<uint8_t> ValidSample(const std::string& channel, const std::string& sender,
                                 std::optional<bus::Signer>& signer) {
  std::vector<uint8_t> out;
  bus::ForEachMessageType([&]<class T>(const char* type_channel) {
    if (channel != type_channel) return false;
    T msg = test::Sample<T>();
    if constexpr (requires { msg.sender; }) {
      if (!sender.empty()) msg.sender = sender;
    }
    if constexpr (requires { msg.auth_tag; }) {
      if (signer) signer->Sign(&msg, channel, bus::WallTimeMicros());
    }
    out = test::Encode(msg);
    return true;
  });
  return out;
}

int Run(const Options& opt) {
  const RobotDescription robot = LoadRobotDescription(opt.config);
  std::optional<bus::Signer> signer;
  if (!opt.key_path.empty())
    signer.emplace(bus::AuthKey::Load(opt.key_path), bus::WallTimeMicros());
  const std::vector<uint8_t> valid = ValidSample(opt.channel, opt.sender, signer);
  if (valid.empty()) {
    std::fprintf(stderr, "hexapod-bus-fuzz: no message type is published on %s\n",
                 opt.channel.c_str());
    return 2;
  }
  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(opt.lcm_url));
  // The fuzzer's own joint commands would be counted as the controller's.
  Watcher watcher(*lcm, robot, opt.channel != channels::kJointCmd);
  bus::InstallStopHandlers();

  std::vector<std::vector<uint8_t>> sweep;
  if (opt.mode == "sweep") sweep = BoundarySweep(valid);
  Mutator mutator(valid, opt.seed);
  const int64_t count = opt.mode == "sweep" ? static_cast<int64_t>(sweep.size()) : opt.count;
  std::map<std::string, int64_t> sent_by_kind;

  const int64_t t0 = bus::MonotonicMicros();
  int64_t sent = 0;
  for (; sent < count && !bus::StopRequested(); ++sent) {
    std::vector<uint8_t> bytes;
    if (opt.mode == "sweep") {
      // The sweep is every boundary window, then every truncation (one per shorter size).
      const size_t i = static_cast<size_t>(sent);
      bytes = sweep[i];
      ++sent_by_kind[i < sweep.size() - valid.size() ? "boundary" : "truncate"];
    } else {
      Mutation kind;
      bytes = mutator.Next(&kind);
      ++sent_by_kind[MutationName(kind)];
    }
    lcm->publish(opt.channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    if (sent % 64 == 63) {
      while (bus::HandleFor(*lcm, 0)) {
      }
      // Pace: message k is due at t0 + k / rate.
      const int64_t due =
          t0 + static_cast<int64_t>(static_cast<double>(sent + 1) / opt.rate_hz * 1e6);
      const int64_t now = bus::MonotonicMicros();
      if (due > now) std::this_thread::sleep_for(std::chrono::microseconds(due - now));
    }
  }
  const double flood_s = static_cast<double>(bus::MonotonicMicros() - t0) * 1e-6;
  // Let the receivers publish their statuses after the flood.
  const int64_t settle_end = bus::MonotonicMicros() + static_cast<int64_t>(opt.settle_s * 1e6);
  while (!bus::StopRequested() && bus::MonotonicMicros() < settle_end) bus::HandleFor(*lcm, 20);

  nlohmann::json report;
  report["channel"] = opt.channel;
  report["mode"] = opt.mode;
  report["sent"] = sent;
  report["sent_by_kind"] = sent_by_kind;
  report["seconds"] = flood_s;
  report["rate_hz"] = flood_s > 0 ? static_cast<double>(sent) / flood_s : 0.0;
  const CommandTally t = watcher.tally();
  report["joint_commands"] = {{"checked", opt.channel != channels::kJointCmd},
                              {"received", t.commands},
                              {"undecodable", t.undecodable},
                              {"non_finite", t.non_finite},
                              {"outside_limits", t.outside_limits}};
  if (const auto& g = watcher.gait()) {
    nlohmann::json rejects = nlohmann::json::object();
    for (int i = 0; i < g->num_rejects; ++i) rejects[g->reject_reason[i]] = g->reject_count[i];
    report["controller_rejects"] = rejects;
    report["controller_tick"] = g->tick;
  }
  if (const auto& s = watcher.servo()) {
    report["servo_driver"] = {{"commands_received", s->commands_received},
                              {"commands_rejected", s->commands_rejected},
                              {"commands_clamped", s->commands_clamped},
                              {"state", s->state},
                              {"fault_latched", static_cast<bool>(s->fault_latched)}};
  }
  // Forged statuses on the fuzzed channel may carry any bytes in their strings.
  constexpr auto kReplace = nlohmann::json::error_handler_t::replace;
  std::printf("%s\n", report.dump(2, ' ', false, kReplace).c_str());
  if (!opt.json_path.empty()) {
    std::ofstream out(opt.json_path);
    out << report.dump(-1, ' ', false, kReplace) << "\n";
    if (!out) {
      std::fprintf(stderr, "hexapod-bus-fuzz: cannot write %s\n", opt.json_path.c_str());
      return 1;
    }
  }
  return t.bad() == 0 ? 0 : 1;
}

}  // namespace
}  // namespace hexapod::fuzz

int main(int argc, char** argv) {
  hexapod::fuzz::Options opt;
  CLI::App app{
      "hexapod-bus-fuzz: floods CHANNEL of a running stack with hostile variants of a valid "
      "message and checks every joint command the controller publishes meanwhile (finite, "
      "within the joint limits). Prints a JSON report; exit 1 when a bad joint command was "
      "seen. Only on a private bus (tools/netns-run)."};
  app.add_option("--channel", opt.channel, "channel to flood, e.g. HEXAPOD_TELEOP")->required();
  app.add_option("--mode", opt.mode,
                 "sweep: every 4-byte window at each int32 boundary, then every truncation; "
                 "mixed: --count random mutations of every kind")
      ->check(CLI::IsMember({"sweep", "mixed"}))
      ->capture_default_str();
  app.add_option("--count", opt.count, "messages to send in mixed mode")
      ->check(hexapod::bus::FiniteRange(1, 1e9))
      ->capture_default_str();
  app.add_option("--rate", opt.rate_hz, "messages per second")
      ->check(hexapod::bus::FiniteRange(1, 1e6))
      ->capture_default_str();
  app.add_option("--seed", opt.seed, "seed of the mutations")->capture_default_str();
  app.add_option("--sender", opt.sender,
                 "sender field of the valid message the variants start from (impersonate the "
                 "real teleop)");
  app.add_option("--config", opt.config, "robot description (TOML): the joint limits")
      ->capture_default_str();
  hexapod::bus::AddLcmUrlFlag(app, &opt.lcm_url);
  app.add_option("--settle", opt.settle_s, "seconds to listen after the flood")
      ->check(hexapod::bus::FiniteRange(0, 60))
      ->capture_default_str();
  app.add_option("--json", opt.json_path, "also write the report to FILE (one line)");
  app.add_option("--key", opt.key_path,
                 "sign the valid message with this key first (teleop and joint commands): the "
                 "variants are then forged or stale signatures")
      ->check(CLI::ExistingFile);
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  try {
    return hexapod::fuzz::Run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexapod-bus-fuzz: %s\n", e.what());
    return 2;
  }
}
