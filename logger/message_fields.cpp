#include "logger/message_fields.h"

namespace hexapod::logger {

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
