#include "logger/message_fields.h"

#include "robot_model/joint_names.h"

namespace hexapod::logger {

std::string ElementName(Elements elements, size_t i) {
  static constexpr const char* kXyzNames[3] = {"x", "y", "z"};
  static constexpr const char* kWxyzNames[4] = {"w", "x", "y", "z"};
  static constexpr const char* kPoseNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  const std::string leg = "leg" + std::to_string(i / 3 + 1);
  switch (elements) {
    case Elements::kJoints:
      if (i < 18) return JointName(static_cast<int>(i));
      break;
    case Elements::kLegs:
      if (i < 6) return "leg" + std::to_string(i + 1);
      break;
    case Elements::kLegXyz:
      if (i < 18) return leg + "_" + kXyzNames[i % 3];
      break;
    case Elements::kXyz:
      if (i < 3) return kXyzNames[i];
      break;
    case Elements::kXy:
      if (i < 2) return kXyzNames[i];
      break;
    case Elements::kWxyz:
      if (i < 4) return kWxyzNames[i];
      break;
    case Elements::kRollPitchYaw:
      if (i < 3) return kPoseNames[3 + i];
      break;
    case Elements::kRollPitch:
      if (i < 2) return kPoseNames[3 + i];
      break;
    case Elements::kPose:
      if (i < 6) return kPoseNames[i];
      break;
    case Elements::kIndex:
      break;
  }
  return std::to_string(i);
}

int64_t FingerprintOf(const void* data, int size) {
  if (data == nullptr || size < 8) return 0;
  const auto* p = static_cast<const uint8_t*>(data);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

std::string TypeForChannel(const std::string& channel_name) {
  // A robot's channel (bus/robot_channels.h) has the type of its base name.
  const std::string channel = channel_name.substr(channel_name.rfind('/') + 1);
  std::string found;
  ForEachMessageType([&]<class T>(const char* type_channel) {
    if (channel != type_channel) return false;
    found = T::getTypeName();
    return true;
  });
  return found;
}

std::string DetectType(const std::string& channel, const void* data, int size) {
  const int64_t fingerprint = FingerprintOf(data, size);
  std::string by_channel;
  std::string by_fingerprint;
  ForEachMessageType([&]<class T>(const char* type_channel) {
    if (channel == type_channel && fingerprint == T::getHash()) by_channel = T::getTypeName();
    if (by_fingerprint.empty() && fingerprint == T::getHash()) by_fingerprint = T::getTypeName();
    return false;
  });
  return by_channel.empty() ? by_fingerprint : by_channel;
}

}  // namespace hexapod::logger
