#pragma once

// The subset of the DYNAMIXEL XL430-W250 control table (Protocol 2.0) that the driver and
// the emulator use, at the real addresses (ROBOTIS e-Manual, "XL430-W250", Control Table).
// Shared by both so that they cannot disagree; the values are the e-Manual's, not ours.

#include <cstdint>
#include <numbers>

namespace hexapod::xl430 {

struct Field {
  uint16_t address;
  uint16_t size;  // bytes
  bool is_signed;
};

// EEPROM area (writable only while torque is off).
inline constexpr Field kModelNumber{0, 2, false};
inline constexpr Field kFirmwareVersion{6, 1, false};
inline constexpr Field kId{7, 1, false};
inline constexpr Field kBaudRate{8, 1, false};
inline constexpr Field kReturnDelayTime{9, 1, false};  // 2 us per unit
inline constexpr Field kOperatingMode{11, 1, false};   // 3 = position control
inline constexpr Field kTemperatureLimit{31, 1, false};
inline constexpr Field kMaxVoltageLimit{32, 2, false};
inline constexpr Field kPwmLimit{36, 2, false};  // 885 = 100 % duty
inline constexpr Field kMinVoltageLimit{34, 2, false};
inline constexpr Field kVelocityLimit{44, 4, false};
inline constexpr Field kMaxPositionLimit{48, 4, false};
inline constexpr Field kMinPositionLimit{52, 4, false};
inline constexpr Field kShutdown{63, 1, false};
inline constexpr uint16_t kEepromEnd = 64;  // addresses below this are EEPROM

// RAM area.
inline constexpr Field kTorqueEnable{64, 1, false};
inline constexpr Field kLed{65, 1, false};
inline constexpr Field kStatusReturnLevel{68, 1, false};
inline constexpr Field kHardwareErrorStatus{70, 1, false};
// Position loop gains (servo_model/servo_model.h scales them); RAM: power-up = factory.
inline constexpr Field kPositionDGain{80, 2, false};
inline constexpr Field kPositionIGain{82, 2, false};
inline constexpr Field kPositionPGain{84, 2, false};
inline constexpr Field kFeedforward2ndGain{88, 2, false};
inline constexpr Field kFeedforward1stGain{90, 2, false};
inline constexpr Field kBusWatchdog{98, 1, true};  // 20 ms per unit, 0 off, -1 = tripped
inline constexpr Field kProfileVelocity{112, 4, false};
inline constexpr Field kGoalPosition{116, 4, false};
inline constexpr Field kRealtimeTick{120, 2, false};
inline constexpr Field kMoving{122, 1, false};
inline constexpr Field kPresentPwm{124, 2, true};            // 0.113 % per unit
inline constexpr Field kPresentLoad{126, 2, true};           // 0.1 % per unit
inline constexpr Field kPresentVelocity{128, 4, true};       // 0.229 rev/min per unit
inline constexpr Field kPresentPosition{132, 4, true};       // ticks
inline constexpr Field kPresentInputVoltage{144, 2, false};  // 0.1 V per unit
inline constexpr Field kPresentTemperature{146, 1, false};   // degrees Celsius

/// Bytes of the emulated table: addresses 0..kTableSize-1 (the indirect area beyond 255 is
/// not emulated).
inline constexpr uint16_t kTableSize = 256;

inline constexpr uint16_t kModelNumberXl430W250 = 1060;
inline constexpr int kTicksPerRevolution = 4096;
inline constexpr int kMaxGoalTicks = 4095;  // position control mode range 0..4095
inline constexpr uint8_t kBaudRate1Mbps = 3;
// Factory values of the position loop (e-Manual, XL430-W250 control table).
inline constexpr int kFactoryPositionDGain = 4000;
inline constexpr int kFactoryPositionIGain = 0;
inline constexpr int kFactoryPositionPGain = 640;

// Units of the fields.
inline constexpr double kVelocityUnitRadPerS = 0.229 * 2.0 * std::numbers::pi / 60.0;
inline constexpr double kLoadUnitFraction = 0.001;
inline constexpr double kVoltageUnitV = 0.1;
inline constexpr double kReturnDelayUnitUs = 2.0;
inline constexpr double kBusWatchdogUnitS = 0.020;

/// Hardware Error Status (address 70) bits.
namespace hw_error {
inline constexpr uint8_t kInputVoltage = 0x01;
inline constexpr uint8_t kOverheating = 0x04;
inline constexpr uint8_t kMotorEncoder = 0x08;
inline constexpr uint8_t kElectricalShock = 0x10;
inline constexpr uint8_t kOverload = 0x20;
}  // namespace hw_error
/// Shutdown (address 63) default: overload, electrical shock and overheating cut torque.
inline constexpr uint8_t kDefaultShutdown = 0x34;

}  // namespace hexapod::xl430
