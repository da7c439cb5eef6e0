// Tests logger/summary.cpp: counts, rates, gaps and missing sequence numbers per channel and
// per sender; unknown channels, self-test events and damage are reported.

#include "logger/summary.h"

#include <gtest/gtest.h>

#include "bus/channels.h"
#include "hexapod/gait_config_t.hpp"
#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/sim_settings_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "logger/log_files.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

const ChannelSummary* Find(const LogSummary& s, const std::string& channel) {
  for (const ChannelSummary& c : s.channels) {
    if (c.channel == channel) return &c;
  }
  return nullptr;
}

TEST(SummaryTest, CountsRatesGapsAndDroppedSequenceNumbers) {
  testing::TempDir dir;
  std::vector<testing::RawEvent> events;
  const int64_t t0 = 1700000000000000;
  // Joint commands at 100 Hz, ticks 0..99 without 10..14 (lost), and a 0.5 s gap at tick 50.
  int64_t t = t0;
  for (int64_t tick = 0; tick < 100; ++tick) {
    t += tick == 50 ? 500000 : 10000;
    if (tick >= 10 && tick < 15) continue;
    joint_cmd_t cmd{};
    cmd.tick = tick;
    events.push_back(testing::Encode(t, channels::kJointCmd, cmd));
  }
  // Two teleop senders, each numbering on its own; sender b loses seq 3.
  for (int64_t seq = 0; seq < 6; ++seq) {
    for (const char* sender : {"a", "b"}) {
      if (std::string(sender) == "b" && seq == 3) continue;
      teleop_cmd_t cmd{};
      cmd.seq = seq;
      cmd.sender = sender;
      events.push_back(testing::Encode(t0 + 20000 * seq, channels::kTeleop, cmd));
    }
  }
  events.push_back({t0, "LCM_SELF_TEST", {1, 2, 3}});
  events.push_back({t0 + 1, "ELSEWHERE", {9, 9, 9, 9, 9, 9, 9, 9, 9}});
  std::sort(events.begin(), events.end(),
            [](const auto& a, const auto& b) { return a.utime < b.utime; });
  testing::WriteLog(dir.File("s.lcmlog"), events);

  const LogSummary s = Summarize(dir.File("s.lcmlog"));
  EXPECT_EQ(s.self_test_events, 1);
  EXPECT_EQ(s.events, 95 + 11 + 2);
  ASSERT_EQ(s.channels.size(), 3u);

  const ChannelSummary* cmd = Find(s, channels::kJointCmd);
  ASSERT_NE(cmd, nullptr);
  EXPECT_EQ(cmd->type_name, "joint_cmd_t");
  EXPECT_EQ(cmd->events, 95);
  EXPECT_EQ(cmd->seq_field, "tick");
  EXPECT_EQ(cmd->dropped, 5);
  EXPECT_EQ(cmd->out_of_order, 0);
  EXPECT_EQ(cmd->median_gap_us, 10000);
  EXPECT_EQ(cmd->max_gap_us, 500000);
  EXPECT_EQ(cmd->long_gaps, 2);  // the 60 ms hole of the lost ticks and the 0.5 s pause
  EXPECT_NEAR(cmd->rate_hz, 94.0 / 1.48, 1e-6);

  const ChannelSummary* teleop = Find(s, channels::kTeleop);
  ASSERT_NE(teleop, nullptr);
  EXPECT_EQ(teleop->streams, 2);
  EXPECT_EQ(teleop->dropped, 1);
  EXPECT_EQ(teleop->out_of_order, 0) << "each sender numbers on its own";

  const ChannelSummary* other = Find(s, "ELSEWHERE");
  ASSERT_NE(other, nullptr);
  EXPECT_EQ(other->type_name, "");
  EXPECT_EQ(other->unknown, 1);

  const std::string text = FormatSummary(s);
  EXPECT_NE(text.find("ELSEWHERE: 1 events of unknown type"), std::string::npos) << text;
  EXPECT_NE(text.find("1 LCM_SELF_TEST events ignored"), std::string::npos) << text;
}

TEST(SummaryTest, PeriodicMessagesSingleEventsAndTheStopMarkerRaiseNoFalseAlarm) {
  testing::TempDir dir;
  std::vector<testing::RawEvent> events;
  const int64_t t0 = 1700000000000000;
  // A message sent every 50 ticks (the controller's settings, once a second), one of them
  // lost (tick 200), and one joint command alone.
  for (int64_t tick = 0; tick <= 400; tick += 50) {
    if (tick == 200) continue;
    gait_config_t m{};
    m.tick = tick;
    events.push_back(testing::Encode(t0 + tick * 20000, channels::kGaitConfig, m));
  }
  joint_cmd_t cmd{};
  events.push_back(testing::Encode(t0 + 5, channels::kJointCmd, cmd));
  events.push_back({t0 + 9000000, channels::kLoggerMark, {'x'}});
  events.push_back({t0 + 9000001, channels::kLoggerMark, {'y'}});
  std::sort(events.begin(), events.end(),
            [](const auto& a, const auto& b) { return a.utime < b.utime; });
  testing::WriteLog(dir.File("p.lcmlog"), events);
  const LogSummary s = Summarize(dir.File("p.lcmlog"));
  const ChannelSummary* config = Find(s, channels::kGaitConfig);
  ASSERT_NE(config, nullptr);
  EXPECT_EQ(config->dropped, 1) << "one message of a once-every-50-ticks stream";
  const ChannelSummary* one = Find(s, channels::kJointCmd);
  ASSERT_NE(one, nullptr);
  EXPECT_EQ(one->max_gap_at_us, -1);
  const ChannelSummary* mark = Find(s, channels::kLoggerMark);
  ASSERT_NE(mark, nullptr);
  EXPECT_EQ(mark->rate_hz, 0);
  const std::string text = FormatSummary(s);
  std::string joint_line = text.substr(text.find(channels::kJointCmd));
  joint_line = joint_line.substr(0, joint_line.find('\n'));
  EXPECT_EQ(joint_line.find("-17"), std::string::npos) << joint_line;  // no epoch-sized time
  std::string mark_line = text.substr(text.find(channels::kLoggerMark));
  mark_line = mark_line.substr(0, mark_line.find('\n'));
  EXPECT_NE(mark_line.find(" - "), std::string::npos) << "no rate for the marker: " << mark_line;
}

TEST(SummaryTest, ShowsTheSimulatedWorld) {
  testing::TempDir dir;
  sim_settings_t m{};
  m.terrain_path = "missions/terrain/step.toml";
  m.terrain_hash = 0x0123456789abcdefll;
  m.sim_config_path = "sim.toml";
  m.sim_config_hash = -1;
  m.seed = 7;
  std::vector<testing::RawEvent> events = {testing::Encode(1, channels::kSimSettings, m),
                                           testing::Encode(2, channels::kSimSettings, m)};
  testing::WriteLog(dir.File("w.lcmlog"), events);
  const LogSummary s = Summarize(dir.File("w.lcmlog"));
  ASSERT_TRUE(s.sim_world);
  EXPECT_EQ(s.sim_world->terrain_hash, m.terrain_hash);
  EXPECT_EQ(s.sim_world->changes, 0);
  EXPECT_NE(FormatSummary(s).find("sim world: terrain missions/terrain/step.toml (hash "
                                  "0123456789abcdef), sim config sim.toml (hash "
                                  "ffffffffffffffff), seed 7\n"),
            std::string::npos)
      << FormatSummary(s);

  m.terrain_path = "";
  m.terrain_hash = 0;
  events.push_back(testing::Encode(3, channels::kSimSettings, m));
  testing::WriteLog(dir.File("x.lcmlog"), events);
  const LogSummary flat = Summarize(dir.File("x.lcmlog"));
  EXPECT_EQ(flat.sim_world->changes, 1);
  EXPECT_NE(FormatSummary(flat).find("sim world: terrain flat (hash 0000000000000000)"),
            std::string::npos);
  EXPECT_NE(FormatSummary(flat).find("changed 1 times"), std::string::npos);

  // A log without the simulator has no world line.
  testing::WriteLog(dir.File("y.lcmlog"), {testing::Encode(1, channels::kJointCmd, joint_cmd_t{})});
  EXPECT_FALSE(Summarize(dir.File("y.lcmlog")).sim_world);
  EXPECT_EQ(FormatSummary(Summarize(dir.File("y.lcmlog"))).find("sim world"), std::string::npos);
}

TEST(SummaryTest, MalformedEventsAndDamageAreReported) {
  testing::TempDir dir;
  joint_cmd_t cmd{};
  std::vector<testing::RawEvent> events = {testing::Encode(1, channels::kJointCmd, cmd),
                                           {2, channels::kJointCmd, {0, 1, 2}},
                                           testing::Encode(3, channels::kJointCmd, cmd)};
  testing::WriteLog(dir.File("m.lcmlog"), events);
  auto bytes = testing::ReadBytes(dir.File("m.lcmlog"));
  bytes.resize(bytes.size() - 10);
  testing::WriteBytes(dir.File("m.lcmlog"), bytes);
  const LogSummary s = Summarize(dir.File("m.lcmlog"));
  ASSERT_EQ(s.channels.size(), 1u);
  EXPECT_EQ(s.channels[0].events, 2);
  EXPECT_EQ(s.channels[0].malformed, 1);
  ASSERT_EQ(s.issues.size(), 1u);
  const std::string text = FormatSummary(s);
  EXPECT_NE(text.find("1 malformed events (do not decode as joint_cmd_t)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("damaged: truncated event"), std::string::npos) << text;
}

}  // namespace
}  // namespace hexapod::logger
