// Tests logger/message_fields.h: the visitors list every field of every type in
// lcmtypes/*.lcm, by name, in order, with the right type and shape, so that a field added
// to a message but not to the visitors fails here; and the layout check that guards LCM's
// decoder against garbage.

#include "logger/message_fields.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace hexapod::logger {
namespace {

struct FieldShape {
  std::string name;
  std::string type;  // LCM type name: int8_t .. double, string, boolean
  std::string dim;   // "" scalar, "18" fixed, "num_axes" variable
  bool operator==(const FieldShape&) const = default;
};

std::ostream& operator<<(std::ostream& os, const FieldShape& f) {
  return os << f.type << " " << f.name << (f.dim.empty() ? "" : "[" + f.dim + "]");
}

// The fields of each struct of the .lcm files (constants skipped), in declaration order.
std::map<std::string, std::vector<FieldShape>> ParseLcmFiles() {
  std::map<std::string, std::vector<FieldShape>> types;
  const std::filesystem::path dir = std::filesystem::path(HEXAPOD_SOURCE_DIR) / "lcmtypes";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".lcm") continue;
    std::ifstream in(entry.path());
    std::string text, line;
    while (std::getline(in, line)) text += line.substr(0, line.find("//")) + "\n";
    const std::regex struct_re(R"(struct\s+(\w+)\s*\{([^}]*)\})");
    for (std::sregex_iterator it(text.begin(), text.end(), struct_re), end; it != end; ++it) {
      std::vector<FieldShape>& fields = types[(*it)[1]];
      std::stringstream body((*it)[2].str());
      std::string statement;
      const std::regex field_re(R"(^\s*(\w+)\s+(\w+)\s*(?:\[\s*(\w+)\s*\])?\s*$)");
      while (std::getline(body, statement, ';')) {
        if (std::regex_search(statement, std::regex(R"(^\s*const\s)"))) continue;
        if (std::regex_match(statement, std::regex(R"(\s*)"))) continue;
        std::smatch m;
        EXPECT_TRUE(std::regex_match(statement, m, field_re))
            << entry.path() << ": cannot parse field '" << statement << "'";
        if (!m.empty()) fields.push_back({m[2], m[1], m[3]});
      }
    }
  }
  return types;
}

template <class T>
std::string LcmTypeName() {
  if constexpr (std::is_same_v<T, int8_t>) return "int8_t";
  if constexpr (std::is_same_v<T, uint8_t>) return "byte";
  if constexpr (std::is_same_v<T, int16_t>) return "int16_t";
  if constexpr (std::is_same_v<T, int32_t>) return "int32_t";
  if constexpr (std::is_same_v<T, int64_t>) return "int64_t";
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::string>) return "string";
  return "?";
}

// Records what the visitor of a type says about each field.
class ShapeRecorder {
 public:
  template <class T>
  void Field(const char* name, const T& value, Labels = {}) {
    Add(name, value, false);
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels = {}) {
    Add(name, value, true);
  }
  std::vector<FieldShape> fields;

 private:
  template <class T>
  void Add(const char* name, const T&, bool as_bool) {
    FieldShape f{name, "", ""};
    if constexpr (std::is_array_v<T>) {
      f.type = LcmTypeName<std::remove_extent_t<T>>();
      f.dim = std::to_string(std::extent_v<T>);
    } else if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
      f.type = LcmTypeName<T>();
    } else {
      f.type = LcmTypeName<typename T::value_type>();
      f.dim = last_count_;  // the layout check's convention, verified against the .lcm below
    }
    if (as_bool) {
      EXPECT_EQ(f.type, "int8_t") << name << ": LCM booleans are int8_t in C++";
      f.type = "boolean";
    }
    if (f.type == "int32_t" && f.dim.empty() && std::string(name).rfind("num_", 0) == 0) {
      last_count_ = name;
    }
    fields.push_back(f);
  }
  std::string last_count_ = "?";
};

TEST(MessageFieldsTest, EveryTypeOfLcmtypesIsListed) {
  const auto lcm = ParseLcmFiles();
  ASSERT_GE(lcm.size(), 9u) << "lcmtypes/*.lcm not found or not parsed";
  std::set<std::string> listed;
  ForEachMessageType([&]<class T>(const char*) {
    listed.insert(T::getTypeName());
    return false;
  });
  std::set<std::string> defined;
  for (const auto& [name, fields] : lcm) defined.insert(name);
  EXPECT_EQ(listed, defined) << "ForEachMessageType must list every type of lcmtypes/";
}

TEST(MessageFieldsTest, VisitorsNameEveryFieldWithItsTypeAndShape) {
  const auto lcm = ParseLcmFiles();
  int checked = 0;
  ForEachMessageType([&]<class T>(const char*) {
    const auto it = lcm.find(T::getTypeName());
    if (it == lcm.end()) return false;  // reported by the test above
    ShapeRecorder recorder;
    const T msg{};
    VisitFields(msg, recorder);
    EXPECT_EQ(recorder.fields, it->second)
        << T::getTypeName() << ": logger/message_fields.h does not match lcmtypes/"
        << T::getTypeName() << ".lcm (every field, in order, same type and array shape)";
    ++checked;
    return false;
  });
  EXPECT_EQ(checked, static_cast<int>(lcm.size()));
}

// Checks that each array's element names fit its length exactly (a name for every element,
// none to spare) and that value names go only on integer scalars.
class LabelChecker {
 public:
  explicit LabelChecker(std::string type) : type_(std::move(type)) {}
  template <class T>
  void Field(const char* name, const T&, Labels labels = {}) {
    if constexpr (std::is_array_v<T>) {
      if (labels.elements == Elements::kIndex) return;
      const size_t n = std::extent_v<T>;
      EXPECT_NE(ElementName(labels.elements, n - 1), std::to_string(n - 1)) << type_ << "." << name;
      EXPECT_EQ(ElementName(labels.elements, n), std::to_string(n)) << type_ << "." << name;
      ++labelled;
    } else {
      EXPECT_EQ(labels.elements, Elements::kIndex) << type_ << "." << name << " is no array";
      if (labels.value_name) {
        EXPECT_TRUE(std::is_integral_v<T>) << type_ << "." << name;
        ++labelled;
      }
    }
  }
  template <class T>
  void Bool(const char* name, const T& value, Labels labels = {}) {
    Field(name, value, labels);
  }
  int labelled = 0;

 private:
  std::string type_;
};

TEST(MessageFieldsTest, ElementNamesFitTheirArrays) {
  int labelled = 0;
  ForEachMessageType([&]<class T>(const char*) {
    LabelChecker checker(T::getTypeName());
    VisitFields(T{}, checker);
    labelled += checker.labelled;
    return false;
  });
  EXPECT_EQ(labelled, 37);
  EXPECT_EQ(ElementName(Elements::kJoints, 0), "leg1_hip");
  EXPECT_EQ(ElementName(Elements::kJoints, 17), "leg6_ankle");
  EXPECT_EQ(ElementName(Elements::kLegXyz, 5), "leg2_z");
  EXPECT_EQ(ElementName(Elements::kPose, 3), "roll");
  EXPECT_EQ(ElementName(Elements::kIndex, 7), "7");
}

TEST(MessageFieldsTest, ChannelAndFingerprintDetectTheType) {
  joint_cmd_t cmd{};
  std::vector<uint8_t> buf(cmd.getEncodedSize());
  cmd.encode(buf.data(), 0, static_cast<int>(buf.size()));
  const int n = static_cast<int>(buf.size());
  EXPECT_EQ(DetectType(channels::kJointCmd, buf.data(), n), "joint_cmd_t");
  // Unknown channel: found by fingerprint.
  EXPECT_EQ(DetectType("SOME_OTHER_CHANNEL", buf.data(), n), "joint_cmd_t");
  // A known channel carrying another type: the fingerprint wins.
  EXPECT_EQ(DetectType(channels::kTeleop, buf.data(), n), "joint_cmd_t");
  const char garbage[] = "not a message at all";
  EXPECT_EQ(DetectType(channels::kJointCmd, garbage, sizeof garbage), "");
  EXPECT_EQ(TypeForChannel(channels::kJointCmd), "joint_cmd_t");
  EXPECT_EQ(TypeForChannel("NOPE"), "");
}

// Every type, encoded with variable-length arrays of `n` elements.
template <class T>
std::vector<uint8_t> Encoded(int n) {
  T msg{};
  if constexpr (std::is_same_v<T, gamepad_t>) {
    msg.num_axes = n;
    msg.axes.assign(n, 0.5f);
    msg.num_buttons = n;
    msg.buttons.assign(n, 1);
  } else if constexpr (std::is_same_v<T, gait_status_t>) {
    msg.num_rejects = n;
    msg.reject_reason.assign(n, "too old");
    msg.reject_count.assign(n, 3);
  } else if constexpr (std::is_same_v<T, servo_status_t>) {
    msg.num_servos = n;
    msg.id.assign(n, 1);
    msg.responding.assign(n, 1);
    msg.temperature.assign(n, 30);
    msg.voltage.assign(n, 11.1);
    msg.load.assign(n, 0.1);
    msg.hardware_error.assign(n, 0);
    msg.num_rejects = n;
    msg.reject_reason.assign(n, "outside_limits");
    msg.reject_count.assign(n, 2);
  } else if constexpr (std::is_same_v<T, sim_status_t>) {
    msg.num_rejects = n;
    msg.reject_reason.assign(n, "other_controller");
    msg.reject_count.assign(n, 2);
  }
  std::vector<uint8_t> buf(msg.getEncodedSize());
  EXPECT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

TEST(MessageFieldsTest, DecodeAsAcceptsEncodedMessagesAndRejectsDamagedOnes) {
  ForEachMessageType([&]<class T>(const char*) {
    for (int n : {0, 1, 5}) {
      const std::vector<uint8_t> buf = Encoded<T>(n);
      const int size = static_cast<int>(buf.size());
      int decoded = 0;
      auto count = [&](const auto&) { ++decoded; };
      EXPECT_EQ(DecodeAs(T::getTypeName(), buf.data(), size, count), DecodeResult::kOk);
      EXPECT_EQ(DecodeAs(T::getTypeName(), buf.data(), size - 1, count), DecodeResult::kMalformed)
          << T::getTypeName() << " truncated";
      std::vector<uint8_t> longer = buf;
      longer.push_back(0);
      EXPECT_EQ(DecodeAs(T::getTypeName(), longer.data(), size + 1, count),
                DecodeResult::kMalformed)
          << T::getTypeName() << " trailing";
      EXPECT_EQ(decoded, 1) << T::getTypeName() << " n=" << n;
    }
    return false;
  });
}

TEST(MessageFieldsTest, HugeArrayCountIsRejectedWithoutDecoding) {
  // A gait status whose num_rejects became 0x7fffffff: LCM's decoder would resize a vector
  // of strings to that count before noticing the buffer is short.
  gait_status_t msg{};  // no rejects: the encoding ends with num_rejects
  std::vector<uint8_t> buf(msg.getEncodedSize());
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  const size_t count_at = buf.size() - 4;
  buf[count_at] = 0x7f;
  buf[count_at + 1] = 0xff;
  buf[count_at + 2] = 0xff;
  buf[count_at + 3] = 0xff;
  bool called = false;
  EXPECT_EQ(DecodeAs("gait_status_t", buf.data(), static_cast<int>(buf.size()),
                     [&](const auto&) { called = true; }),
            DecodeResult::kMalformed);
  EXPECT_FALSE(called);
}

}  // namespace
}  // namespace hexapod::logger
