#pragma once

// The one way every process and tool decodes a message it did not make: bytes from the bus or
// from a log file. Pure: no socket, no clock.

#include <cstdint>
#include <string>

namespace hexapod::bus {

/// Messages above this size are refused before decoding. Our largest type encodes to a few
/// kilobytes; the bound also keeps lcm's `sizeof(T) * count` size arithmetic inside int.
inline constexpr int64_t kMaxMessageBytes = 1 << 20;

enum class DecodeStatus {
  kOk,
  kMalformed,      // wrong type (fingerprint), truncated, or a length or count out of bounds
  kTrailingBytes,  // decoded, but bytes were left over
  kOversize,       // larger than kMaxMessageBytes
};

/// The reason's name as counters and status messages spell it ("malformed", ...).
inline const char* DecodeStatusName(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kMalformed:
      return "malformed";
    case DecodeStatus::kTrailingBytes:
      return "trailing_bytes";
    case DecodeStatus::kOversize:
      return "oversize";
  }
  return "malformed";
}

/// Decodes `size` bytes at `data` as one message of type T, without trusting them. T is an
/// lcm-gen type from hexapod_lcmtypes, whose decoders check every length and count
/// (lcmtypes/guard_decode.pl). On any status but kOk, *msg holds no meaningful value.
template <typename T>
DecodeStatus DecodeMessage(const void* data, int64_t size, T* msg) {
  if (data == nullptr || size < 0) return DecodeStatus::kMalformed;
  if (size > kMaxMessageBytes) return DecodeStatus::kOversize;
  int used = -1;
  try {  // the guarded decoders do not throw; an allocation failure still might
    used = msg->decode(data, 0, static_cast<int>(size));
  } catch (...) {
    return DecodeStatus::kMalformed;
  }
  if (used < 0) return DecodeStatus::kMalformed;
  if (used != size) return DecodeStatus::kTrailingBytes;
  return DecodeStatus::kOk;
}

}  // namespace hexapod::bus
