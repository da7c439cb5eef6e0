// Tests launch/supervisor.cpp with stand-in processes (sh): exit_stops_all ends the launch
// and stops the rest in order, a failing process is restarted with a doubling back-off, and
// a stop request stops everything, the logger last.

#include "launch/supervisor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace hexapod::launch {
namespace {

struct Lines {
  std::vector<std::string> all;
  EmitLine Sink() {
    return [this](const std::string& name, const std::string& line) {
      all.push_back("[" + name + "] " + line);
    };
  }
  int Count(const std::string& text) const {
    return static_cast<int>(std::count_if(all.begin(), all.end(), [&](const std::string& l) {
      return l.find(text) != std::string::npos;
    }));
  }
  size_t IndexOf(const std::string& text) const {
    for (size_t i = 0; i < all.size(); ++i)
      if (all[i].find(text) != std::string::npos) return i;
    return all.size();
  }
};

Profile ProfileOf(const std::string& toml) { return ParseProfile(toml, "test.toml", {}); }

constexpr const char* kLooper = "trap 'echo stopped; exit 0' INT; while true; do sleep 0.02; done";

TEST(SupervisorTest, AProcessWithExitStopsAllEndsTheLaunchAndTheRestStopInOrder) {
  const Profile p = ProfileOf(std::string(R"(
[[process]]
name = "logger"
command = ["sh", "-c", ")") + kLooper +
                              R"("]
stop_last = true
[[process]]
name = "pub"
command = ["sh", "-c", ")" + kLooper +
                              R"("]
[[process]]
name = "script"
command = ["sh", "-c", "sleep 0.3; echo done"]
exit_stops_all = true
restart = "no"
)");
  Lines out;
  EXPECT_EQ(Supervise(
                p, {}, [] { return 0; }, out.Sink()),
            0);
  EXPECT_EQ(out.Count("[script] done"), 1);
  EXPECT_EQ(out.Count("script finished: stopping the launch"), 1);
  ASSERT_LT(out.IndexOf("[pub] stopped"), out.all.size());
  EXPECT_LT(out.IndexOf("[pub] stopped"), out.IndexOf("[logger] stopped"));
  EXPECT_EQ(out.Count("all stopped"), 1);
}

TEST(SupervisorTest, AFailingProcessRestartsWithADoublingBackOff) {
  const Profile p = ProfileOf(R"(
[[process]]
name = "crasher"
command = ["sh", "-c", "exit 3"]
backoff_initial = 0.1
backoff_max = 0.2
)");
  Lines out;
  const double t0 = Now();
  Supervise(
      p, {}, [&] { return Now() - t0 > 1.0 ? 2 : 0; }, out.Sink());
  EXPECT_GE(out.Count("crasher exited with code 3"), 3);  // 0.1 + 0.2 + 0.2 + ... in 1 s
  EXPECT_LE(out.Count("crasher exited with code 3"), 8);
  EXPECT_EQ(out.Count("restarting crasher in 0.1"), 1);
  EXPECT_GE(out.Count("restarting crasher in 0.2"), 2);
  EXPECT_EQ(out.Count("received"), 1);
}

TEST(SupervisorTest, TheNextProcessStartsOnceTheReadyOneSaysSo) {
  const Profile p = ProfileOf(R"(
[[process]]
name = "logger"
command = ["sh", "-c", "sleep 0.4; echo subscribed; sleep 1"]
ready_when = "subscribed"
restart = "no"
[[process]]
name = "publisher"
command = ["sh", "-c", "echo first"]
restart = "no"
)");
  Lines out;
  Supervise(
      p, {}, [] { return 0; }, out.Sink());
  // The publisher is started only after the logger's ready line.
  EXPECT_LT(out.IndexOf("[logger] subscribed"), out.IndexOf("started publisher"));
  EXPECT_EQ(out.Count("did not say it is ready"), 0);
}

TEST(SupervisorTest, PassesTheBusSettingsToTheProcessesThatTakeThem) {
  const Profile p = ProfileOf(R"(
[[process]]
name = "with"
command = ["sh", "-c", "echo args $*", "sh"]
restart = "no"
[[process]]
name = "signer"
command = ["sh", "-c", "echo args $*", "sh"]
auth = true
restart = "no"
[[process]]
name = "without"
command = ["sh", "-c", "echo args $*", "sh"]
lcm_url = false
restart = "no"
)");
  Lines out;
  const LaunchBus bus{.lcm_url = "udpm://239.255.76.67:7667?ttl=0",
                      .robot = "a",
                      .key_path = "/k.key",
                      .auth = "required"};
  Supervise(
      p, bus, [] { return 0; }, out.Sink());
  EXPECT_EQ(out.Count("[with] args --lcm-url udpm://239.255.76.67:7667?ttl=0 --robot a"), 1);
  EXPECT_EQ(out.Count("[with] args --lcm-url udpm://239.255.76.67:7667?ttl=0 --robot a --key"), 0);
  EXPECT_EQ(out.Count("[signer] args --lcm-url udpm://239.255.76.67:7667?ttl=0 --robot a --key "
                      "/k.key --auth required"),
            1);
  EXPECT_EQ(out.Count("[without] args"), 1);
  EXPECT_EQ(out.Count("[without] args --"), 0);
  EXPECT_EQ(out.Count("no process left"), 1);
}

}  // namespace
}  // namespace hexapod::launch
