#pragma once

// What the servo driver's files share: the control-table blocks it reads in one go, and the
// words of its events. Inside the driver only.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "servo_driver/control_table.h"
#include "servo_driver/driver.h"
#include "servo_driver/protocol.h"

namespace hexapod::servo::internal {

namespace xl = xl430;

// One Sync Read covers Present Load (126, 2), Present Velocity (128, 4) and Present
// Position (132, 4).
constexpr uint16_t kFeedbackAddress = xl::kPresentLoad.address;
constexpr uint16_t kFeedbackLength =
    xl::kPresentPosition.address + xl::kPresentPosition.size - xl::kPresentLoad.address;
static_assert(kFeedbackLength == 10);
// Present Input Voltage (144, 2) and Present Temperature (146, 1).
constexpr uint16_t kHealthAddress = xl::kPresentInputVoltage.address;
constexpr uint16_t kHealthLength = 3;
// A present position outside this range is not a position-mode reading: reject it.
constexpr int64_t kMinPlausibleTicks = -xl::kTicksPerRevolution;
constexpr int64_t kMaxPlausibleTicks = 2 * xl::kTicksPerRevolution - 1;

inline std::string Hex(int v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v & 0xFF);
  return buf;
}

inline std::string HardwareErrorText(int bits) {
  std::string s;
  auto add = [&](int bit, const char* what) {
    if (bits & bit) s += std::string(s.empty() ? "" : ", ") + what;
  };
  add(xl::hw_error::kInputVoltage, "input voltage");
  add(xl::hw_error::kOverheating, "overheating");
  add(xl::hw_error::kMotorEncoder, "motor encoder");
  add(xl::hw_error::kElectricalShock, "electrical shock");
  add(xl::hw_error::kOverload, "overload");
  return s.empty() ? "unknown bits" : s;
}

inline std::vector<dxl::SyncWriteEntry> SameValue(std::span<const uint8_t> ids, int64_t value,
                                                  uint16_t size) {
  std::vector<dxl::SyncWriteEntry> entries;
  for (uint8_t id : ids) entries.push_back({id, dxl::EncodeValue(value, size)});
  return entries;
}

inline const char* ActionName(FaultAction a) {
  switch (a) {
    case FaultAction::kReport:
      return "report only";
    case FaultAction::kHold:
      return "hold";
    case FaultAction::kTorqueOff:
      return "torque off";
  }
  return "?";
}

}  // namespace hexapod::servo::internal
