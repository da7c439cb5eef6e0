// Tests logger/export.cpp: JSON lines and CSV carry channel, log_utime and every field by
// name, arrays flattened with indices; damaged logs and unknown channels give clear errors.

#include "logger/export.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bus/channels.h"
#include "logger/log_files.h"
#include "logger/message_fields.h"
#include "logger/test/log_test_util.h"

namespace hexapod::logger {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// The field names a visitor reports, after the two that export adds, with the value name
// after an enumeration.
struct FieldNames {
  std::vector<std::string> names{"channel", "log_utime"};
  template <class U>
  void Field(const char* n, const U&, Labels labels = {}) {
    names.push_back(n);
    if (labels.value_name) names.push_back(std::string(n) + "_name");
  }
  template <class U>
  void Bool(const char* n, const U&, Labels = {}) {
    names.push_back(n);
  }
};

joint_cmd_t Command(int64_t tick) {
  joint_cmd_t cmd{};
  cmd.utime = 5000000 + tick * 10000;
  cmd.tick = tick;
  cmd.period_s = 0.01;
  cmd.teleop_seq = 40 + tick;
  cmd.teleop_sender = "pad, \"one\"";
  cmd.state_tick = -1;
  for (int j = 0; j < 18; ++j) cmd.position[j] = 0.1 * j - 0.3 + 1e-3 * static_cast<double>(tick);
  cmd.torque_enable = 1;
  return cmd;
}

class ExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<testing::RawEvent> events;
    for (int64_t t = 0; t < 3; ++t) {
      events.push_back(testing::Encode(100 + t, channels::kJointCmd, Command(t)));
      gait_status_t status{};
      status.tick = t;
      status.mode = gait_status_t::MODE_STANDING;
      status.gait_name = "pair";
      status.lifted[1] = 1;
      status.num_rejects = static_cast<int32_t>(t);
      for (int r = 0; r < t; ++r) {
        status.reject_reason.push_back("reason" + std::to_string(r));
        status.reject_count.push_back(r + 1);
      }
      events.push_back(testing::Encode(150 + t, channels::kGaitStatus, status));
    }
    events.push_back({160, "SOMEONE_ELSES", {1, 2, 3, 4}});
    testing::WriteLog(log_ = dir_.File("e.lcmlog"), events);
  }
  std::string Export(const std::string& channel, ExportFormat format,
                     ExportStats* stats = nullptr) {
    std::ostringstream out, diagnostics;
    ExportStats s = ExportChannel(log_, channel, format, out, diagnostics);
    if (stats) *stats = s;
    diagnostics_ = diagnostics.str();
    return out.str();
  }
  testing::TempDir dir_;
  std::string log_;
  std::string diagnostics_;
};

TEST_F(ExportTest, JsonLinesHoldChannelLogTimeAndEveryFieldByName) {
  const auto lines = Lines(Export(channels::kJointCmd, ExportFormat::kJsonl));
  ASSERT_EQ(lines.size(), 3u);
  for (int t = 0; t < 3; ++t) {
    const auto j = nlohmann::ordered_json::parse(lines[t]);
    const joint_cmd_t cmd = Command(t);
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{
                        "channel", "log_utime", "utime", "controller_id", "tick", "period_s",
                        "teleop_seq", "teleop_utime", "teleop_sender", "state_tick",
                        "sim_state_seq", "hw_state_seq", "imu_seq", "position", "torque_enable",
                        "auth_key_id", "auth_epoch", "auth_counter", "auth_tag"}));
    EXPECT_EQ(j["channel"], channels::kJointCmd);
    EXPECT_EQ(j["log_utime"], 100 + t);
    EXPECT_EQ(j["tick"], t);
    EXPECT_EQ(j["teleop_sender"], cmd.teleop_sender);
    EXPECT_EQ(j["torque_enable"], true);
    ASSERT_EQ(j["position"].size(), 18u);
    for (int k = 0; k < 18; ++k) {
      EXPECT_EQ(j["position"][k].get<double>(), cmd.position[k]) << "exact round trip";
    }
  }
}

TEST_F(ExportTest, EveryFieldOfEveryTypeIsExported) {
  // The JSON keys of each type are exactly the visitor's fields (themselves checked against
  // lcmtypes/ by message_fields_test), after channel and log_utime.
  std::vector<testing::RawEvent> events;
  ForEachMessageType([&]<class T>(const char* channel) {
    events.push_back(testing::Encode(1, channel, T{}));
    return false;
  });
  testing::WriteLog(dir_.File("all.lcmlog"), events);
  ForEachMessageType([&]<class T>(const char* channel) {
    std::ostringstream out, diagnostics;
    ExportChannel(dir_.File("all.lcmlog"), channel, ExportFormat::kJsonl, out, diagnostics);
    const auto j = nlohmann::ordered_json::parse(out.str());
    FieldNames expected;
    VisitFields(T{}, expected);
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, expected.names) << T::getTypeName();
    return false;
  });
}

TEST_F(ExportTest, AllChannelsInLogOrderAsJsonLines) {
  std::ostringstream out, diagnostics;
  EXPECT_EQ(ExportAllChannels(log_, out, diagnostics), 6);
  const auto lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 6u);
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto j = nlohmann::ordered_json::parse(lines[i]);
    // In log order: the command of tick t (log time 100 + t), then its status (150 + t).
    const int t = static_cast<int>(i / 2);
    EXPECT_EQ(j["channel"], i % 2 == 0 ? channels::kJointCmd : channels::kGaitStatus) << i;
    EXPECT_EQ(j["log_utime"], (i % 2 == 0 ? 100 : 150) + t);
    EXPECT_EQ(j["tick"], t);
    if (i % 2 == 1) {
      EXPECT_EQ(j["mode_name"], "standing") << "an enumeration's value name";
    }
  }
  EXPECT_NE(diagnostics.str().find("1 events of no known type"), std::string::npos)
      << diagnostics.str();
}

TEST_F(ExportTest, CsvNamesJointColumnsAndArraysWithoutNamesByIndex) {
  const auto lines = Lines(Export(channels::kJointCmd, ExportFormat::kCsv));
  ASSERT_EQ(lines.size(), 4u);
  // The sender holds a comma and quotes: quoted CSV; check the header and numbers only.
  EXPECT_EQ(lines[0].rfind(
                "channel,log_utime,utime,controller_id,tick,period_s,teleop_seq,teleop_utime,"
                "teleop_sender,state_tick,sim_state_seq,hw_state_seq,imu_seq,position_leg1_hip,"
                "position_leg1_knee,position_leg1_ankle,position_leg2_hip,",
                0),
            0u)
      << lines[0];
  EXPECT_NE(lines[0].find(",position_leg6_ankle,torque_enable,auth_key_id,auth_epoch,auth_counter,"
                          "auth_tag_0,"),
            std::string::npos);
  EXPECT_EQ(Split(lines[0]).size(), 2u + 11u + 18u + 1u + 3u + 32u);
  EXPECT_NE(lines[1].find(",\"pad, \"\"one\"\"\","), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("HEXAPOD_JOINT_CMD,101,5010000,0,1,0.01,41,", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find(",true,0,0,0,0,"), std::string::npos) << "unsigned: zero envelope";
}

TEST_F(ExportTest, CsvVariableLengthArraysTakeTheLongestInstance) {
  const auto lines = Lines(Export(channels::kGaitStatus, ExportFormat::kCsv));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find(",num_rejects,reject_reason_0,reject_reason_1,reject_count_0,"
                          "reject_count_1"),
            std::string::npos)
      << lines[0];
  const size_t columns = Split(lines[0]).size();
  for (size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(Split(lines[i]).size(), columns) << lines[i];
  EXPECT_NE(lines[3].find(",2,reason0,reason1,1,2"), std::string::npos) << lines[3];
  EXPECT_NE(lines[1].find(",0,,,,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find(",pair,"), std::string::npos);
  EXPECT_NE(lines[1].find(",false,true,false,"), std::string::npos) << "lifted as booleans";
  EXPECT_NE(lines[0].find(",mode,mode_name,gait_name,"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(",lifted_leg1,lifted_leg2,"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(",body_offset_z,body_offset_roll,"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find(",2,standing,pair,"), std::string::npos) << lines[1];
}

TEST_F(ExportTest, UnknownOrMissingChannelIsAClearError) {
  try {
    Export("SOMEONE_ELSES", ExportFormat::kJsonl);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("holds no message of a known type"), std::string::npos) << what;
    EXPECT_NE(what.find("HEXAPOD_JOINT_CMD (3)"), std::string::npos) << what;
  }
  try {
    Export("HEXAPOD_NOPE", ExportFormat::kCsv);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'HEXAPOD_NOPE' is not in the log"), std::string::npos);
  }
}

TEST_F(ExportTest, DamagedEventsAreSkippedAndReported) {
  auto bytes = testing::ReadBytes(log_);
  // Flip one byte of the first joint command's fingerprint: it no longer decodes.
  const size_t first_data = 28 + std::string(channels::kJointCmd).size();
  bytes[first_data + 3] ^= 0xff;
  bytes.resize(bytes.size() - 2);  // and cut the last event
  testing::WriteBytes(log_, bytes);
  ExportStats stats;
  const auto lines = Lines(Export(channels::kJointCmd, ExportFormat::kJsonl, &stats));
  EXPECT_EQ(lines.size(), 2u);
  EXPECT_EQ(stats.exported, 2);
  EXPECT_EQ(stats.malformed, 1);
  EXPECT_NE(diagnostics_.find("1 malformed events skipped"), std::string::npos) << diagnostics_;
  EXPECT_NE(diagnostics_.find("truncated event"), std::string::npos) << diagnostics_;
}

}  // namespace
}  // namespace hexapod::logger
